#include <catch2/catch.hpp>

#include "importers/video/subtitle.h"
#include "src/model/error.h"
#include "tests/support/files.h"
#include "tests/support/scratch.h"
#include "tests/support/video_fixtures.h"

using namespace foonkb;
using namespace foonkb::video;

namespace {

std::filesystem::path write(const std::string& name, const std::string& content) {
  return test::write_file(test::scratch_folder("video/subtitle_files_" + name) / name, content);
}

// The error a file gives, as "file:line: field: message" text and its line.
std::pair<std::string, int> error_of(const std::filesystem::path& file) {
  try {
    read_subtitle_file(file);
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    CHECK(error.where().file == file.string());
    return {error.what(), error.where().line};
  }
  FAIL("no error for " << file);
  return {};
}

}  // namespace

TEST_CASE("an SRT file gives its cues with times, text lines joined and markup removed") {
  const auto file = write("ok.srt",
                          "\xEF\xBB\xBF" "1\r\n00:00:01,000 --> 00:00:03,500\r\n<i>玉ねぎを</i>\r\n切る\r\n\r\n"
                          "2\n00:01:02,250 --> 00:01:04,000\nCut the onion\n");
  const auto cues = read_subtitle_file(file);
  REQUIRE(cues.size() == 2);
  CHECK(cues[0].start == Approx(1.0));
  CHECK(cues[0].end == Approx(3.5));
  CHECK(cues[0].text == "玉ねぎを 切る");
  CHECK(cues[0].line == 2);
  CHECK(cues[1].start == Approx(62.25));
  CHECK(cues[1].text == "Cut the onion");
  CHECK(cue_at(cues, 2.0) == &cues[0]);
  CHECK(cue_at(cues, 3.5) == nullptr);
  CHECK(cue_at(cues, 63.0) == &cues[1]);
}

TEST_CASE("a WebVTT file with header, notes, cue ids, settings and short timestamps") {
  const auto file = write("ok.vtt",
                          "WEBVTT - a title\n\nNOTE made by hand\n\nintro\n00:01.000 --> 00:02.000 align:center\n"
                          "<v Chef>Hello</v>\n\n01:00:00.000 --> 01:00:01.500\nフライパンで炒める\n");
  const auto cues = read_subtitle_file(file);
  REQUIRE(cues.size() == 2);
  CHECK(cues[0].text == "Hello");
  CHECK(cues[0].start == Approx(1.0));
  CHECK(cues[1].start == Approx(3600.0));
  CHECK(cues[1].end == Approx(3601.5));
}

TEST_CASE("the generator's SRT and VTT files read back as its ground truth") {
  const auto& video = test::generated_video("japanese");
  for (const auto& file : {video.srt, video.vtt}) {
    const auto cues = read_subtitle_file(file);
    REQUIRE(cues.size() == video.truth["subtitles"].size());
    for (size_t i = 0; i < cues.size(); ++i) {
      CHECK(cues[i].text == video.truth["subtitles"][i]["text"].get<std::string>());
      CHECK(cues[i].start == Approx(video.truth["subtitles"][i]["start"].get<double>()));
    }
  }
}

TEST_CASE("malformed subtitle files are refused naming file, line and what is wrong") {
  SECTION("bad timestamp") {
    const auto [text, line] = error_of(write("bad_time.srt", "1\n00:00:01,000 --> 00:00:02,000\na\n\n2\n00:00:03.5 --> 00:00:04,000\nb\n"));
    CHECK(line == 6);
    CHECK_THAT(text, Catch::Contains("bad start timestamp '00:00:03.5'"));
    CHECK_THAT(text, Catch::Contains("bad_time.srt:6"));
  }
  SECTION("minutes out of range") {
    const auto [text, line] = error_of(write("minutes.vtt", "WEBVTT\n\n00:61.000 --> 00:62.000\na\n"));
    CHECK(line == 3);
    CHECK_THAT(text, Catch::Contains("bad start timestamp"));
  }
  SECTION("a cue that ends before it starts") {
    const auto [text, line] = error_of(write("backwards.srt", "1\n00:00:05,000 --> 00:00:04,000\na\n"));
    CHECK(line == 2);
    CHECK_THAT(text, Catch::Contains("ends at or before it starts"));
  }
  SECTION("overlapping cues") {
    const auto [text, line] = error_of(
        write("overlap.srt", "1\n00:00:01,000 --> 00:00:05,000\na\n\n2\n00:00:04,000 --> 00:00:06,000\nb\n"));
    CHECK(line == 6);
    CHECK_THAT(text, Catch::Contains("overlaps the previous one (line 2)"));
  }
  SECTION("not UTF-8") {
    const auto [text, line] = error_of(write("latin1.srt", "1\n00:00:01,000 --> 00:00:02,000\ncaf\xE9\n"));
    CHECK(line == 3);
    CHECK_THAT(text, Catch::Contains("not UTF-8"));
  }
  SECTION("missing timing line") {
    const auto [text, line] = error_of(write("no_timing.srt", "1\nhello\n"));
    CHECK(line == 2);
    CHECK_THAT(text, Catch::Contains("expected a timing line"));
  }
  SECTION("WebVTT without its header") {
    const auto [text, line] = error_of(write("no_header.vtt", "00:01.000 --> 00:02.000\na\n"));
    CHECK(line == 1);
    CHECK_THAT(text, Catch::Contains("WEBVTT"));
  }
}

TEST_CASE("subtitle files of another kind or missing are refused") {
  CHECK_THROWS_WITH(read_subtitle_file(write("notes.txt", "hello")), Catch::Contains("must be .srt or .vtt"));
  try {
    read_subtitle_file("/nonexistent/file.srt");
    FAIL("no error");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::NotFound);
  }
}

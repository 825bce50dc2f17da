// Hostile subtitle files (issue 14): timing lines, text lines and cue settings tens of thousands of
// characters long are read by linear scanners (std::regex overflowed the stack on them): a bad
// timestamp is refused with its line, markup is removed, a line past the limit is refused, and a lone
// CR or a control character is refused with the file and line.
#include <catch2/catch.hpp>

#include "importers/video/subtitle.h"
#include "src/model/error.h"
#include "tests/support/files.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using namespace foonkb::video;

namespace {

std::filesystem::path write(const std::string& name, const std::string& content) {
  return test::write_file(test::scratch_folder("video/hostile_" + name) / name, content);
}

std::string refusal(const std::filesystem::path& file, int line) {
  try {
    read_subtitle_file(file);
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    CHECK(error.where().file == file.string());
    CHECK(error.where().line == line);
    return error.message();
  }
  FAIL("no error for " << file);
  return "";
}

}  // namespace

TEST_CASE("an SRT timing line of 30,000 digits is a bad timestamp, not a crash") {
  const auto file = write("digits.srt", "1\n00:00:02,000 --> 00:00:04,000" + std::string(30000, '7') + "\nhello\n");
  CHECK(refusal(file, 2).rfind("bad end timestamp '00:00:04,000777", 0) == 0);
  const auto start = write("start.srt", "1\n" + std::string(30000, '1') + " --> 00:00:04,000\nhello\n");
  CHECK(refusal(start, 2).rfind("bad start timestamp", 0) == 0);
  const auto spaces = write("spaces.srt", "1\n00:00:02,000" + std::string(30000, ' ') + "--> 00:00:04,000\nhello\n");
  CHECK(read_subtitle_file(spaces).size() == 1);
}

TEST_CASE("a subtitle line of '<' and 40,000 characters keeps its text, closed markup goes") {
  const auto file = write("markup.srt", "1\n00:00:02,000 --> 00:00:04,000\n<" + std::string(40000, 'a') + "\n<i>cut</i> <b it\n");
  const auto cues = read_subtitle_file(file);
  REQUIRE(cues.size() == 1);
  CHECK(cues[0].text == "<" + std::string(40000, 'a') + " cut <b it");
}

TEST_CASE("a VTT cue with 60 kB of settings is read, with 66 kB it is past the line limit and refused with its line") {
  const auto settings = [](size_t bytes) { return " " + std::string(bytes, 'x'); };
  const auto long_settings = write("settings.vtt", "WEBVTT\n\n00:01.000 --> 00:02.000" + settings(60000) + "\nhello\n");
  const auto cues = read_subtitle_file(long_settings);
  REQUIRE(cues.size() == 1);
  CHECK(cues[0].text == "hello");
  const auto too_long = write("too_long.vtt", "WEBVTT\n\n00:01.000 --> 00:02.000" + settings(66000) + "\nhello\n");
  CHECK(refusal(too_long, 3).find("longer than the limit of 65536") != std::string::npos);
}

TEST_CASE("subtitles with CR-only line ends, NUL or invalid UTF-8 are refused with the line") {
  CHECK(refusal(write("cr.srt", "1\r00:00:01,000 --> 00:00:02,000\rhi\r"), 1).find("a carriage return without a line feed") == 0);
  CHECK(refusal(write("nul.srt", std::string("1\n00:00:01,000 --> 00:00:02,000\nh\0i\n", 36)), 3).find("control character 0x00") == 0);
  CHECK(refusal(write("surrogate.srt", "1\n00:00:01,000 --> 00:00:02,000\nh\xED\xA0\x80i\n"), 3).find("not UTF-8") != std::string::npos);
}

TEST_CASE("timestamps: the forms each format allows, nothing else") {
  const auto cue_of = [](const std::string& name, const std::string& timing) {
    const std::string header = name.ends_with(".vtt") ? "WEBVTT\n\n" : "1\n";
    return read_subtitle_file(write(name, header + timing + "\nhello\n"));
  };
  CHECK(cue_of("hours.srt", "01:02:03,004 --> 01:02:04.005")[0].start == Approx(3723.004));
  CHECK(cue_of("short.vtt", "02:03.004 --> 02:04.000")[0].start == Approx(123.004));
  CHECK(cue_of("long.vtt", "100:02:03.004 --> 100:02:04.000")[0].start == Approx(360123.004));
  CHECK_THROWS_AS(cue_of("no_hours.srt", "02:03,004 --> 02:04,000"), Error);
  CHECK_THROWS_AS(cue_of("comma.vtt", "00:02:03,004 --> 00:02:04,000"), Error);
  CHECK_THROWS_AS(cue_of("minutes.srt", "00:60:03,004 --> 00:61:04,000"), Error);
  CHECK_THROWS_AS(cue_of("millis.srt", "00:00:03,04 --> 00:00:04,000"), Error);
  CHECK_THROWS_AS(cue_of("hours4.srt", "0000:00:03,004 --> 0000:00:04,000"), Error);
}

#include <catch2/catch.hpp>

#include "src/model/lexicon.h"
#include "importers/video/subtitle_merger.h"
#include "src/model/text.h"

using namespace foonkb;
using namespace foonkb::video;

TEST_CASE("UTF-8 is validated and compared by code point") {
  CHECK(invalid_utf8_offset("玉ねぎ") == std::string_view::npos);
  CHECK(invalid_utf8_offset("ab\xC3") == 2);
  CHECK(invalid_utf8_offset("\xC0\xAF") == 0);        // overlong
  CHECK(invalid_utf8_offset("\xED\xA0\x80") == 0);    // surrogate
  CHECK(to_code_points("玉ねぎ").size() == 3);
  CHECK(to_utf8(to_code_points("牛丼 ok")) == "牛丼 ok");
  CHECK(edit_distance(to_code_points("玉ねぎを切る"), to_code_points("玉ねきを切る")) == 1);
  CHECK(similarity(U"", U"") == 1.0);
  CHECK(substring_similarity(U"onion", U"cut the onlon now") == Approx(0.8));
}

TEST_CASE("comparable forms drop case, punctuation and spaces between CJK characters") {
  CHECK(to_utf8(comparable("  Cut, the ONION! ")) == "cut the onion");
  CHECK(to_utf8(comparable("玉ねぎ を 切る。")) == "玉ねぎを切る");
  CHECK(tokens("Cut the onion").size() == 3);
  CHECK(tokens("玉ねぎを切る").size() == 6);  // Japanese is scored per character
}

TEST_CASE("the lexicon finds actions and objects in both languages, with OCR slips") {
  const Lexicon lexicon = Lexicon::load(default_lexicon_path());
  const auto names = [](const std::vector<TermMatch>& matches) {
    std::vector<std::string> result;
    for (const auto& match : matches) result.push_back(match.name);
    return result;
  };
  CHECK(names(lexicon.actions("玉ねぎを刻む")) == std::vector<std::string>{"Cut"});
  CHECK(names(lexicon.actions("牛肉を焼く")) == std::vector<std::string>{"Cook"});
  CHECK(names(lexicon.actions("ボウルで混ぜる")) == std::vector<std::string>{"Mix"});
  CHECK(names(lexicon.objects("フライパンで牛肉と玉ねぎを炒める")) ==
        std::vector<std::string>{"frying pan", "beef", "onion"});  // not "pan" bread, in text order
  CHECK(names(lexicon.objects("Chop the onions")) == std::vector<std::string>{"onion"});
  CHECK(names(lexicon.actions("Chopping onions")) == std::vector<std::string>{"Cut"});
  CHECK(names(lexicon.objects("put it in the fryinq pan")) == std::vector<std::string>{"frying pan"});
  CHECK(lexicon.actions("こんにちは、今日は牛丼を作ります").empty());  // "作ります" is not "切ります"
  CHECK(lexicon.actions("Hello everyone").empty());
}

TEST_CASE("readings of consecutive samples merge into subtitles with their time spans") {
  SubtitleMerger merger(0.5);
  CHECK(merger.push(0.0, "") == -1);
  CHECK(merger.push(0.5, "玉ねぎを切る") == 0);
  CHECK(merger.push(1.0, "玉ねきを切る") == 0);  // nearly the same: one subtitle
  CHECK(merger.push(1.5, "") == -1);               // one dropped sample does not end it
  CHECK(merger.push(2.0, "玉ねぎを切る") == 0);
  CHECK(merger.push(2.5, "牛肉を焼く") == 1);
  CHECK(merger.push(3.0, "") == -1);
  CHECK(merger.push(3.5, "") == -1);
  CHECK(merger.push(4.0, "牛肉を焼く") == 2);     // a long pause: a new subtitle
  merger.finish(4.2);
  const auto& subtitles = merger.subtitles();
  REQUIRE(subtitles.size() == 3);
  CHECK(subtitles[0].text == "玉ねぎを切る");  // the most frequent reading
  CHECK(subtitles[0].start == 0.5);
  CHECK(subtitles[0].end == 2.5);
  CHECK(subtitles[0].samples == 3);
  CHECK(subtitles[1].end == 3.0);
  CHECK(subtitles[2].end == Approx(4.2));
}

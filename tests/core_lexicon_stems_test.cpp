#include <catch2/catch.hpp>

#include "src/model/lexicon.h"

using namespace foonkb;

TEST_CASE("English stems: inflections of one word meet, different words do not") {
  for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
           {"chop", "chopped"}, {"chop", "chopping"}, {"chop", "chops"}, {"slice", "sliced"}, {"slice", "slicing"},
           {"slice", "slices"}, {"fry", "fried"}, {"fry", "fries"}, {"fry", "frying"}, {"tomato", "tomatoes"},
           {"dish", "dishes"}, {"berry", "berries"}, {"stir", "stirred"}, {"add", "added"}, {"glass", "glasses"},
           {"heat", "heated"}, {"bowl", "bowls"}})
    CHECK(english_stem(a) == english_stem(b));
  CHECK(english_stem("bring") == "bring");  // too short a rest to be -ing
  CHECK(english_stem("hummus") == "hummus");
  CHECK(english_stem("cut") != english_stem("cup"));
}

TEST_CASE("Japanese verbs match their conjugations, not other words with their first kana") {
  const Lexicon lexicon({{"Cut", "cut", "", {"切る"}}, {"Place", "", "", {"入れる", "よそう"}}, {"Cook", "cooked", "", {"加熱する"}}},
                        {});
  for (const std::string text : {"切ります", "切って", "切った", "入れます", "入れて", "よそいます", "加熱して"})
    CHECK(lexicon.actions(text).size() == 1);
  CHECK(lexicon.actions("おいしそうです").empty());
  CHECK(lexicon.actions("加える").empty());
}

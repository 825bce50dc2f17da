#include <catch2/catch.hpp>

#include "src/model/identity.h"

using namespace foonkb;

namespace {

ObjectNode node(std::string label, std::vector<State> states) {
  ObjectNode result{std::move(label), std::move(states)};
  canonicalize(result);
  return result;
}

}  // namespace

TEST_CASE("labels are trimmed, collapsed and lower-cased") {
  CHECK(normalize_label("  Peanut \t  Butter ") == "peanut butter");
  CHECK(normalize_label("") == "");
  CHECK(normalize_label("玉ねぎ") == "玉ねぎ");
}

TEST_CASE("ingredient lists compare as sets") {
  ObjectNode a = node("Bread", {{"contains", {"jelly", " Peanut Butter", "jelly", ""}, ""}, {"on", {}, "plate"}});
  ObjectNode b = node("bread", {{"on", {}, "plate"}, {"contains", {"peanut  butter", "jelly"}, ""}});
  CHECK(object_key(a) == object_key(b));
  CHECK(a.states.size() == 2);
  ObjectNode c = node("bread", {{"contains", {"jelly"}, ""}, {"on", {}, "plate"}});
  CHECK(object_key(a) != object_key(c));
  CHECK(object_key(a, ReferenceLevel::States) == object_key(c, ReferenceLevel::States));
  CHECK(object_key(a, ReferenceLevel::Label) == "bread");
}

TEST_CASE("keys are injective across separators inside labels") {
  ObjectNode a = node("a|b", {});
  ObjectNode b = node("a", {{"b", {}, ""}});
  CHECK(object_key(a) != object_key(b));
  ObjectNode c = node("x", {{"in", {}, "bowl, large"}});
  ObjectNode d = node("x", {{"in", {"bowl", "large"}, ""}});
  CHECK(object_key(c) != object_key(d));
}

TEST_CASE("unit identity covers motion, both sides and in-motion flags") {
  FunctionalUnit unit{{{node("knife", {{"clean", {}, ""}}), true}, {node("bread", {}), false}},
                      "Spread",
                      {{node("bread", {{"contains", {"jelly"}, ""}}), false}}};
  FunctionalUnit reordered = unit;
  std::swap(reordered.inputs[0], reordered.inputs[1]);
  canonicalize(unit);
  canonicalize(reordered);
  CHECK(unit_key(unit) == unit_key(reordered));
  FunctionalUnit flag_changed = unit;
  flag_changed.inputs[0].in_motion = false;
  CHECK(unit_key(unit) != unit_key(flag_changed));
  FunctionalUnit other_motion = unit;
  other_motion.motion = "pour";
  CHECK(unit_key(unit) != unit_key(other_motion));
}

TEST_CASE("a goal is satisfied at the level asked for") {
  ObjectNode made = node("sandwich", {{"contains", {"jelly", "peanut butter"}, ""}, {"on", {}, "plate"}});
  ObjectNode goal = node("sandwich", {{"contains", {"jelly"}, ""}});
  CHECK(satisfies(made, goal, ReferenceLevel::Label));
  CHECK(satisfies(made, goal, ReferenceLevel::States));
  CHECK_FALSE(satisfies(made, goal, ReferenceLevel::Full));
  CHECK_FALSE(satisfies(made, node("bread", {}), ReferenceLevel::Label));
}

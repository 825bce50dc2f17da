// The property of issue 14: for labels generated from the characters the FOON formats care about
// (commas, brackets, braces, quotes, '#', '//', escapes, Unicode, spaces), an import either refuses
// the recipe, exactly when a label breaks the label rules of docs/formats.md, or accepts it, and then
// both exports (FOON text and FOON JSON) re-import to the same universe.
#include <catch2/catch.hpp>

#include <random>
#include <set>
#include <sstream>

#include "exporters/foon_json_exporter.h"
#include "exporters/foon_text_exporter.h"
#include "importers/foon_json.h"
#include "importers/foon_text.h"
#include "src/model/error.h"
#include "src/model/identity.h"
#include "src/store/store.h"
#include "tests/support/scratch.h"
#include "tests/support/universes.h"

using namespace foonkb;
using nlohmann::json;

namespace {

// The first ones the text format reserves somewhere; a tame case draws from the rest only.
bool blank(const std::string& text) { return text.find_first_not_of(' ') == std::string::npos; }
bool has_any(const std::string& text, const char* characters) { return text.find_first_of(characters) != std::string::npos; }

const std::vector<std::string> kPieces = {"{", "}", "[", "]", ",", "a, b", "a",  "Salt", " ",  "\"", "'",  "#",
                                          "//", "\\", "|", ";", "&", ":", "é", "玉ねぎ", "🧅", "in", "x y", "-",
                                          "*", "  ", "contains", "\\u"};
constexpr size_t kReserved = 6;

class Labels {
 public:
  explicit Labels(unsigned seed) : random_(seed) {}
  // Half the cases are tame: no reserved character but in objects and motions, where commas and
  // brackets are fine; the other half draw from every piece.
  void start_case() { tame_ = up_to(1) == 0; }
  std::string next(size_t most_pieces, bool free_text, bool must_have_text) {
    std::string label;
    const size_t first = tame_ && !free_text ? kReserved : 0;
    const size_t pieces = std::uniform_int_distribution<size_t>(0, most_pieces)(random_);
    for (size_t i = 0; i < pieces; ++i) label += kPieces[std::uniform_int_distribution<size_t>(first, kPieces.size() - 1)(random_)];
    // A tame label that must not be empty is not: the case then tests what it means to.
    if (tame_ && must_have_text && blank(label)) label += "x";
    return label;
  }
  size_t up_to(size_t most) { return std::uniform_int_distribution<size_t>(0, most)(random_); }

 private:
  std::mt19937 random_;
  bool tame_ = false;
};


// The rules, spelled out independently of label_problem: what the FOON text format can hold.
struct Expectation {
  bool accepted = true;
  void require(bool holds) { accepted = accepted && holds; }
};

json generated_node(Labels& labels, Expectation& expected) {
  const std::string label = labels.next(4, true, true);
  expected.require(!blank(label));
  json states = json::array();
  for (size_t s = labels.up_to(2); s > 0; --s) {
    const std::string state = s == 2 && labels.up_to(3) == 0 ? "contains" : labels.next(3, false, true);
    expected.require(!blank(state) && !has_any(state, "{}[]"));
    json ingredients = json::array();
    for (size_t i = labels.up_to(2); i > 0; --i) {
      ingredients.push_back(labels.next(2, false, false));
      expected.require(!has_any(ingredients.back().get<std::string>(), ",{}[]"));
    }
    const std::string related = labels.up_to(1) ? labels.next(3, false, false) : "";
    expected.require(!has_any(related, "{}[]"));
    expected.require(blank(related) || normalize_label(state) != "contains");
    states.push_back({{"state", state}, {"ingredients", ingredients}, {"related", related}});
  }
  return {{"label", label}, {"states", states}};
}

test::UniverseKeys keys_of(Store& store) { return test::universe_keys(store.universe()); }

ReadResult named(ReadResult read, const std::string& name, const std::string& bytes) {
  read.recipe.source.name = name;
  read.recipe.source.kind = "property";
  read.recipe.source.content_hash = name + ":" + std::to_string(std::hash<std::string>{}(bytes));
  return read;
}

}  // namespace

TEST_CASE("every export re-imports to the same universe for generated labels, and what it could not hold is refused") {
  const auto folder = test::scratch_folder("export_label_property");
  Store original = Store::open(folder / "original.db");
  Store from_text = Store::open(folder / "from_text.db");
  Store from_json = Store::open(folder / "from_json.db");
  Labels labels(20261218);
  size_t accepted = 0, refused = 0;
  for (int c = 0; c < 400; ++c) {
    Expectation expected;
    labels.start_case();
    json units = json::array();
    for (size_t u = 1 + labels.up_to(2); u > 0; --u) {
      json inputs = json::array(), outputs = json::array();
      for (size_t i = 1 + labels.up_to(1); i > 0; --i) inputs.push_back(generated_node(labels, expected));
      for (size_t o = 1 + labels.up_to(1); o > 0; --o) outputs.push_back(generated_node(labels, expected));
      const std::string motion = labels.next(4, true, true);
      expected.require(!blank(motion));
      units.push_back({{"input_nodes", inputs}, {"motion_node", motion}, {"output_nodes", outputs}});
    }
    const std::string name = "case" + std::to_string(c);
    const std::string document = units.dump();
    INFO(name << ": " << document);
    ReadResult read;
    try {
      read = named(parse_foon_json(document, name + ".json"), name, document);
    } catch (const Error& error) {
      INFO(error.what());
      CHECK_FALSE(expected.accepted);
      CHECK(error.kind() == ErrorKind::BadInput);
      ++refused;
      continue;
    }
    REQUIRE(expected.accepted);
    ++accepted;
    original.merge(read.recipe);
    const std::optional<Recipe> stored = original.recipe(name);
    REQUIRE(stored);
    std::ostringstream text, json_text;
    write_foon_text(text, *stored);
    write_foon_json(json_text, *stored);
    INFO("FOON text export:\n" << text.str());
    from_text.merge(named(parse_foon_text(text.str(), name + ".txt"), name, text.str()).recipe);
    from_json.merge(named(parse_foon_json(json_text.str(), name + ".json"), name, json_text.str()).recipe);
    REQUIRE(keys_of(from_text) == keys_of(original));
    REQUIRE(keys_of(from_json) == keys_of(original));
  }
  // Both outcomes occur often enough for the property to mean something.
  CHECK(accepted >= 50);
  CHECK(refused >= 50);
}

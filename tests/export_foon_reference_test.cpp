// FOON text and JSON as the FOON world reads them. The reference loader (foon_api's
// _constructFOON, FOON_classes.py) is re-stated here, rule for rule, so that the test needs no
// Python: a file is merged into a universal FOON the way the reference merges it, and exporting a
// recipe and merging the export with its original must add nothing.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <tuple>

#include "importers/foon_json.h"
#include "importers/foon_text.h"
#include "src/model/error.h"
#include "src/model/identity.h"
#include "src/store/store.h"
#include "tests/support/commands.h"
#include "tests/support/corpus.h"
#include "tests/support/files.h"
#include "tests/support/scratch.h"
#include "tests/support/universes.h"

using namespace foonkb;
using namespace foonkb::test;

namespace {

// The reference's universal FOON at hierarchy level 3.
class ReferenceFoon {
 public:
  struct Object {
    int id = 0;
    std::vector<std::tuple<int, std::string, std::optional<std::string>>> states;  // id, label, related
    std::vector<std::string> ingredients;  // sorted, as split: never trimmed
  };
  struct Unit {
    std::vector<size_t> inputs, outputs;  // indices into objects()
    int motion = -1;
  };

  const std::vector<Object>& objects() const { return objects_; }
  const std::vector<Unit>& units() const { return units_; }

  // _loadFOON_txt: the object line splits at the letter O, a state line at the letter S, a motion
  // line at M, then at tabs; "{...}" in the third field of a state line is the object's ingredient
  // list, split at commas; "[...]" there is the related object.
  void load_text(const std::string& text) {
    std::istringstream lines(text);
    std::string line;
    std::optional<Object> object;
    std::string in_motion;
    bool input = true;
    Unit unit;
    auto add_object = [&] { add_to(unit, input, *object); };
    while (std::getline(lines, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.rfind("# Source:", 0) == 0) continue;
      if (line.rfind("//", 0) == 0) {
        if (object) add_object();
        if (unit.motion < 0 || unit.inputs.empty() || unit.outputs.empty()) continue;  // as the reference: no reset
        add_unit(unit);
        unit = {};
        input = true;
        object.reset();
      } else if (line.rfind("O", 0) == 0) {
        if (object) add_object();
        const auto parts = split(split(line, 'O').at(1), '\t');
        object = Object{std::stoi(parts.at(0))};
        in_motion = parts.at(2);
      } else if (line.rfind("S", 0) == 0) {
        std::vector<std::string> parts;
        for (const std::string& part : split(split(line, 'S').at(1), '\t'))
          if (!part.empty()) parts.push_back(part);
        std::optional<std::string> related;
        std::vector<std::string> ingredients;
        if (parts.size() > 2) {
          if (parts[2].find('{') != std::string::npos) {
            ingredients = split(split(split(parts[2], '{').at(1), '}').at(0), ',');
            std::sort(ingredients.begin(), ingredients.end());
          } else if (parts[2].find('[') != std::string::npos) {
            related = split(split(parts[2], '[').at(1), ']').at(0);
          }
        }
        add_state(*object, {std::stoi(parts.at(0)), parts.at(1), related});
        if (!ingredients.empty()) object->ingredients = ingredients;
      } else if (line.rfind("M", 0) == 0) {
        if (object) add_object();
        object.reset();
        std::vector<std::string> parts;
        for (const std::string& part : split(split(line, 'M').at(1), '\t'))
          if (!part.empty()) parts.push_back(part);
        unit.motion = std::stoi(parts.at(0));
        input = false;
      }
    }
  }

  // _loadFOON_json: ids from object_id, state_id and motion_id; the object's ingredients as listed.
  void load_json(const nlohmann::json& document) {
    for (const auto& value : document.at("functional_units")) {
      Unit unit;
      auto add_side = [&](const nlohmann::json& nodes, bool input) {
        for (const auto& node : nodes) {
          Object object{node.at("object_id").get<int>()};
          for (const auto& state : node.at("object_states")) {
            std::optional<std::string> related;
            if (state.contains("relative_object")) related = state["relative_object"].get<std::string>();
            add_state(object, {state.at("state_id").get<int>(), state.at("state_label").get<std::string>(), related});
          }
          object.ingredients = node.at("ingredients").get<std::vector<std::string>>();
          std::sort(object.ingredients.begin(), object.ingredients.end());  // isSameIngredients sorts
          add_to(unit, input, object);
        }
      };
      add_side(value.at("input_nodes"), true);
      unit.motion = std::stoi(value.at("motion_node").at("motion_id").get<std::string>());
      add_side(value.at("output_nodes"), false);
      add_unit(unit);
    }
  }

 private:
  static std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    size_t begin = 0;
    for (size_t end; (end = text.find(separator, begin)) != std::string::npos; begin = end + 1)
      parts.push_back(text.substr(begin, end - begin));
    parts.push_back(text.substr(begin));
    return parts;
  }

  // Object.addNewState: a state equal in id, label and related object is a duplicate.
  static void add_state(Object& object, const std::tuple<int, std::string, std::optional<std::string>>& state) {
    if (std::find(object.states.begin(), object.states.end(), state) == object.states.end()) object.states.push_back(state);
  }

  // Object.equals_lvl3: same object id, isSameStates (counted pairs of equal states) and
  // isSameIngredients (the same sorted lists).
  static bool same_object(const Object& a, const Object& b) {
    if (a.id != b.id || a.states.size() != b.states.size()) return false;
    size_t count = 0;
    for (const auto& s : a.states) count += static_cast<size_t>(std::count(b.states.begin(), b.states.end(), s));
    if (count != b.states.size()) return false;
    if (a.ingredients.size() != b.ingredients.size()) return false;
    size_t found = 0;
    for (const auto& ingredient : b.ingredients)
      found += std::find(a.ingredients.begin(), a.ingredients.end(), ingredient) != a.ingredients.end();
    return found == a.ingredients.size();
  }

  // FunctionalUnit.equals_lvl3: counted pairs of equal inputs and of equal outputs, the same motion id.
  bool same_side(const std::vector<size_t>& a, const std::vector<size_t>& b) const {
    size_t count = 0;
    for (size_t x : a)
      for (size_t y : b) count += same_object(objects_[x], objects_[y]);
    return count == a.size() && a.size() == b.size();
  }

  // _addObjectToFOON: the universe's equal node, else a new one; a unit lists a node once.
  void add_to(Unit& unit, bool input, const Object& object) {
    size_t index = objects_.size();
    for (size_t i = 0; i < objects_.size(); ++i)
      if (same_object(objects_[i], object)) index = i;
    if (index == objects_.size()) objects_.push_back(object);
    auto& side = input ? unit.inputs : unit.outputs;
    if (std::find(side.begin(), side.end(), index) == side.end()) side.push_back(index);
  }

  // _checkIfFUExists at level 3.
  void add_unit(const Unit& unit) {
    for (const Unit& known : units_)
      if (known.motion == unit.motion && same_side(known.inputs, unit.inputs) && same_side(known.outputs, unit.outputs)) return;
    units_.push_back(unit);
  }

  std::vector<Object> objects_;
  std::vector<Unit> units_;
};

struct Counts {
  size_t units = 0, objects = 0;
  bool operator==(const Counts&) const = default;
};

Counts counts_of(const ReferenceFoon& foon) { return {foon.units().size(), foon.objects().size()}; }

std::ostream& operator<<(std::ostream& out, const Counts& counts) {
  return out << counts.units << " units, " << counts.objects << " objects";
}

// The corpus imported once per test process (CTest runs each test case in its own, some at once:
// each gets a folder named after its process).
const std::filesystem::path& corpus_database() {
  static const std::filesystem::path database = [] {
    const auto corpus = corpus_folder();
    const auto folder = scratch_folder("export_foon_reference/" + std::to_string(::getpid()));
    std::string files;
    for (const auto& file : corpus_files(corpus)) files += " " + quoted(file.string());
    const auto imported = run_foonkb(folder, "import --quiet --skip-bad-units" + files, (folder / "kb.db").string());
    INFO(imported.output);
    REQUIRE(imported.exit_code == 0);
    return folder / "kb.db";
  }();
  return database;
}

std::string exported(const std::string& arguments) {
  const auto result = run_foonkb(corpus_database().parent_path(), "export " + arguments, corpus_database().string());
  INFO(result.output);
  REQUIRE(result.exit_code == 0);
  return result.output;
}

// The corpus's id of each O, S and M label (the FOON-111 files give each label one id).
std::map<std::string, int> corpus_ids(char kind) {
  std::map<std::string, int> ids;
  const std::regex line(std::string("^") + kind + "([0-9]+)\t([^\t\r]*)");
  for (const auto& file : corpus_files(corpus_folder())) {
    std::istringstream lines(read_file(file));
    std::smatch match;
    for (std::string text; std::getline(lines, text);)
      if (std::regex_search(text, match, line)) ids.emplace(normalize_label(match[2].str()), std::stoi(match[1].str()));
  }
  return ids;
}

}  // namespace

TEST_CASE("the reference's rules: a corpus recipe exported as FOON text and merged with its original adds nothing") {
  const std::string original = read_file(corpus_folder() / "0001-whipped_cream.txt");
  ReferenceFoon alone;
  alone.load_text(original);
  CHECK(counts_of(alone) == Counts{8, 22});

  const std::string text = exported("--format foon --recipe 0001-whipped_cream");
  CHECK_THAT(text, Catch::StartsWith("# Source:\thttp://foonets.com/foon_subgraphs/subgraphs/0001-whipped_cream.mp4\n"
                                     "# Source:\thttps://www.youtube.com/watch?v=jWvoUR_s1Vs\n//\n"));
  CHECK_THAT(text, Catch::Contains("O227\theavy cream\t1\n") && Catch::Contains("S23\tcontains\t{heavy cream,refined sugar}\n"));
  CHECK_THAT(text, Catch::Contains("M92\tturn on\t1:10\t1:11\n"));
  ReferenceFoon merged;
  merged.load_text(original);
  merged.load_text(text);
  CHECK(counts_of(merged) == Counts{8, 22});
}

// The reference tells apart what the store keeps as one: an ingredient list written with spaces
// ("{jelly, peanut butter}" beside "{peanut butter,jelly}"), an empty related object ("on []"
// beside "on"), and, of two states with ingredient lists, the one written last. 14 corpus recipes
// write such things; their exports (in the store's one spelling) add nodes to their originals.
TEST_CASE("the reference's rules: every corpus recipe's FOON text export but those with the reference's spelling quirks merges into its original without adding") {
  size_t recipes = 0;
  std::vector<std::string> adding;
  for (const auto& file : corpus_files(corpus_folder())) {
    const std::string name = file.stem().string();
    const std::string original = read_file(file);
    ReferenceFoon alone, merged;
    alone.load_text(original);
    merged.load_text(original);
    merged.load_text(exported("--format foon --recipe " + quoted(name)));
    ++recipes;
    if (!(counts_of(merged) == counts_of(alone))) {
      std::ostringstream why;
      why << name << ": " << counts_of(alone) << " alone, " << counts_of(merged) << " merged";
      adding.push_back(why.str());
    }
  }
  CHECK(recipes == 100);
  INFO(adding.size() << " recipes add:\n" << [&] { std::string all; for (auto& a : adding) all += a + "\n"; return all; }());
  CHECK(adding.size() <= 14);

}

TEST_CASE("the reference's JSON layout: written with the dataset's ids, merged with the original text it adds nothing, and read back") {
  const std::string json_text = exported("--format foon-json --recipe 0001-whipped_cream");
  const nlohmann::json document = nlohmann::json::parse(json_text);
  REQUIRE(document.at("functional_units").size() == 8);
  CHECK(document.at("source").size() == 2);
  const auto& pour = document["functional_units"][2];
  CHECK(pour["motion_node"]["motion_id"] == "54");
  CHECK(pour["motion_node"]["motion_label"] == "pour");
  CHECK(pour["input_nodes"][0]["object_label"] == "carton");
  CHECK(pour["input_nodes"][0]["ingredients"] == nlohmann::json::array({"heavy cream"}));
  CHECK(pour["input_nodes"][1]["object_id"] == 227);
  CHECK(pour["input_nodes"][1]["object_in_motion"] == "1");

  ReferenceFoon merged;
  merged.load_text(read_file(corpus_folder() / "0001-whipped_cream.txt"));
  merged.load_json(document);
  CHECK(counts_of(merged) == Counts{8, 22});

  const Recipe back = parse_foon_json(json_text, "whipped_cream.json").recipe;
  const Recipe text_back = parse_foon_text(exported("--format foon --recipe 0001-whipped_cream"), "w.txt").recipe;
  CHECK(unit_keys(back) == unit_keys(text_back));
  REQUIRE(back.units.size() == 8);
  CHECK(back.units[1].span.start_raw == "1:10");
  CHECK(back.units[1].span.start_seconds == Approx(70.0));
  CHECK(back.units[2].unit.inputs[1].node.foon_id == 227);
  CHECK(back.units[2].unit.motion_foon_id == 54);
}

TEST_CASE("the reference's JSON layout: an unknown key is refused with its JSON path") {
  const std::string text = R"({"functional_units": [{"input_nodes": [{"object_id": 1, "object_label": "bowl",
      "object_states": [{"state_id": 2, "state_label": "empty", "colour": "red"}], "ingredients": []}],
      "motion_node": {"motion_id": "3", "motion_label": "pick-and-place"}, "output_nodes": []}]})";
  try {
    parse_foon_json(text, "bad.json");
    FAIL("an unknown key was accepted");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    CHECK(error.where().field == "/functional_units/0/input_nodes/0/object_states/0/colour");
  }
}

TEST_CASE("the store keeps every corpus object's dataset id, also for labels first seen as an ingredient") {
  Store store = Store::open(corpus_database());
  const auto ids = corpus_ids('O');
  const Universe universe = store.universe();
  size_t checked = 0;
  std::vector<std::string> wrong;
  for (const ObjectNode& node : universe.objects) {
    auto expected = ids.find(node.label);
    if (expected == ids.end()) continue;
    ++checked;
    if (node.foon_id != expected->second) wrong.push_back(node.label + " O" + std::to_string(node.foon_id));
  }
  CHECK(checked == universe.objects.size());
  INFO(wrong.size() << " labels, e.g. " << (wrong.empty() ? "" : wrong.front()));
  CHECK(wrong.empty());
  int largest = 0;
  for (const auto& [label, id] : ids) largest = std::max(largest, id);
  CHECK(store.next_foon_ids().object == largest + 1);
}

TEST_CASE("the universe export keeps the corpus's motion ids and times, and new labels get ids above the corpus's") {
  // A plain FOON JSON recipe (no ids, as a planner writes one) beside the corpus, in a copy of its database.
  const auto folder = scratch_folder("export_foon_reference_universe/" + std::to_string(::getpid()));
  std::filesystem::copy_file(corpus_database(), folder / "kb.db");
  write_file(folder / "robot.json", R"([{"input_nodes": [{"label": "left hand empty", "states": ["gripper free"]},
      {"label": "heavy cream", "states": [{"state": "in", "related": "carton"}]}], "motion_node": "pick",
      "output_nodes": [{"label": "heavy cream", "states": [{"state": "in", "related": "left hand"}]}]}])");
  const auto imported = run_foonkb(folder, "import robot.json", (folder / "kb.db").string());
  INFO(imported.output);
  REQUIRE(imported.exit_code == 0);
  const auto result = run_foonkb(folder, "export --format foon", (folder / "kb.db").string());
  REQUIRE(result.exit_code == 0);
  const std::string& text = result.output;

  const auto object_ids = corpus_ids('O'), state_ids = corpus_ids('S'), motion_ids = corpus_ids('M');
  auto largest = [](const std::map<std::string, int>& ids) {
    int most = 0;
    for (const auto& [label, id] : ids) most = std::max(most, id);
    return most;
  };
  // Every id the export writes names one label (a bundled "label*" motion shares its label's id),
  // and that is the corpus's label for that id.
  std::map<std::pair<char, int>, std::set<std::string>> labels;
  std::istringstream lines(text);
  const std::regex line("^([OSM])([0-9]+)\t([^\t]*)");
  std::smatch match;
  for (std::string row; std::getline(lines, row);)
    if (std::regex_search(row, match, line)) {
      std::string label = match[3].str();
      if (match[1] == "M" && !label.empty() && label.back() == '*') label.pop_back();
      labels[{match[1].str()[0], std::stoi(match[2].str())}].insert(label);
    }
  size_t shared = 0;
  for (const auto& [id, names] : labels) {
    INFO(id.first << id.second);
    CHECK(names.size() == 1);
    shared += names.size() > 1;
  }
  CHECK(shared == 0);
  CHECK(labels.at({'M', 54}) == std::set<std::string>{"pour"});
  CHECK(labels.at({'O', 227}) == std::set<std::string>{"heavy cream"});
  for (const auto& [kind, label, ids] : {std::tuple{'O', "left hand empty", &object_ids}, std::tuple{'S', "gripper free", &state_ids},
                                         std::tuple{'M', "pick", &motion_ids}}) {
    INFO(kind << " " << label);
    CHECK(ids->count(label) == 0);
    int written = -1;
    for (const auto& [id, names] : labels)
      if (id.first == kind && names.count(label)) written = id.second;
    CHECK(written > largest(*ids));
  }
  CHECK_THAT(text, Catch::Contains("M92\tturn on\t1:10\t1:11\n"));
  CHECK_THAT(text, Catch::Contains("# Source:\thttps://www.youtube.com/watch?v=jWvoUR_s1Vs\n"));
}

// tree orders its steps as a cook would: of the valid orders, the source recipe's. A recipe alone in
// a knowledge base, its goal asked with the kitchen the recipe starts from, gives the recipe's units
// in the recipe's order: the project's recipes and, with $FOON_CORPUS_DIR, the corpus's first twenty.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/support/commands.h"
#include "tests/support/corpus.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using namespace foonkb::test;
using nlohmann::json;

namespace {

json run_json(const std::filesystem::path& folder, const std::string& arguments) {
  const CommandResult result = run_foonkb(folder, arguments + " --json 2>/dev/null", (folder / "kb.db").string());
  INFO(arguments << "\n" << result.output);
  REQUIRE(result.exit_code == 0);
  return json::parse(result.output);
}

// A unit as both commands print it: its motion and its outputs' labels and states.
std::string unit_text(const json& unit) {
  std::vector<std::string> outputs;
  for (const json& output : unit["outputs"]) outputs.push_back(output["label"].dump() + output["states"].dump());
  std::sort(outputs.begin(), outputs.end());
  return unit["motion"].get<std::string>() + json(outputs).dump();
}

// The positions in the recipe of the tree's steps for the recipe's goal.
std::vector<size_t> tree_positions(const std::filesystem::path& recipe_file) {
  const std::filesystem::path folder = scratch_folder("tree_order/" + recipe_file.stem().string());
  REQUIRE(run_foonkb(folder, "import --quiet --skip-bad-units " + quoted(recipe_file.string()), (folder / "kb.db").string())
              .exit_code == 0);
  const json recipes = run_json(folder, "recipes");
  const json& goal = recipes.at(0).at("goals").at(0);
  std::string arguments = "tree --goal " + quoted(goal["label"].get<std::string>());
  for (const json& state : goal["states"]) arguments += " --state " + quoted(state.get<std::string>());
  const json tree = run_json(folder, arguments);
  const json recipe = run_json(folder, "show recipe " + quoted(recipes[0]["name"].get<std::string>()));
  std::map<std::string, size_t> first_position;
  for (size_t position = 0; position < recipe["units"].size(); ++position)
    first_position.emplace(unit_text(recipe["units"][position]), position);
  std::vector<size_t> positions;
  for (const json& step : tree["steps"]) {
    auto found = first_position.find(unit_text(step));
    INFO(unit_text(step));
    REQUIRE(found != first_position.end());
    positions.push_back(found->second);
  }
  return positions;
}

}  // namespace

TEST_CASE("tree keeps the source recipe's order of units when several orders are valid") {
  for (const std::string name : {"gyudon", "miso_soup", "scrambled_eggs", "peanut_butter_sandwich"}) {
    const std::vector<size_t> positions = tree_positions(project_recipe(name));
    INFO(name);
    CHECK(!positions.empty());
    CHECK(std::is_sorted(positions.begin(), positions.end()));
  }
}

TEST_CASE("tree keeps the source recipe's order on the corpus's recipes") {
  const std::vector<std::filesystem::path> files = corpus_files(corpus_folder());
  for (size_t i = 0; i < files.size() && i < 20; ++i) {
    const std::vector<size_t> positions = tree_positions(files[i]);
    INFO(files[i].filename().string());
    CHECK(positions.size() > 1);
    CHECK(std::is_sorted(positions.begin(), positions.end()));
  }
}

// The FOON-111 corpus ($FOON_CORPUS_DIR): every file imports, 1,954 unit occurrences, one unit
// (without outputs, in 0018-barbecue-style_country_ribs) skipped.
#include <catch2/catch.hpp>

#include <algorithm>
#include <iostream>

#include "importers/foon_text.h"
#include "src/model/identity.h"
#include "src/store/store.h"
#include "tests/support/corpus.h"
#include "tests/support/scratch.h"

using namespace foonkb;

TEST_CASE("every corpus file imports with 1,954 occurrences and one unit skipped") {
  const auto folder = test::corpus_folder();
  const auto files = test::corpus_files(folder);
  REQUIRE(files.size() == 100);
  size_t occurrences = 0, tagged = 0;
  std::vector<std::string> skipped, warnings;
  std::vector<Recipe> recipes;
  for (const auto& file : files) {
    ReadResult result = read_foon_text(file);
    occurrences += result.recipe.units.size();
    skipped.insert(skipped.end(), result.skipped_units.begin(), result.skipped_units.end());
    warnings.insert(warnings.end(), result.recipe.warnings.begin(), result.recipe.warnings.end());
    for (const auto& occurrence : result.recipe.units)
      for (const auto& output : occurrence.unit.outputs) tagged += output.category_tag.has_value();
    recipes.push_back(std::move(result.recipe));
  }
  CHECK(occurrences == 1954);
  REQUIRE(skipped.size() == 1);
  CHECK(skipped[0].find("0018-barbecue-style_country_ribs.txt:") != std::string::npos);
  CHECK(skipped[0].find("no output objects") != std::string::npos);
  CHECK(tagged == 100);  // one category tag per file, on the final product
  // The malformed times are kept and warned about.
  auto warned = [&](const std::string& text) {
    return std::any_of(warnings.begin(), warnings.end(), [&](const std::string& w) { return w.find(text) != std::string::npos; });
  };
  CHECK(warned("'3:0s7'"));
  CHECK(warned("'1:116'"));
  CHECK(warned("before start"));

  auto store = Store::open(test::scratch_folder("corpus") / "kb.db");
  size_t units_new = 0;
  store.transaction([&] {
    for (const Recipe& recipe : recipes) units_new += store.merge(recipe).units_new;
  });
  StoreStats stats = store.stats();
  CHECK(stats.recipes == 100);
  CHECK(stats.occurrences == 1954);
  CHECK(stats.units == units_new);
  CHECK(stats.units < 1954);  // recipes share units
  Universe universe = store.universe();
  CHECK(universe.units.size() == stats.units);
  CHECK(universe.objects.size() == stats.object_nodes);
  size_t goals = 0;
  for (const auto& recipe : universe.recipes) goals += recipe.goals.size();
  CHECK(goals == 100);
  // The load orders states by their stored keys instead of canonicalizing: every node must come out
  // canonical, and be the node the store has under its id.
  size_t not_canonical = 0, differing = 0;
  for (size_t i = 0; i < universe.objects.size(); ++i) {
    ObjectNode canonical = universe.objects[i];
    canonicalize(canonical);
    const ObjectNode& loaded = universe.objects[i];
    bool same = canonical.label == loaded.label && canonical.states.size() == loaded.states.size();
    for (size_t s = 0; same && s < loaded.states.size(); ++s)
      same = state_key(canonical.states[s]) == state_key(loaded.states[s]) &&
             canonical.states[s].ingredients == loaded.states[s].ingredients;
    not_canonical += !same;
    differing += object_key(store.object(universe.object_ids[i])->node) != object_key(universe.objects[i]);
  }
  CHECK(not_canonical == 0);
  CHECK(differing == 0);
  std::cout << "corpus: " << stats.units << " units, " << stats.object_nodes << " object nodes, "
            << warnings.size() << " warnings\n";
}

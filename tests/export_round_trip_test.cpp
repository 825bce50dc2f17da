// Round trip through the binary, as a user runs it: import the corpus, export every recipe as FOON
// text, import those files into a fresh database, and get the same universe (counts and keys).
#include <catch2/catch.hpp>

#include <set>

#include "src/model/identity.h"
#include "src/store/store.h"
#include "tests/support/commands.h"
#include "tests/support/corpus.h"
#include "tests/support/scratch.h"

using namespace foonkb;

namespace {

struct UniverseKeys {
  std::set<std::string> objects, units;
  std::set<std::pair<std::string, size_t>> recipes;  // name, unit occurrences
};

UniverseKeys keys_of(const std::filesystem::path& database) {
  Store store = Store::open(database);
  const Universe universe = store.universe();
  UniverseKeys keys;
  for (const ObjectNode& node : universe.objects) keys.objects.insert(object_key(node));
  for (const UniverseUnit& stored : universe.units) {
    FunctionalUnit unit;
    unit.motion = stored.motion;
    for (const UnitEdge& edge : stored.inputs) unit.inputs.push_back({universe.objects[edge.object], edge.in_motion});
    for (const UnitEdge& edge : stored.outputs) unit.outputs.push_back({universe.objects[edge.object], edge.in_motion});
    keys.units.insert(unit_key(unit));
  }
  for (const UniverseRecipe& recipe : universe.recipes) keys.recipes.insert({recipe.name, recipe.units.size()});
  return keys;
}

// The folder's FOON text files as quoted shell words.
std::string quoted_files(const std::filesystem::path& folder) {
  std::string words;
  for (const auto& file : test::corpus_files(folder)) words += " " + test::quoted(file.string());
  return words;
}

}  // namespace

TEST_CASE("corpus round trip: export each recipe as FOON text, import into a fresh database, same universe") {
  const auto corpus = test::corpus_folder();
  const auto folder = test::scratch_folder("export_round_trip");
  const auto first = folder / "first.db", second = folder / "second.db";
  const auto exported = folder / "exported";
  std::filesystem::create_directories(exported);

  const auto imported = test::run_foonkb(folder, "import --quiet --skip-bad-units" + quoted_files(corpus), first.string());
  INFO(imported.output);
  REQUIRE(imported.exit_code == 0);

  const UniverseKeys original = keys_of(first);
  REQUIRE(original.recipes.size() == 100);
  for (const auto& [name, occurrences] : original.recipes) {
    const auto written = test::run_foonkb(
        folder, "export --format foon --recipe " + test::quoted(name) + " --out " + test::quoted((exported / (name + ".txt")).string()),
        first.string());
    INFO(name << ": " << written.output);
    REQUIRE(written.exit_code == 0);
  }
  const auto reimported = test::run_foonkb(folder, "import --quiet" + quoted_files(exported), second.string());
  INFO(reimported.output);
  REQUIRE(reimported.exit_code == 0);

  const UniverseKeys copy = keys_of(second);
  CHECK(copy.objects.size() == original.objects.size());
  CHECK(copy.units.size() == original.units.size());
  CHECK(copy.objects == original.objects);
  CHECK(copy.units == original.units);
  CHECK(copy.recipes == original.recipes);
}

// Round trip through the binary, as a user runs it: import the corpus, export every recipe as FOON
// text, import those files into a fresh database, and get the same universe (counts and keys).
#include <catch2/catch.hpp>

#include <set>

#include "src/model/identity.h"
#include "src/store/store.h"
#include "tests/support/commands.h"
#include "tests/support/corpus.h"
#include "tests/support/scratch.h"
#include "tests/support/universes.h"

using namespace foonkb;

namespace {

struct UniverseKeys {
  test::UniverseKeys nodes_and_units;
  std::set<std::pair<std::string, size_t>> recipes;  // name, unit occurrences
};

UniverseKeys keys_of(const std::filesystem::path& database) {
  Store store = Store::open(database);
  const Universe universe = store.universe();
  UniverseKeys keys{test::universe_keys(universe), {}};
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
  CHECK(copy.nodes_and_units.objects.size() == original.nodes_and_units.objects.size());
  CHECK(copy.nodes_and_units.units.size() == original.nodes_and_units.units.size());
  CHECK(copy.nodes_and_units.objects == original.nodes_and_units.objects);
  CHECK(copy.nodes_and_units.units == original.nodes_and_units.units);
  CHECK(copy.recipes == original.recipes);
}

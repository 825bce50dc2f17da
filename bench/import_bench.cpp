// Import+merge speed: the FOON corpus ($FOON_CORPUS_DIR, else ./data/foon) read and merged into a
// fresh database, then synthetic universes x10, x100, x1000 the corpus (bench/synthetic_corpus.h)
// merged in one transaction each. Usage: import_bench [largest multiple, default 1000].
// One line per figure; peak memory from getrusage. The synthetic figures time reading the copies
// and merging them, commit included; making each copy (before it is merged) is timed apart.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/measure.h"
#include "bench/synthetic_corpus.h"
#include "importers/recipe_reader.h"
#include "src/store/store.h"

using namespace foonkb;
using namespace foonkb::bench;

namespace {

size_t occurrences(const std::vector<Recipe>& recipes) {
  size_t count = 0;
  for (const Recipe& recipe : recipes) count += recipe.units.size();
  return count;
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path corpus = "data/foon";  // from the project root, when no corpus is named
  if (const char* folder = std::getenv("FOON_CORPUS_DIR"); folder && *folder) corpus = folder;
  if (!std::filesystem::is_directory(corpus)) {
    std::fprintf(stderr, "import_bench: set FOON_CORPUS_DIR to the FOON-111 folder (or run from the project root)\n");
    return 1;
  }
  size_t largest = 1000;
  CLI::App app("Import+merge speed on the corpus and synthetic universes");
  app.add_option("largest", largest, "largest synthetic multiple of the corpus (10, 100, 1000)");
  CLI11_PARSE(app, argc, argv);
  const std::filesystem::path work = std::filesystem::temp_directory_path() / "foonkb_import_bench";
  std::filesystem::create_directories(work);

  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(corpus))
    if (entry.path().extension() == ".txt") files.push_back(entry.path());
  std::sort(files.begin(), files.end());

  // The corpus as the import command does it: read every file and merge, one transaction.
  std::vector<Recipe> recipes;
  {
    auto store = Store::open(fresh_database(work, "corpus"));
    const auto start = Clock::now();
    const double cpu_start = cpu_seconds();
    store.transaction([&] {
      for (const auto& file : files) {
        recipes.push_back(read_recipe_file(file).recipe);
        store.merge(recipes.back());
      }
    });
    const double elapsed = seconds_since(start), cpu = cpu_seconds() - cpu_start;
    std::printf("corpus import+merge: %zu files, %zu units in %.3f s wall, %.3f s cpu (%.0f units/s wall)\n", files.size(),
                occurrences(recipes), elapsed, cpu, occurrences(recipes) / elapsed);
  }
  const std::set<std::string> shared = shared_labels(recipes, 10);
  for (size_t copies : {size_t{10}, size_t{100}, size_t{1000}}) {
    if (copies > largest) break;
    auto store = Store::open(fresh_database(work, std::to_string(copies) + "x"));
    const auto start = Clock::now();
    const double cpu_start = cpu_seconds();
    double generation = 0, generation_cpu = 0;  // making the copies, not part of the merge figures
    size_t units = 0;
    std::vector<Recipe> copy;
    store.transaction([&] {
      for (size_t k = 0; k < copies; ++k) {  // copy by copy, so that memory holds one copy only
        const auto generation_start = Clock::now();
        const double generation_cpu_start = cpu_seconds();
        copy = synthetic_copy(recipes, shared, k);  // freeing the previous copy is timed here too
        generation += seconds_since(generation_start);
        generation_cpu += cpu_seconds() - generation_cpu_start;
        for (const Recipe& recipe : copy) units += store.merge(recipe).units_seen;
      }
    });  // the commit, with its index builds, is part of the merge
    const double elapsed = seconds_since(start) - generation, cpu = cpu_seconds() - cpu_start - generation_cpu;
    const StoreStats stats = store.stats(0);
    std::printf("x%zu merge: %zu units (%zu distinct, %zu object nodes) in %.3f s wall, %.3f s cpu (%.0f units/s wall, %.0f units/s cpu); "
                "making the copies took another %.3f s wall, %.3f s cpu\n",
                copies, units, stats.units, stats.object_nodes, elapsed, cpu, units / elapsed, units / cpu, generation,
                generation_cpu);
  }
  std::printf("peak memory: %.1f MiB\n", peak_mebibytes());
  return 0;
}

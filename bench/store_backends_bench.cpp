// SQLite and PostgreSQL side by side, in one run: the corpus import ($FOON_CORPUS_DIR), the xN
// synthetic universe (bench/synthetic_corpus.h, default x100) imported by 1, 2 and 4 concurrent
// worker processes (worker w merges copies k = w mod workers, one transaction per copy), and
// retrieval as `foonkb tree` runs it (open, universe load, graph, default kitchen, optimal tree)
// for every corpus goal: p50 and p99. One line per figure.
//   store_backends_bench --postgres postgresql:///postgres?host=DIR [--copies 100]
// The PostgreSQL URL names a maintenance database of a server on which the bench may create and
// drop databases named foonkb_bench_*; bench/store_backends starts a private one for it.
#include <libpq-fe.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/corpus_files.h"
#include "bench/measure.h"
#include "bench/synthetic_corpus.h"
#include "importers/recipe_reader.h"
#include "src/graph/retrieval.h"
#include "src/model/error.h"
#include "src/store/store.h"

using namespace foonkb;
using namespace foonkb::bench;

namespace {

// Runs one statement on the server's maintenance database (CREATE / DROP DATABASE).
void run_on_server(const std::string& url, const std::string& sql) {
  PGconn* connection = PQconnectdb(url.c_str());
  PQsetNoticeProcessor(connection, [](void*, const char*) {}, nullptr);  // "does not exist, skipping"
  PGresult* result = PQexec(connection, sql.c_str());
  const bool ok = PQresultStatus(result) == PGRES_COMMAND_OK;
  const std::string message = ok ? "" : PQerrorMessage(connection);
  PQclear(result);
  PQfinish(connection);
  if (!ok) throw Error(ErrorKind::Failed, sql + ": " + message);
}

// The URL of database `name` on the server of `url` (its path replaced).
std::string database_url(const std::string& url, const std::string& name) {
  const size_t scheme = url.find("://");
  const size_t path = url.find('/', scheme + 3);
  const size_t query = url.find('?', path);
  return url.substr(0, path + 1) + name + (query == std::string::npos ? "" : url.substr(query));
}

struct Backend {
  std::string name;      // "sqlite", "postgresql"
  std::string server;    // PostgreSQL: the maintenance database's URL
  std::filesystem::path work;

  // A new, empty database for `label`.
  std::string fresh(const std::string& label) const {
    if (server.empty()) return fresh_database(work, "backends-" + label).string();
    const std::string database = "foonkb_bench_" + label;
    run_on_server(server, "DROP DATABASE IF EXISTS " + database + " WITH (FORCE)");
    run_on_server(server, "CREATE DATABASE " + database);
    return database_url(server, database);
  }
};

size_t occurrences(const std::vector<Recipe>& recipes) {
  size_t count = 0;
  for (const Recipe& recipe : recipes) count += recipe.units.size();
  return count;
}

// `workers` processes merging their share of `copies` copies into `database` at once; wall seconds.
double concurrent_import(const std::string& database, const std::vector<Recipe>& corpus, size_t copies, size_t workers) {
  Store::open(database);  // the schema, before the workers race for it
  const std::set<std::string> shared = shared_labels(corpus, 10);
  const auto start = Clock::now();
  std::vector<pid_t> children;
  for (size_t w = 0; w < workers; ++w) {
    const pid_t child = fork();
    if (child == 0) {
      try {
        Store store = Store::open(database);
        for (size_t k = w; k < copies; k += workers) {
          const std::vector<Recipe> copy = synthetic_copy(corpus, shared, k);
          store.transaction([&] {
            for (const Recipe& recipe : copy) store.merge(recipe);
          });
        }
      } catch (const std::exception& error) {
        std::fprintf(stderr, "worker %zu: %s\n", w, error.what());
        _exit(1);
      }
      _exit(0);
    }
    children.push_back(child);
  }
  bool failed = false;
  for (const pid_t child : children) {
    int status = 0;
    waitpid(child, &status, 0);
    failed = failed || !WIFEXITED(status) || WEXITSTATUS(status) != 0;
  }
  if (failed) throw Error(ErrorKind::Failed, "a worker failed");
  return seconds_since(start);
}

void bench_backend(const Backend& backend, const std::vector<Recipe>& corpus, size_t copies) {
  const char* name = backend.name.c_str();
  {  // the corpus, as foonkb import does it: one transaction
    const std::string database = backend.fresh("corpus");
    Store store = Store::open(database);
    const auto start = Clock::now();
    store.transaction([&] {
      for (const Recipe& recipe : corpus) store.merge(recipe);
    });
    const double elapsed = seconds_since(start);
    std::printf("%s corpus import: %zu files, %zu units in %.3f s (%.0f units/s)\n", name, corpus.size(), occurrences(corpus),
                elapsed, occurrences(corpus) / elapsed);

    // Retrieval as foonkb tree runs it, for every goal of the corpus.
    std::vector<double> milliseconds;
    size_t goals = 0, no_tree = 0;
    const size_t recipes = Store::open(database).universe().recipes.size();
    for (size_t r = 0; r < recipes; ++r) {
      const auto begin = Clock::now();
      Store reader = Store::open(database);
      const Universe universe = reader.universe();
      for (const RecipeGoal& goal : universe.recipes[r].goals) {
        const UniverseGraph graph(universe);
        const AvailableObjects kitchen = AvailableObjects::recipe_starts(graph);
        try {
          retrieve_task_tree(graph, kitchen, UnitCosts(), {goal.object}, *make_retrieval_strategy("optimal"));
        } catch (const Error&) {
          ++no_tree;
        }
        ++goals;
        break;  // one goal per recipe
      }
      milliseconds.push_back(seconds_since(begin) * 1e3);
    }
    std::printf("%s retrieval (open, load, graph, kitchen, optimal tree): p50 %.1f ms, p99 %.1f ms over %zu goals (%zu without tree)\n",
                name, percentile(milliseconds, 0.5), percentile(milliseconds, 0.99), goals, no_tree);
  }
  for (size_t workers : {size_t{1}, size_t{2}, size_t{4}}) {
    const std::string database = backend.fresh("x" + std::to_string(copies) + "_" + std::to_string(workers));
    const double elapsed = concurrent_import(database, corpus, copies, workers);
    const StoreStats stats = Store::open(database).stats(0);
    std::printf("%s x%zu import by %zu worker%s: %zu units (%zu distinct, %zu recipes) in %.1f s (%.0f units/s)\n", name, copies,
                workers, workers == 1 ? "" : "s", stats.occurrences, stats.units, stats.recipes, elapsed, stats.occurrences / elapsed);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path corpus_folder = "data/foon";
  if (const char* folder = std::getenv("FOON_CORPUS_DIR"); folder && *folder) corpus_folder = folder;
  std::string postgres;
  size_t copies = 100;
  CLI::App app("SQLite and PostgreSQL side by side: import, concurrent import, retrieval");
  app.add_option("--postgres", postgres, "URL of a PostgreSQL server's maintenance database")->required();
  app.add_option("--copies", copies, "the synthetic universe's multiple of the corpus")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (!std::filesystem::is_directory(corpus_folder)) {
    std::fprintf(stderr, "store_backends_bench: set FOON_CORPUS_DIR to the FOON-111 folder\n");
    return 1;
  }
  const std::filesystem::path work = std::filesystem::temp_directory_path() / "foonkb_store_backends_bench";
  std::filesystem::create_directories(work);
  Store::wait_when_busy({std::chrono::minutes(30), {}});  // the workers take turns
  const std::vector<Recipe> corpus = read_corpus(corpus_folder);
  try {
    bench_backend(Backend{"sqlite", "", work}, corpus, copies);
    bench_backend(Backend{"postgresql", postgres, work}, corpus, copies);
  } catch (const Error& error) {
    std::fprintf(stderr, "store_backends_bench: %s\n", error.what());
    return 1;
  }
  std::printf("peak memory: %.1f MiB\n", peak_mebibytes());
  return 0;
}

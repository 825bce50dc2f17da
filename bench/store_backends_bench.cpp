// SQLite and PostgreSQL side by side, in one run: the corpus import ($FOON_CORPUS_DIR), the xN
// synthetic universe (bench/synthetic_corpus.h, default x100: every copy its own sources) imported
// by 1, 2 and 4 concurrent worker processes (worker w merges copies k = w mod workers, one
// transaction per copy), and retrieval as `foonkb tree` runs it (open, universe load, graph,
// default kitchen, optimal tree) for every corpus goal: p50 and p99, alone and, with
// --read-meanwhile, while the workers import (the corpus database, on the same server for
// PostgreSQL; the reader shares the cores with the workers). One line per figure, where
// the workers' time went (on SQLite they queue for its one writer lock, on PostgreSQL for the
// store's advisory lock) and the client's and the (local) server's CPU time, then a Markdown table
// of both backends. Every concurrent run must give
// the same universe (counts and a hash of its canonical keys and provenance), else exit 1.
//   store_backends_bench --postgres postgresql:///postgres?host=DIR [--copies 100] [--read-meanwhile]
// The PostgreSQL URL names a maintenance database of a server on which the bench may create and
// drop databases named foonkb_bench_*; bench/store_backends starts a private one for it.
#include <libpq-fe.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/corpus_files.h"
#include "bench/measure.h"
#include "bench/synthetic_corpus.h"
#include "importers/recipe_reader.h"
#include "src/graph/retrieval.h"
#include "src/model/error.h"
#include "src/model/identity.h"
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

// User + system CPU seconds of process `pid` from /proc (with its reaped children when asked), and
// its parent's pid; {-1, -1} when there is no such process.
std::pair<double, pid_t> process_cpu(pid_t pid, bool with_children) {
  std::ifstream file("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const size_t name_end = text.rfind(')');
  if (name_end == std::string::npos) return {-1, -1};
  std::istringstream fields(text.substr(name_end + 2));  // from field 3, the state
  std::string state;
  long long parent = 0, skip = 0, user = 0, system = 0, children_user = 0, children_system = 0;
  fields >> state >> parent;
  for (int field = 5; field <= 13; ++field) fields >> skip;
  fields >> user >> system >> children_user >> children_system;
  const long long ticks = user + system + (with_children ? children_user + children_system : 0);
  return {static_cast<double>(ticks) / static_cast<double>(sysconf(_SC_CLK_TCK)), static_cast<pid_t>(parent)};
}

// CPU seconds the local PostgreSQL server of `url` has used, all its processes, the ended ones
// included (the postmaster has reaped them): the server's part of a merge, beside the client's.
double server_cpu_seconds(const std::string& url) {
  PGconn* connection = PQconnectdb(url.c_str());
  PGresult* result = PQexec(connection, "SELECT pg_backend_pid()");
  const pid_t backend = PQresultStatus(result) == PGRES_TUPLES_OK ? std::atoi(PQgetvalue(result, 0, 0)) : -1;
  PQclear(result);
  const pid_t postmaster = backend > 0 ? process_cpu(backend, false).second : -1;
  double seconds = postmaster > 0 ? process_cpu(postmaster, true).first : 0;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const auto [cpu, parent] = process_cpu(std::atoi(name.c_str()), false);
    if (parent == postmaster && cpu > 0) seconds += cpu;
  }
  PQfinish(connection);
  return seconds;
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

// 64-bit FNV-1a: a hash that is the same in every run, so that runs can be compared by eye too.
uint64_t fnv1a(std::string_view text, uint64_t hash = 14695981039346656037ull) {
  for (const char c : text) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return hash;
}

// What makes two universes the same whatever their row ids: counts, and a hash of the canonical
// keys of every object node and unit and of every source's units in order (provenance).
struct UniverseCheck {
  size_t objects = 0, units = 0, recipes = 0, occurrences = 0;
  uint64_t hash = 0;
  bool operator==(const UniverseCheck&) const = default;
};

UniverseCheck check_universe(Store& store) {
  const Universe universe = store.universe();
  std::vector<std::string> object_keys, unit_keys, recipe_keys;
  for (const ObjectNode& node : universe.objects) object_keys.push_back(object_key(node));
  for (const UniverseUnit& unit : universe.units) {
    auto side = [&](const std::vector<UnitEdge>& edges) {
      std::vector<std::string> keys;
      for (const UnitEdge& edge : edges) keys.push_back((edge.in_motion ? "1:" : "0:") + object_keys[edge.object]);
      std::sort(keys.begin(), keys.end());
      std::string text;
      for (const std::string& key : keys) text += key + ',';
      return text;
    };
    unit_keys.push_back(unit.motion + '#' + side(unit.inputs) + '#' + side(unit.outputs));
  }
  UniverseCheck check{universe.objects.size(), universe.units.size(), universe.recipes.size(), 0, 0};
  for (const UniverseRecipe& recipe : universe.recipes) {
    std::string text = recipe.kind + '/' + recipe.name;
    for (const size_t unit : recipe.units) text += '\n' + unit_keys[unit];
    recipe_keys.push_back(std::move(text));
    check.occurrences += recipe.units.size();
  }
  uint64_t hash = fnv1a("universe");
  for (auto* keys : {&object_keys, &unit_keys, &recipe_keys}) {
    std::sort(keys->begin(), keys->end());
    for (const std::string& key : *keys) hash = fnv1a(key, fnv1a("\n", hash));
  }
  check.hash = hash;
  return check;
}

// Where a worker's time went: making its copies, beginning transactions (waiting for the write
// lock, and on PostgreSQL reading the rows other workers added), merging, committing.
struct WorkerTimes {
  double copying = 0, beginning = 0, merging = 0, committing = 0, cpu = 0;
  WorkerTimes& operator+=(const WorkerTimes& other) {
    copying += other.copying, beginning += other.beginning, merging += other.merging, committing += other.committing;
    cpu += other.cpu;
    return *this;
  }
};

// A corpus goal: recipe index and goal index in the stored universe's recipes.
using Goal = std::pair<size_t, size_t>;

// One retrieval as foonkb tree runs it (open, load, graph, default kitchen, optimal tree) of `goal`
// in `database`; milliseconds. `no_tree` counts the goals without a tree.
double retrieval_milliseconds(const std::string& database, const Goal& goal, size_t& no_tree) {
  const auto begin = Clock::now();
  Store reader = Store::open(database);
  const Universe universe = reader.universe();
  const UniverseGraph graph(universe);
  const AvailableObjects kitchen = AvailableObjects::recipe_starts(graph);
  try {
    retrieve_task_tree(graph, kitchen, UnitCosts(), {universe.recipes[goal.first].goals[goal.second].object},
                       *make_retrieval_strategy("optimal"));
  } catch (const Error&) {
    ++no_tree;
  }
  return seconds_since(begin) * 1e3;
}

// The reader that runs while the workers import: retrievals of the corpus goals, round and round,
// in the corpus database on the same server (SQLite: another file).
struct Reader {
  std::string database;
  std::vector<Goal> goals;
};

struct ConcurrentRun {
  size_t workers = 0;
  double seconds = 0;
  double server_cpu = 0;  // PostgreSQL: the server's CPU seconds during the run
  WorkerTimes times;  // summed over the workers
  UniverseCheck universe;
  std::vector<double> reads;  // the Reader's retrievals meanwhile, milliseconds
};

// `workers` processes merging their share of `copies` copies into `database` at once.
ConcurrentRun concurrent_import(const Backend& backend, const std::string& database, const std::vector<Recipe>& corpus, size_t copies,
                                size_t workers, const Reader& reader) {
  Store::open(database);  // the schema, before the workers race for it
  const double server_cpu = backend.server.empty() ? 0 : server_cpu_seconds(backend.server);
  const std::set<std::string> shared = shared_labels(corpus, 10);
  int report[2];
  if (pipe(report) != 0) throw Error(ErrorKind::Failed, "pipe failed");
  const auto start = Clock::now();
  std::vector<pid_t> children;
  for (size_t w = 0; w < workers; ++w) {
    const pid_t child = fork();
    if (child == 0) {
      close(report[0]);
      try {
        WorkerTimes times;
        Store store = Store::open(database);
        for (size_t k = w; k < copies; k += workers) {
          auto mark = Clock::now();
          const std::vector<Recipe> copy = synthetic_copy(corpus, shared, k);
          times.copying += seconds_since(mark);
          mark = Clock::now();
          store.transaction([&] {
            times.beginning += seconds_since(mark);
            mark = Clock::now();
            for (const Recipe& recipe : copy) store.merge(recipe);
            times.merging += seconds_since(mark);
            mark = Clock::now();
          });
          times.committing += seconds_since(mark);
        }
        times.cpu = cpu_seconds();
        if (write(report[1], &times, sizeof times) != sizeof times) _exit(1);
      } catch (const std::exception& error) {
        std::fprintf(stderr, "worker %zu: %s\n", w, error.what());
        _exit(1);
      }
      _exit(0);
    }
    children.push_back(child);
  }
  close(report[1]);
  ConcurrentRun run{workers, 0, 0, {}, {}, {}};
  bool failed = false;
  size_t running = children.size(), no_tree = 0;
  for (size_t next = 0; running > 0; ++next) {  // retrievals, if asked for, until the last worker has ended
    if (!reader.goals.empty())
      run.reads.push_back(retrieval_milliseconds(reader.database, reader.goals[next % reader.goals.size()], no_tree));
    for (pid_t& child : children) {
      int status = 0;
      if (child == 0 || waitpid(child, &status, reader.goals.empty() ? 0 : WNOHANG) != child) continue;
      failed = failed || !WIFEXITED(status) || WEXITSTATUS(status) != 0;
      child = 0;
      --running;
    }
  }
  run.seconds = seconds_since(start);
  WorkerTimes times;
  while (read(report[0], &times, sizeof times) == sizeof times) run.times += times;
  close(report[0]);
  if (failed) throw Error(ErrorKind::Failed, "a worker failed");
  if (!backend.server.empty()) run.server_cpu = server_cpu_seconds(backend.server) - server_cpu;
  Store store = Store::open(database);
  run.universe = check_universe(store);
  return run;
}

struct Figures {
  std::string backend;
  double corpus_seconds = 0;
  double retrieval_p50 = 0, retrieval_p99 = 0;
  size_t goals = 0;
  std::vector<ConcurrentRun> runs;
};

Figures bench_backend(const Backend& backend, const std::vector<Recipe>& corpus, size_t copies, bool read_meanwhile) {
  const char* name = backend.name.c_str();
  Figures figures{backend.name, 0, 0, 0, 0, {}};
  Reader reader;
  {  // the corpus, as foonkb import does it: one transaction
    const std::string database = backend.fresh("corpus");
    Store store = Store::open(database);
    const auto start = Clock::now();
    store.transaction([&] {
      for (const Recipe& recipe : corpus) store.merge(recipe);
    });
    figures.corpus_seconds = seconds_since(start);
    std::printf("%s corpus import: %zu files, %zu units in %.3f s (%.0f units/s)\n", name, corpus.size(), occurrences(corpus),
                figures.corpus_seconds, occurrences(corpus) / figures.corpus_seconds);
    std::fflush(stdout);

    // Retrieval as foonkb tree runs it, for every goal of the corpus.
    const Universe stored = Store::open(database).universe();
    for (size_t r = 0; r < stored.recipes.size(); ++r)
      for (size_t g = 0; g < stored.recipes[r].goals.size(); ++g) reader.goals.emplace_back(r, g);
    reader.database = database;
    std::vector<double> milliseconds;
    size_t no_tree = 0;
    for (const Goal& goal : reader.goals) milliseconds.push_back(retrieval_milliseconds(database, goal, no_tree));
    if (!read_meanwhile) reader.goals.clear();
    figures.goals = milliseconds.size();
    figures.retrieval_p50 = percentile(milliseconds, 0.5);
    figures.retrieval_p99 = percentile(milliseconds, 0.99);
    std::printf("%s retrieval (open, load, graph, kitchen, optimal tree): p50 %.1f ms, p99 %.1f ms over %zu goals (%zu without tree)\n",
                name, figures.retrieval_p50, figures.retrieval_p99, figures.goals, no_tree);
    std::fflush(stdout);
  }
  for (size_t workers : {size_t{1}, size_t{2}, size_t{4}}) {
    const std::string database = backend.fresh("x" + std::to_string(copies) + "_" + std::to_string(workers));
    const ConcurrentRun run = concurrent_import(backend, database, corpus, copies, workers, reader);
    const WorkerTimes& t = run.times;
    const double worker_seconds = run.seconds * static_cast<double>(workers);
    std::printf("%s x%zu import by %zu worker%s: %zu occurrences (%zu units, %zu object nodes, %zu sources) in %.1f s (%.0f units/s);"
                " of the workers' time: beginning (the write lock, other workers' rows) %.0f %%, merging %.0f %%,"
                " committing %.0f %%, making copies %.0f %%; worker CPU %.1f s, server CPU %.1f s; corpus retrievals meanwhile:"
                " p50 %.1f ms, p99 %.1f ms over %zu; universe %016llx\n",
                name, copies, workers, workers == 1 ? "" : "s", run.universe.occurrences, run.universe.units, run.universe.objects,
                run.universe.recipes, run.seconds, static_cast<double>(run.universe.occurrences) / run.seconds,
                100 * t.beginning / worker_seconds, 100 * t.merging / worker_seconds, 100 * t.committing / worker_seconds,
                100 * t.copying / worker_seconds, t.cpu, run.server_cpu, percentile(run.reads, 0.5), percentile(run.reads, 0.99),
                run.reads.size(), static_cast<unsigned long long>(run.universe.hash));
    std::fflush(stdout);
    figures.runs.push_back(run);
  }
  return figures;
}

// The figures of both backends as one Markdown table, as README and docs/store.md show them.
void print_table(const std::vector<Figures>& all, size_t corpus_units, size_t copies) {
  std::printf("\n| figure |");
  for (const Figures& figures : all) std::printf(" %s |", figures.backend.c_str());
  std::printf("\n|---|");
  for (size_t i = 0; i < all.size(); ++i) std::printf("---|");
  std::printf("\n| corpus import (%zu units, one transaction) |", corpus_units);
  for (const Figures& f : all) std::printf(" %.3f s (%.0f units/s) |", f.corpus_seconds, corpus_units / f.corpus_seconds);
  std::printf("\n| retrieval as `tree` runs it, %zu corpus goals |", all.front().goals);
  for (const Figures& f : all) std::printf(" p50 %.1f ms, p99 %.1f ms |", f.retrieval_p50, f.retrieval_p99);
  for (size_t r = 0; r < all.front().runs.size(); ++r) {
    const ConcurrentRun& first = all.front().runs[r];
    std::printf("\n| x%zu import, %zu worker%s at once |", copies, first.workers, first.workers == 1 ? "" : "s");
    for (const Figures& f : all) {
      const ConcurrentRun& run = f.runs[r];
      std::printf(" %.1f s (%.0f units/s), %.0f %% beginning |", run.seconds, static_cast<double>(run.universe.occurrences) / run.seconds,
                  100 * run.times.beginning / (run.seconds * static_cast<double>(run.workers)));
    }
  }
  for (size_t r = 0; r < all.front().runs.size() && !all.front().runs[r].reads.empty(); ++r) {
    const ConcurrentRun& first = all.front().runs[r];
    std::printf("\n| retrieval meanwhile (%zu worker%s importing) |", first.workers, first.workers == 1 ? "" : "s");
    for (const Figures& f : all)
      std::printf(" p50 %.1f ms, p99 %.1f ms |", percentile(f.runs[r].reads, 0.5), percentile(f.runs[r].reads, 0.99));
  }
  std::printf("\n");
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
  bool read_meanwhile = false;
  app.add_flag("--read-meanwhile", read_meanwhile, "retrieve the corpus goals, round and round, while the workers import");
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
    std::vector<Figures> all;
    all.push_back(bench_backend(Backend{"sqlite", "", work}, corpus, copies, read_meanwhile));
    all.push_back(bench_backend(Backend{"postgresql", postgres, work}, corpus, copies, read_meanwhile));
    print_table(all, occurrences(corpus), copies);
    const UniverseCheck& expected = all.front().runs.front().universe;
    for (const Figures& figures : all)
      for (const ConcurrentRun& run : figures.runs)
        if (!(run.universe == expected)) {
          std::fprintf(stderr, "store_backends_bench: %s with %zu workers gave another universe\n", figures.backend.c_str(), run.workers);
          return 1;
        }
    std::printf("universe: the same in all %zu concurrent runs (%zu object nodes, %zu units, %zu sources, %zu occurrences, hash %016llx)\n",
                all.size() * all.front().runs.size(), expected.objects, expected.units, expected.recipes, expected.occurrences,
                static_cast<unsigned long long>(expected.hash));
  } catch (const Error& error) {
    std::fprintf(stderr, "store_backends_bench: %s\n", error.what());
    return 1;
  }
  std::printf("peak memory: %.1f MiB\n", peak_mebibytes());
  return 0;
}

// Test helpers for the store, import and CLI tests: fresh scratch folders and database files
// under FOONKB_TEST_SCRATCH, and the project's own FOON recipes.
#pragma once

#include <sqlite3.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

#include "src/model/foon.h"
#include "src/model/identity.h"

namespace foonkb::testing {

// An empty folder FOONKB_TEST_SCRATCH/<name>, removed first when it exists.
inline std::filesystem::path scratch_folder(const std::string& name) {
  std::filesystem::path folder = std::filesystem::path(FOONKB_TEST_SCRATCH) / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

inline std::filesystem::path write_file(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// data/foon/<name>.txt of the source tree.
inline std::filesystem::path project_recipe(const std::string& name) {
  return std::filesystem::path(FOONKB_SOURCE_DIR) / "data" / "foon" / (name + ".txt");
}

// The canonical key of each unit occurrence, in source order: two recipes with equal lists hold the
// same units in the same order.
inline std::vector<std::string> unit_keys(const Recipe& recipe) {
  std::vector<std::string> keys;
  for (const UnitOccurrence& occurrence : recipe.units) {
    FunctionalUnit unit = occurrence.unit;
    canonicalize(unit);
    keys.push_back(unit_key(unit));
  }
  return keys;
}

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs the foonkb binary with `arguments` (shell words) in `folder`, FOONKB_DB set to `database`.
inline CommandResult run_foonkb(const std::filesystem::path& folder, const std::string& arguments,
                                const std::string& database = "") {
  const std::filesystem::path output = folder / "command_output.txt";
  const std::string command = "cd '" + folder.string() + "' && FOONKB_DB='" + database + "' '" FOONKB_BINARY "' " +
                              arguments + " > '" +
                              output.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(output);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

// Every row of every table, as text: two equal dumps mean an unchanged database.
inline std::string database_dump(const std::filesystem::path& path) {
  sqlite3* db = nullptr;
  std::string dump;
  if (sqlite3_open_v2(path.string().c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    return "cannot open";
  }
  auto append = [](void* out, int columns, char** values, char**) {
    auto& text = *static_cast<std::string*>(out);
    for (int i = 0; i < columns; ++i) (text += values[i] ? values[i] : "NULL") += '|';
    text += '\n';
    return 0;
  };
  std::string tables;
  sqlite3_exec(db, "SELECT name FROM sqlite_schema WHERE type = 'table' ORDER BY name", append, &tables, nullptr);
  size_t begin = 0;
  for (size_t end; (end = tables.find('\n', begin)) != std::string::npos; begin = end + 1) {
    const std::string table = tables.substr(begin, end - begin - 1);  // without the trailing '|'
    dump += "== " + table + "\n";
    sqlite3_exec(db, ("SELECT * FROM " + table + " ORDER BY 1, 2").c_str(), append, &dump, nullptr);
  }
  sqlite3_close(db);
  return dump;
}

}  // namespace foonkb::testing

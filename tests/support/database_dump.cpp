#include "tests/support/database_dump.h"

#include <sqlite3.h>

#include <stdexcept>

namespace foonkb::test {

std::string database_dump(const std::filesystem::path& path) {
  sqlite3* db = nullptr;
  std::string dump;
  if (sqlite3_open_v2(path.string().c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    throw std::runtime_error("cannot open the database " + path.string());
  }
  auto append = [](void* out, int columns, char** values, char**) {
    auto& text = *static_cast<std::string*>(out);
    for (int i = 0; i < columns; ++i) (text += values[i] ? values[i] : "NULL") += '|';
    text += '\n';
    return 0;
  };
  std::string tables;
  if (sqlite3_exec(db, "SELECT name FROM sqlite_schema WHERE type = 'table' ORDER BY name", append, &tables, nullptr) !=
      SQLITE_OK) {
    sqlite3_close(db);
    throw std::runtime_error("cannot read the database " + path.string());
  }
  size_t begin = 0;
  for (size_t end; (end = tables.find('\n', begin)) != std::string::npos; begin = end + 1) {
    const std::string table = tables.substr(begin, end - begin - 1);  // without the trailing '|'
    dump += "== " + table + "\n";
    sqlite3_exec(db, ("SELECT * FROM " + table + " ORDER BY 1, 2").c_str(), append, &dump, nullptr);
  }
  sqlite3_close(db);
  return dump;
}

}  // namespace foonkb::test

// Store::copy_into: the universe row by row, every table in schema.sql's order (parents first),
// ids, times and details as they are. The statements are built from one list of the tables and
// their columns (kTables), which must name every column of schema.sql: a test copies SQLite to
// PostgreSQL and back and compares the files byte for byte. The universe snapshot is not copied:
// a SQLite target writes its own when the copy's transaction commits.
#include "src/model/error.h"
#include "src/store/store.h"
#include "src/store/store_impl.h"

namespace foonkb {
namespace {

enum class Type { integer, text, real };

struct Column {
  std::string_view name;
  Type type;
};

struct Table {
  std::string_view name;
  std::vector<Column> columns;  // the first ones are the primary key: rows are read in its order
};

const std::vector<Table>& tables() {
  using enum Type;
  static const std::vector<Table> list{
      {"object_label", {{"id", integer}, {"label", text}, {"foon_id", integer}}},
      {"state_label", {{"id", integer}, {"label", text}, {"foon_id", integer}}},
      {"motion_label", {{"id", integer}, {"label", text}, {"foon_id", integer}}},
      {"state", {{"id", integer}, {"state_label_id", integer}, {"related_id", integer}, {"key", text}}},
      {"state_ingredient", {{"state_id", integer}, {"object_label_id", integer}}},
      {"object_node", {{"id", integer}, {"object_label_id", integer}, {"key", text}}},
      {"object_node_state", {{"object_node_id", integer}, {"state_id", integer}}},
      {"functional_unit", {{"id", integer}, {"motion_label_id", integer}, {"key", text}}},
      {"unit_object",
       {{"unit_id", integer}, {"role", text}, {"position", integer}, {"object_node_id", integer}, {"in_motion", integer}}},
      {"source",
       {{"id", integer}, {"kind", text}, {"name", text}, {"path", text}, {"content_hash", text}, {"details", text},
        {"imported_at", text}}},
      {"source_goal", {{"source_id", integer}, {"object_node_id", integer}, {"category_tag", text}}},
      {"occurrence",
       {{"source_id", integer}, {"position", integer}, {"unit_id", integer}, {"line", integer}, {"start_raw", text},
        {"end_raw", text}, {"start_seconds", real}, {"end_seconds", real}}},
  };
  return list;
}

// SELECT <columns> FROM <table> ORDER BY <all columns>, and the INSERT of one row.
struct CopyStatements {
  std::string select, insert;
};

CopyStatements statements_of(const Table& table) {
  std::string columns, placeholders, order;
  for (size_t i = 0; i < table.columns.size(); ++i) {
    const std::string separator = i ? ", " : "";
    columns += separator + std::string(table.columns[i].name);
    placeholders += separator + "?" + std::to_string(i + 1);
    order += separator + std::to_string(i + 1);
  }
  return {"SELECT " + columns + " FROM " + std::string(table.name) + " ORDER BY " + order,
          "INSERT INTO " + std::string(table.name) + " (" + columns + ") VALUES (" + placeholders + ")"};
}

}  // namespace

size_t Store::copy_into(Store& target) {
  Impl& from = *impl_;
  Impl& to = *target.impl_;
  if (target.stats().recipes != 0 || target.stats().object_nodes != 0)
    throw Error(ErrorKind::BadInput, "the universe to copy into is not empty", {to.database->location()});
  size_t rows = 0;
  from.read_snapshot([&] {
    target.transaction([&] {
      for (const Table& table : tables()) {
        const CopyStatements text = statements_of(table);
        const std::string read_name = "copy read " + std::string(table.name), write_name = "copy " + std::string(table.name);
        const EmbeddedText read_query{read_name, "src/store/store_copy.cpp", text.select};
        const EmbeddedText write_query{write_name, "src/store/store_copy.cpp", text.insert};
        auto read = from.database->prepare(read_query);
        auto write = to.database->prepare(write_query);
        std::vector<std::string> texts(table.columns.size());  // alive until the row is written
        read->rows([&](const db::Statement& row) {
          write->start();
          for (size_t i = 0; i < table.columns.size(); ++i) {
            const int column = static_cast<int>(i);
            if (row.is_null(column)) {
              write->bind_null(column + 1);
              continue;
            }
            switch (table.columns[i].type) {
              case Type::integer: write->bind(column + 1, row.integer(column)); break;
              case Type::text: write->bind(column + 1, std::string_view(texts[i] = row.text(column))); break;
              case Type::real: write->bind(column + 1, std::optional<double>(row.real(column))); break;
            }
          }
          write->run();
          ++rows;
        });
      }
    });
  });
  to.drop_caches();
  return rows;
}

}  // namespace foonkb

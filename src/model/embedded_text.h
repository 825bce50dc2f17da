// EmbeddedText: a file of the repository built into the program (SQL statements, JSON Schemas).
// cmake/EmbedText.cmake generates one constant per file, named after it (foonkb::sql::unit_insert
// for queries/unit_insert.sql), so a misspelt name is a compile error, not a run-time lookup miss.
#pragma once

#include <string_view>

namespace foonkb {

struct EmbeddedText {
  std::string_view name;  // the file name without its extensions: "unit_insert", "plan"
  std::string_view file;  // its path in the repository: "queries/unit_insert.sql"
  std::string_view text;
};

}  // namespace foonkb

// The SQL texts the program runs, by name: schema.sql is "schema", queries/<name>.sql is <name>.
// They are embedded at build time (cmake/EmbedText.cmake), so the files are the whole truth.
#pragma once

#include <string_view>

namespace foonkb::sql {

// The text of the named statement; throws foonkb::Error (Failed) for an unknown name.
std::string_view query(std::string_view name);

}  // namespace foonkb::sql

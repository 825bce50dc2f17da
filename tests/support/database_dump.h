// A SQLite database as text, to prove that a command changed nothing.
#pragma once

#include <filesystem>
#include <string>

namespace foonkb::test {

// Every row of every table, as text: two equal dumps mean an unchanged database. Throws when the
// file is no database it can open, so that two failed dumps never compare equal.
std::string database_dump(const std::filesystem::path& path);

}  // namespace foonkb::test

// PostgreSQL for the tests: one private server per test run (tests/postgres/server), started by
// the CTest fixture "postgres" (its socket folder is FOONKB_TEST_POSTGRES) or, when that one is not
// running (a test binary run by hand), by the first test that asks for a database and stopped when
// the process exits.
// Without the server binaries the test is skipped (tests/support/skip.h; under CI=true it fails).
#pragma once

#include <string>

namespace foonkb::test {

// The URL of a new, empty database `name` on the test server (dropped first when it exists).
std::string fresh_postgres_database(const std::string& name);

// Runs `sql` on the database at `url` (a test's own look at the tables), the first value or "".
std::string postgres_value(const std::string& url, const std::string& sql);

}  // namespace foonkb::test

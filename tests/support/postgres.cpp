#include "tests/support/postgres.h"

#include <libpq-fe.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "tests/support/skip.h"

namespace foonkb::test {
namespace {

const std::string kServerScript = std::string(FOONKB_SOURCE_DIR) + "/tests/postgres/server";

// A server this process started itself, stopped at exit.
struct OwnServer {
  std::string folder;
  ~OwnServer() { std::system((kServerScript + " stop " + folder).c_str()); }
};

std::string socket_folder() {
  // The fixture's server, while it listens (its socket is there).
  static const std::filesystem::path fixture(FOONKB_TEST_POSTGRES);
  if (std::filesystem::exists(fixture / ".s.PGSQL.5432")) return fixture.string();
  static std::unique_ptr<OwnServer> own;
  if (!own) {
    const std::string folder = "/tmp/foonkb-test-postgres-" + std::to_string(getpid());
    const int status = std::system((kServerScript + " start " + folder + " >/dev/null").c_str());
    if (WIFEXITED(status) && WEXITSTATUS(status) == 77) skip_test("no PostgreSQL server binaries (apt-get install postgresql-15)");
    own = std::make_unique<OwnServer>();
    own->folder = folder;
    if (status != 0) throw std::runtime_error("tests/postgres/server start " + folder + " failed");
  }
  return own->folder;
}

std::string url_of(const std::string& database) {
  return "postgresql:///" + database + "?host=" + socket_folder() + "&user=foonkb";
}

struct Finisher {
  void operator()(PGconn* connection) const { PQfinish(connection); }
};

std::string run(const std::string& url, const std::string& sql) {
  std::unique_ptr<PGconn, Finisher> connection(PQconnectdb(url.c_str()));
  if (PQstatus(connection.get()) != CONNECTION_OK)
    throw std::runtime_error("cannot connect to " + url + ": " + PQerrorMessage(connection.get()));
  PQsetNoticeProcessor(connection.get(), [](void*, const char*) {}, nullptr);  // "does not exist, skipping"
  PGresult* result = PQexec(connection.get(), sql.c_str());
  const ExecStatusType status = PQresultStatus(result);
  std::string value = status == PGRES_TUPLES_OK && PQntuples(result) > 0 ? PQgetvalue(result, 0, 0) : "";
  const std::string error = PQresultErrorMessage(result);
  PQclear(result);
  if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) throw std::runtime_error(sql + ": " + error);
  return value;
}

}  // namespace

std::string fresh_postgres_database(const std::string& name) {
  std::string database;
  for (char c : name) database += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(c)) : '_';
  database = database.substr(0, 60);
  const std::string server = url_of("postgres");
  run(server, "DROP DATABASE IF EXISTS " + database + " WITH (FORCE)");
  run(server, "CREATE DATABASE " + database);
  return url_of(database);
}

std::string postgres_value(const std::string& url, const std::string& sql) { return run(url, sql); }

}  // namespace foonkb::test

#include "src/store/sqlite.h"

#include <thread>

#include "src/model/error.h"

namespace foonkb::sqlite {

struct Database::Waiting {
  BusyWait wait;
  std::chrono::steady_clock::time_point began;
  std::string file;

  // SQLite's busy handler: `count` is 0 at the first retry of one wait. Non-zero: try again.
  static int retry(void* self, int count) {
    auto& waiting = *static_cast<Waiting*>(self);
    const auto now = std::chrono::steady_clock::now();
    if (count == 0) {
      waiting.began = now;
      if (waiting.wait.notice)
        waiting.wait.notice("the universe " + waiting.file + " is busy (another process is writing it): waiting up to " +
                            std::to_string(waiting.wait.limit.count() / 1000) + " s for it (--wait SECONDS)");
    }
    if (now - waiting.began >= waiting.wait.limit) return 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(count < 10 ? 5 : 50));
    return 1;
  }
};

void Database::wait_when_busy(BusyWait wait) {
  waiting_ = std::make_shared<Waiting>(Waiting{std::move(wait), {}, path_.string()});
  sqlite3_busy_handler(handle(), &Waiting::retry, waiting_.get());
}

Database Database::open(const std::filesystem::path& path) {
  sqlite3* raw = nullptr;
  int code = sqlite3_open_v2(path.string().c_str(), &raw,
                             SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX, nullptr);
  Database database;
  database.handle_.reset(raw);  // owned even when opening failed: sqlite3_close_v2 frees it
  database.path_ = path;
  database.location_ = path.string();
  if (code != SQLITE_OK) database.fail(code, "open");
  sqlite3_extended_result_codes(raw, 1);
  return database;
}

void Database::fail(int code, std::string_view what) const {
  const char* detail = handle() ? sqlite3_errmsg(handle()) : sqlite3_errstr(code);
  int primary = code & 0xff;
  if (primary == SQLITE_NOTADB || primary == SQLITE_CORRUPT)
    throw Error(ErrorKind::BadInput, std::string("not a usable foonkb database: ") + detail, {path_.string()});
  if (primary == SQLITE_BUSY && waiting_)
    throw Error(ErrorKind::Failed,
                "the universe stayed busy (another process is writing it) for the whole wait of " +
                    std::to_string(waiting_->wait.limit.count() / 1000) + " s; nothing was changed (--wait SECONDS waits longer)",
                {path_.string()});
  throw Error(ErrorKind::Failed,
              "SQLite failed in " + std::string(what) + ": " + detail + " (code " + std::to_string(code) + ")",
              {path_.string()});
}

void Database::execute(std::string_view sql, std::string_view what) {
  const std::string text(sql);
  int code = sqlite3_exec(handle(), text.c_str(), nullptr, nullptr, nullptr);
  if (code != SQLITE_OK) fail(code, what);
}

Statement::Statement(Database& database, std::string_view sql, std::string name)
    : database_(&database), name_(std::move(name)) {
  sqlite3_stmt* raw = nullptr;
  int code = sqlite3_prepare_v3(database.handle(), sql.data(), static_cast<int>(sql.size()),
                                SQLITE_PREPARE_PERSISTENT, &raw, nullptr);
  handle_.reset(raw);
  if (code != SQLITE_OK) database.fail(code, name_);
}

Statement& Statement::start() {
  sqlite3_reset(handle_.get());
  sqlite3_clear_bindings(handle_.get());
  return *this;
}

void Statement::check_bind(int code) {
  if (code != SQLITE_OK) database_->fail(code, name_);
}

Statement& Statement::bind(int index, int64_t value) {
  check_bind(sqlite3_bind_int64(handle_.get(), index, value));
  return *this;
}

Statement& Statement::bind(int index, std::string_view value) {
  check_bind(sqlite3_bind_text(handle_.get(), index, value.data(), static_cast<int>(value.size()), SQLITE_STATIC));
  return *this;
}

Statement& Statement::bind(int index, const std::optional<double>& value) {
  if (!value) return bind_null(index);
  check_bind(sqlite3_bind_double(handle_.get(), index, *value));
  return *this;
}

Statement& Statement::bind_null(int index) {
  check_bind(sqlite3_bind_null(handle_.get(), index));
  return *this;
}

bool Statement::step() {
  int code = sqlite3_step(handle_.get());
  if (code == SQLITE_ROW) return true;
  if (code == SQLITE_DONE) return false;
  sqlite3_reset(handle_.get());
  database_->fail(code, name_);
}

void Statement::run() {
  Resetter reset{this};
  while (step()) {
  }
}

int64_t Statement::insert() {
  run();
  return database_->last_insert_id();
}

std::unique_ptr<db::Statement> Database::prepare(const EmbeddedText& query) {
  return std::make_unique<Statement>(*this, query.text, std::string(query.name));
}

std::string Statement::text(int column) const {
  const unsigned char* value = sqlite3_column_text(handle_.get(), column);
  if (!value) return {};
  return std::string(reinterpret_cast<const char*>(value),
                     static_cast<size_t>(sqlite3_column_bytes(handle_.get(), column)));
}

}  // namespace foonkb::sqlite

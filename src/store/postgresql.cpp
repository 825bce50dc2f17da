#include "src/store/postgresql.h"

#include <charconv>
#include <cstdio>
#include <map>

#include "embedded/foonkb/sql_pg.h"
#include "src/model/error.h"

namespace foonkb::pg {
namespace {

// SQLSTATE lock_not_available: lock_timeout ran out while another writer held the universe.
constexpr std::string_view kLockNotAvailable = "55P03";

// Statements sent without waiting before their outcomes are read: few enough that the server's
// answers (some 30 bytes each) never fill the socket's buffer while the client is still sending,
// which would block both sides.
constexpr size_t kMostSentWithoutWaiting = 1000;

const std::map<std::string_view, const EmbeddedText*>& variants() {
  static const std::map<std::string_view, const EmbeddedText*> by_name = [] {
    std::map<std::string_view, const EmbeddedText*> map;
    for (const EmbeddedText* text : sql_pg::every_text) map.emplace(text->name, text);
    return map;
  }();
  return by_name;
}

void ignore_notice(void*, const char*) {}  // the server's NOTICEs are not the user's business

}  // namespace

bool is_url(std::string_view location) {
  return location.starts_with("postgresql://") || location.starts_with("postgres://");
}

std::string without_password(std::string_view url) {
  std::string text(url);
  const size_t scheme = text.find("://");
  const size_t at = text.find('@', scheme == std::string::npos ? 0 : scheme + 3);
  const size_t slash = text.find('/', scheme == std::string::npos ? 0 : scheme + 3);
  if (scheme != std::string::npos && at != std::string::npos && (slash == std::string::npos || at < slash)) {
    const size_t colon = text.find(':', scheme + 3);
    if (colon != std::string::npos && colon < at) text.erase(colon, at - colon);
  }
  if (const size_t password = text.find("password="); password != std::string::npos)
    text.erase(password, text.find('&', password) == std::string::npos ? std::string::npos : text.find('&', password) - password + 1);
  return text;
}

std::string with_numbered_parameters(std::string_view sql, int& count) {
  std::string out;
  out.reserve(sql.size() + 8);
  count = 0;
  int sequential = 0;
  for (size_t i = 0; i < sql.size(); ++i) {
    const char c = sql[i];
    if (c == '\'') {  // a literal, '' inside it included
      const size_t end = sql.find('\'', i + 1);
      const size_t stop = end == std::string_view::npos ? sql.size() : end + 1;
      out.append(sql.substr(i, stop - i));
      i = stop - 1;
    } else if (c == '-' && i + 1 < sql.size() && sql[i + 1] == '-') {
      const size_t end = sql.find('\n', i);
      const size_t stop = end == std::string_view::npos ? sql.size() : end;
      out.append(sql.substr(i, stop - i));
      i = stop - 1;
    } else if (c == '?') {
      size_t digits = i + 1;
      while (digits < sql.size() && sql[digits] >= '0' && sql[digits] <= '9') ++digits;
      int number = ++sequential;
      if (digits > i + 1) std::from_chars(sql.data() + i + 1, sql.data() + digits, number);
      count = std::max(count, number);
      out += '$';
      out += std::to_string(number);
      i = digits - 1;
    } else {
      out += c;
    }
  }
  return out;
}

std::unique_ptr<Database> Database::open(const std::string& url) {
  auto database = std::make_unique<Database>();
  database->location_ = without_password(url);
  database->handle_.reset(libpq().PQconnectdb(url.c_str()));
  if (!database->handle_ || libpq().PQstatus(database->handle()) != CONNECTION_OK)
    throw Error(ErrorKind::NotFound,
                "cannot connect to the PostgreSQL universe: " +
                    std::string(database->handle_ ? libpq().PQerrorMessage(database->handle()) : "out of memory"),
                {database->location_});
  libpq().PQsetNoticeProcessor(database->handle(), &ignore_notice, nullptr);
  return database;
}

void Database::wait_when_busy(BusyWait wait) {
  wait_ = std::move(wait);
  execute("SET lock_timeout = " + std::to_string(std::max<long long>(1, wait_.limit.count())), "lock_timeout");
}

const EmbeddedText& Database::dialect_of(const EmbeddedText& query) const {
  const auto found = variants().find(query.name);
  return found == variants().end() ? query : *found->second;
}

std::unique_ptr<db::Statement> Database::prepare(const EmbeddedText& query) {
  finish_sent();
  return std::make_unique<Statement>(*this, dialect_of(query));
}

void Database::lock_for_writing() {
  if (query(sql_pg::universe_lock_try) == "t") return;
  if (wait_.notice)
    wait_.notice("the universe " + location_ + " is busy (another process is writing it): waiting up to " +
                 std::to_string(wait_.limit.count() / 1000) + " s for it (--wait SECONDS)");
  query(sql_pg::universe_lock);
}

std::string Database::query(const EmbeddedText& statement) {
  finish_sent();
  Result result(libpq().PQexec(handle(), std::string(statement.text).c_str()));
  if (!result || libpq().PQresultStatus(result.get()) != PGRES_TUPLES_OK) fail(result.get(), statement.name);
  return libpq().PQntuples(result.get()) > 0 ? libpq().PQgetvalue(result.get(), 0, 0) : "";
}

void Database::fail(const PGresult* result, std::string_view what) const {
  const char* state = result ? libpq().PQresultErrorField(result, PG_DIAG_SQLSTATE) : nullptr;
  if (state && std::string_view(state) == kLockNotAvailable)
    throw Error(ErrorKind::Failed,
                "the universe stayed busy (another process is writing it) for the whole wait of " +
                    std::to_string(wait_.limit.count() / 1000) + " s; nothing was changed (--wait SECONDS waits longer)",
                {location_});
  std::string detail = result ? libpq().PQresultErrorMessage(result) : "";
  if (detail.empty()) detail = libpq().PQerrorMessage(handle());
  while (!detail.empty() && (detail.back() == '\n' || detail.back() == ' ')) detail.pop_back();
  throw Error(ErrorKind::Failed,
              "PostgreSQL failed in " + std::string(what) + ": " + detail + (state ? " (SQLSTATE " + std::string(state) + ")" : ""),
              {location_});
}

void Database::send_without_waiting(const std::string& name, const std::vector<const char*>& values) {
  if (libpq().PQpipelineStatus(handle()) == PQ_PIPELINE_OFF && libpq().PQenterPipelineMode(handle()) != 1) fail(nullptr, name);
  if (libpq().PQsendQueryPrepared(handle(), name.c_str(), static_cast<int>(values.size()), values.data(), nullptr, nullptr, 0) != 1)
    fail(nullptr, name);
  sent_.push_back(&name);
  if (sent_.size() >= kMostSentWithoutWaiting) finish_sent();
}

void Database::finish_sent() {
  if (libpq().PQpipelineStatus(handle()) == PQ_PIPELINE_OFF) return;
  std::vector<const std::string*> sent;
  sent.swap(sent_);
  const bool synced = libpq().PQpipelineSync(handle()) == 1;
  Result failure;  // the first statement that failed; those after it the server skipped
  const std::string* failed = nullptr;
  bool lost = !synced;
  for (const std::string* name : sent) {
    if (lost) break;
    Result result(libpq().PQgetResult(handle()));
    if (!result) {
      lost = true;
      break;
    }
    if (libpq().PQresultStatus(result.get()) == PGRES_FATAL_ERROR && !failure) {
      failure = std::move(result);
      failed = name;
    }
    while (PGresult* end = libpq().PQgetResult(handle())) libpq().PQclear(end);  // up to the NULL that ends its results
  }
  if (!lost) {
    const Result sync(libpq().PQgetResult(handle()));
    lost = !sync || libpq().PQresultStatus(sync.get()) != PGRES_PIPELINE_SYNC;
  }
  const bool ended = libpq().PQexitPipelineMode(handle()) == 1;
  if (failure) fail(failure.get(), *failed);
  if (lost || !ended) fail(nullptr, sent.empty() ? "the statements sent without waiting" : *sent.back());
}

void Database::execute(std::string_view sql, std::string_view what) {
  finish_sent();
  const std::string text(sql);
  Result result(libpq().PQexec(handle(), text.c_str()));
  const ExecStatusType status = result ? libpq().PQresultStatus(result.get()) : PGRES_FATAL_ERROR;
  if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) fail(result.get(), what);
  // COMMIT of a transaction a failed statement aborted answers ROLLBACK, without an error.
  if (what == "transaction_commit" && std::string_view(libpq().PQcmdStatus(result.get())) == "ROLLBACK")
    throw Error(ErrorKind::Failed, "PostgreSQL rolled the transaction back instead of committing it", {location_});
}

Statement::Statement(Database& database, const EmbeddedText& query)
    : database_(&database), name_(database.lasting_name(query.name)) {
  database.finish_sent();
  int count = 0;
  const std::string text = with_numbered_parameters(query.text, count);
  parameters_.resize(static_cast<size_t>(count));
  // Named after the query: a Store prepares each query once on its own connection.
  Result result(libpq().PQprepare(database.handle(), name_.c_str(), text.c_str(), count, nullptr));
  if (!result || libpq().PQresultStatus(result.get()) != PGRES_COMMAND_OK) database.fail(result.get(), query.name);
}

Statement& Statement::start() {
  reset();
  for (auto& parameter : parameters_) parameter.reset();
  return *this;
}

Statement& Statement::bind(int index, std::string_view value) {
  parameters_.at(static_cast<size_t>(index - 1)).emplace(value);
  return *this;
}

Statement& Statement::bind(int index, int64_t value) {
  parameters_.at(static_cast<size_t>(index - 1)).emplace(std::to_string(value));
  return *this;
}

Statement& Statement::bind(int index, const std::optional<double>& value) {
  if (!value) return bind_null(index);
  char text[32];
  const auto written = std::to_chars(text, text + sizeof text, *value);  // shortest exact form
  parameters_.at(static_cast<size_t>(index - 1)).emplace(text, written.ptr);
  return *this;
}

Statement& Statement::bind_null(int index) {
  parameters_.at(static_cast<size_t>(index - 1)).reset();
  return *this;
}

std::vector<const char*> Statement::values() const {
  std::vector<const char*> values;
  values.reserve(parameters_.size());
  for (const auto& parameter : parameters_) values.push_back(parameter ? parameter->c_str() : nullptr);
  return values;
}

void Statement::send() {
  database_->finish_sent();
  const std::vector<const char*> values = this->values();
  result_.reset(libpq().PQexecPrepared(database_->handle(), name_.c_str(), static_cast<int>(values.size()), values.data(),
                               nullptr, nullptr, 0));
  const ExecStatusType status = result_ ? libpq().PQresultStatus(result_.get()) : PGRES_FATAL_ERROR;
  if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) {
    const Result failed = std::move(result_);
    row_ = -1;
    database_->fail(failed.get(), name_);
  }
  row_ = -1;
}

void Statement::run() {
  reset();
  database_->send_without_waiting(name_, values());
}

int64_t Statement::insert() {
  send();
  if (libpq().PQntuples(result_.get()) != 1) {
    reset();
    throw Error(ErrorKind::Failed, "PostgreSQL returned no id from " + name_, {database_->location()});
  }
  row_ = 0;
  const int64_t id = integer(0);
  reset();
  return id;
}

bool Statement::step() {
  if (!result_) send();
  if (row_ + 1 >= libpq().PQntuples(result_.get())) return false;
  ++row_;
  return true;
}

void Statement::reset() {
  result_.reset();
  row_ = -1;
}

std::string_view Statement::cell(int column) const {
  return std::string_view(libpq().PQgetvalue(result_.get(), row_, column), static_cast<size_t>(libpq().PQgetlength(result_.get(), row_, column)));
}

int64_t Statement::integer(int column) const {
  const std::string_view value = cell(column);
  if (value == "t") return 1;  // a boolean column (role = 'output')
  int64_t number = 0;
  std::from_chars(value.data(), value.data() + value.size(), number);
  return number;
}

double Statement::real(int column) const {
  const std::string_view value = cell(column);
  double number = 0;
  std::from_chars(value.data(), value.data() + value.size(), number);
  return number;
}

std::string Statement::text(int column) const { return std::string(cell(column)); }

}  // namespace foonkb::pg

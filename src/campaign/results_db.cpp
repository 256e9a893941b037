#include "campaign/results_db.h"

#include <sqlite3.h>

#include <chrono>
#include <memory>
#include <thread>

#include "core/errors.h"

namespace tandem::campaign {
namespace {

struct StatementDeleter {
  void operator()(sqlite3_stmt* statement) const { sqlite3_finalize(statement); }
};
using Statement = std::unique_ptr<sqlite3_stmt, StatementDeleter>;

}  // namespace

std::string Quoted(const std::string& name) {
  std::string quoted = "\"";
  for (char c : name) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string Literal(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  return quoted + "'";
}

ResultsDb::ResultsDb(const std::filesystem::path& file) : file_(file) {
  if (sqlite3_open(file.c_str(), &db_) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw RuntimeFailure(file.string() + ": cannot open the campaign database (" + why + ")");
  }
  // Another reader (the sqlite3 shell, pandas) may hold the file a moment.
  sqlite3_busy_timeout(db_, static_cast<int>(kBusyTimeout.count()));
  try {
    SwitchToWal();
    Execute("PRAGMA synchronous=FULL");
  } catch (...) {
    sqlite3_close(db_);
    throw;
  }
}

ResultsDb::~ResultsDb() { sqlite3_close(db_); }

void ResultsDb::SwitchToWal() {
  // Two connections switching a new file to WAL at once each hold a shared
  // lock and want the exclusive one: SQLite answers one of them "locked" at
  // once, without its busy handler (the deadlock it avoids). That one lets go
  // and retries, within the same timeout as every other wait.
  const auto deadline = std::chrono::steady_clock::now() + kBusyTimeout;
  while (true) {
    const int code = sqlite3_exec(db_, "PRAGMA journal_mode=WAL", nullptr, nullptr, nullptr);
    if (code == SQLITE_OK) return;
    if ((code & 0xff) != SQLITE_BUSY || std::chrono::steady_clock::now() >= deadline)
      Fail("cannot switch to write-ahead logging");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void ResultsDb::Fail(const std::string& what) const {
  throw RuntimeFailure(file_.string() + ": " + what + " (" + sqlite3_errmsg(db_) + ")");
}

void ResultsDb::Execute(const std::string& sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string why = error ? error : "unknown error";
    sqlite3_free(error);
    throw RuntimeFailure(file_.string() + ": " + why + " in: " + sql);
  }
}

bool ResultsDb::HasTable(const std::string& table) {
  return !Query("SELECT name FROM sqlite_master WHERE type='table' AND name=" + Literal(table)).empty();
}

void ResultsDb::CreateTable(const std::string& table, const std::vector<Column>& columns,
                            const std::string& primary_key) {
  std::string sql = "CREATE TABLE " + Quoted(table) + " (";
  for (const Column& column : columns) sql += Quoted(column.name) + " " + column.type + ", ";
  sql += "PRIMARY KEY (" + Quoted(primary_key) + "))";
  Execute(sql);
}

std::vector<std::string> ResultsDb::ColumnNames(const std::string& table) {
  std::vector<std::string> names;
  for (const Row& row : Query("PRAGMA table_info(" + Quoted(table) + ")"))
    names.push_back(std::get<std::string>(row[1]));
  return names;
}

void ResultsDb::Insert(const std::string& table, const std::vector<std::string>& columns, const Row& row) {
  std::string sql = "INSERT INTO " + Quoted(table) + " (";
  std::string marks;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    sql += (i ? ", " : "") + Quoted(columns[i]);
    marks += i ? ", ?" : "?";
  }
  sql += ") VALUES (" + marks + ")";
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &raw, nullptr) != SQLITE_OK) Fail("cannot prepare " + sql);
  Statement statement(raw);
  for (std::size_t i = 0; i < row.size(); ++i) {
    const int at = static_cast<int>(i) + 1;
    if (const auto* integer = std::get_if<std::int64_t>(&row[i])) {
      sqlite3_bind_int64(raw, at, *integer);
    } else if (const auto* real = std::get_if<double>(&row[i])) {
      sqlite3_bind_double(raw, at, *real);
    } else if (const auto* text = std::get_if<std::string>(&row[i])) {
      sqlite3_bind_text(raw, at, text->c_str(), static_cast<int>(text->size()), SQLITE_TRANSIENT);
    } else {
      sqlite3_bind_null(raw, at);
    }
  }
  // One statement outside BEGIN is its own transaction: durable once done.
  if (sqlite3_step(raw) != SQLITE_DONE) Fail("cannot insert into " + table);
}

std::vector<Row> ResultsDb::Query(const std::string& sql) {
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &raw, nullptr) != SQLITE_OK) Fail("cannot prepare " + sql);
  Statement statement(raw);
  std::vector<Row> rows;
  while (true) {
    const int step = sqlite3_step(raw);
    if (step == SQLITE_DONE) break;
    if (step != SQLITE_ROW) Fail("cannot read " + sql);
    Row row;
    for (int i = 0; i < sqlite3_column_count(raw); ++i) {
      switch (sqlite3_column_type(raw, i)) {
        case SQLITE_INTEGER: row.emplace_back(static_cast<std::int64_t>(sqlite3_column_int64(raw, i))); break;
        case SQLITE_FLOAT: row.emplace_back(sqlite3_column_double(raw, i)); break;
        case SQLITE_NULL: row.emplace_back(std::monostate{}); break;
        default: row.emplace_back(std::string(reinterpret_cast<const char*>(sqlite3_column_text(raw, i))));
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace tandem::campaign

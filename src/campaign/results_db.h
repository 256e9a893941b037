#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <variant>
#include <vector>

// The campaign's SQLite database (docs/campaigns.md): one row per run in
// `runs`, one per variant in `variants`, and the campaign's identity in
// `campaign`. Every row is its own transaction, so a campaign that dies
// keeps every row it finished.
// SQLite's handle, declared here so that sqlite3.h stays in results_db.cpp.
struct sqlite3;

namespace tandem::campaign {

using Cell = std::variant<std::monostate, std::int64_t, double, std::string>;

struct Column {
  std::string name;
  std::string type;  // TEXT, INTEGER or REAL
};

// A row: one cell per column, in the table's column order.
using Row = std::vector<Cell>;

class ResultsDb {
 public:
  explicit ResultsDb(const std::filesystem::path& file);
  ~ResultsDb();
  ResultsDb(const ResultsDb&) = delete;
  ResultsDb& operator=(const ResultsDb&) = delete;

  bool HasTable(const std::string& table);
  void CreateTable(const std::string& table, const std::vector<Column>& columns, const std::string& primary_key);
  std::vector<std::string> ColumnNames(const std::string& table);
  // Inserts one row, in its own transaction; throws when the key exists.
  void Insert(const std::string& table, const std::vector<std::string>& columns, const Row& row);
  // Every row of a query, cells typed as SQLite stored them.
  std::vector<Row> Query(const std::string& sql);
  void Execute(const std::string& sql);

 private:
  // How long any statement waits for another connection's lock.
  static constexpr std::chrono::milliseconds kBusyTimeout{10000};
  void SwitchToWal();
  [[noreturn]] void Fail(const std::string& what) const;
  sqlite3* db_{nullptr};
  std::filesystem::path file_;
};

// "name" as an SQL identifier, whatever it holds (grid paths have dots).
std::string Quoted(const std::string& name);
// 'text' as an SQL string literal.
std::string Literal(const std::string& text);

}  // namespace tandem::campaign

#include "core/csv_writer.h"

#include <stdexcept>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/number_format.h"

namespace tandem {
namespace {

// Quotes a cell only when it needs it (RFC 4180).
std::string EscapeCell(std::string_view text) {
  if (text.find_first_of(",\"\n") == std::string_view::npos) return std::string(text);
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  quoted += '"';
  return quoted;
}

// A row that does not reach the file (a full disk) stops the run: an
// output that silently lacks rows would lie.
void WriteLine(std::ofstream& out, const std::vector<std::string>& cells, const std::filesystem::path& path) {
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) out << ',';
    out << cells[i];
  }
  out << '\n';
  out.flush();
  if (!out) throw RuntimeFailure("cannot write " + path.string() + ": " + LastSystemError());
}

}  // namespace

CsvWriter::CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns)
    : path_(path), columns_(std::move(columns)), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw RuntimeFailure("cannot write " + path.string() + ": " + LastSystemError());
  std::vector<std::string> header;
  header.reserve(columns_.size());
  for (const auto& column : columns_) header.push_back(EscapeCell(column));
  WriteLine(out_, header, path_);
}

CsvWriter::Row& CsvWriter::Row::Add(double value) {
  cells_.push_back(FormatDouble(value));
  return *this;
}
CsvWriter::Row& CsvWriter::Row::Add(int value) {
  cells_.push_back(std::to_string(value));
  return *this;
}
CsvWriter::Row& CsvWriter::Row::Add(long value) {
  cells_.push_back(std::to_string(value));
  return *this;
}
CsvWriter::Row& CsvWriter::Row::Add(std::string_view text) {
  cells_.push_back(EscapeCell(text));
  return *this;
}
CsvWriter::Row& CsvWriter::Row::AddEmpty() {
  cells_.emplace_back();
  return *this;
}

void CsvWriter::Write(const Row& row) {
  if (row.cells_.size() != columns_.size()) {
    throw std::logic_error("CSV row for " + path_.string() + ": expected " + std::to_string(columns_.size()) +
                           " cells, got " + std::to_string(row.cells_.size()));
  }
  WriteLine(out_, row.cells_, path_);
  if (!out_) throw RuntimeFailure("write failed: " + path_.string());
}

}  // namespace tandem

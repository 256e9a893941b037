#include "render/table_file.h"

#include <charconv>
#include <fstream>

#include "core/errors.h"

namespace tandem::render {
namespace {

std::vector<std::string> SplitLine(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
      cell += c;
    }
  }
  cells.push_back(cell);
  return cells;
}

}  // namespace

TableFile TableFile::Read(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open (is this a Tandem run folder?)");
  TableFile table;
  table.path_ = path;
  std::string line;
  if (!std::getline(in, line)) throw InputError(path.string() + ": empty file; expected a header line");
  table.header_ = SplitLine(line);
  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    auto cells = SplitLine(line);
    if (cells.size() != table.header_.size()) {
      throw InputError(path.string() + ":" + std::to_string(line_number) + ": expected " +
                       std::to_string(table.header_.size()) + " cells, got " + std::to_string(cells.size()));
    }
    table.cells_.push_back(std::move(cells));
  }
  return table;
}

bool TableFile::HasColumn(const std::string& name) const {
  for (const auto& h : header_) {
    if (h == name) return true;
  }
  return false;
}

std::size_t TableFile::Column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return i;
  }
  throw InputError(path_.string() + ": missing column '" + name + "'");
}

const std::string& TableFile::Text(std::size_t row, std::size_t column) const { return cells_.at(row).at(column); }

std::optional<double> TableFile::OptionalNumber(std::size_t row, std::size_t column) const {
  const std::string& text = Text(row, column);
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) {
    if (text == "nan") return std::nullopt;
    throw InputError(path_.string() + ":" + std::to_string(row + 2) + ": column '" + header_[column] + "' has '" +
                     text + "'; expected a number");
  }
  return value;
}

double TableFile::Number(std::size_t row, std::size_t column) const {
  const auto value = OptionalNumber(row, column);
  if (!value) {
    throw InputError(path_.string() + ":" + std::to_string(row + 2) + ": column '" + header_[column] +
                     "' is empty; expected a number");
  }
  return *value;
}

}  // namespace tandem::render

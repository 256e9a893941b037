#include "render/results_table.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/atomic_file.h"
#include "core/number_format.h"

namespace tandem::render {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr int kSignificant = 4;

std::string Label(const ResultsTable::Row& row) { return (row.paper ? "paper " : "Tandem ") + row.method; }

// The collisions column is a count: no decimals.
std::string Cell(const ResultsTable& table, std::size_t column, double value) {
  if (table.header[column + 1] == "collisions" && std::isfinite(value)) return FormatFixed(value, 0);
  return FormatSignificant(value, kSignificant);
}

std::string Csv(const ResultsTable& table) {
  std::ostringstream out;
  out << "method,source";
  for (std::size_t c = 1; c < table.header.size(); ++c) out << ',' << table.header[c];
  out << '\n';
  for (const auto& row : table.rows) {
    out << row.method << ',' << (row.paper ? "paper" : "tandem");
    for (double v : row.values) out << ',' << (std::isnan(v) ? "" : FormatDouble(v));
    out << '\n';
  }
  return out.str();
}

std::string Markdown(const ResultsTable& table) {
  std::ostringstream out;
  out << "Performance measure per vehicle (" << table.scenario << ")\n\n|";
  for (const auto& h : table.header) out << ' ' << h << " |";
  out << "\n|---|";
  for (std::size_t c = 1; c < table.header.size(); ++c) out << "---:|";
  out << '\n';
  for (const auto& row : table.rows) {
    out << "| " << Label(row) << " |";
    for (std::size_t c = 0; c < row.values.size(); ++c) out << ' ' << Cell(table, c, row.values[c]) << " |";
    out << '\n';
  }
  return out.str();
}

std::string Latex(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    if (c == '_' || c == '&' || c == '%' || c == '#' || c == '$') escaped += '\\';
    escaped += c;
  }
  return escaped;
}

std::string Tex(const ResultsTable& table) {
  std::ostringstream out;
  out << "% Tandem's results table (" << Latex(table.scenario) << "); needs \\usepackage{booktabs}\n"
      << "\\begin{tabular}{l" << std::string(table.header.size() - 1, 'r') << "}\n\\toprule\n";
  for (std::size_t c = 0; c < table.header.size(); ++c) out << (c ? " & " : "") << Latex(table.header[c]);
  out << " \\\\\n\\midrule\n";
  bool paper_started = false;
  for (const auto& row : table.rows) {
    if (row.paper && !paper_started) {
      out << "\\midrule\n";
      paper_started = true;
    }
    out << Latex(Label(row));
    for (std::size_t c = 0; c < row.values.size(); ++c) out << " & " << Cell(table, c, row.values[c]);
    out << " \\\\\n";
  }
  out << "\\bottomrule\n\\end{tabular}\n";
  return out.str();
}

}  // namespace

std::string FormatSignificant(double value, int significant) {
  if (std::isnan(value)) return "-";
  // Below the last digit a number of order one shows, it is zero: a leader's
  // 6e-26 is round-off, not a cost.
  if (!std::isfinite(value) || std::abs(value) < std::pow(10.0, -significant))
    return FormatFixed(value, significant - 1);
  const int magnitude = static_cast<int>(std::floor(std::log10(std::abs(value))));
  return FormatFixed(value, std::max(0, significant - 1 - magnitude));
}

ResultsTable BuildResultsTable(const std::vector<RunData>& runs,
                               const std::map<std::string, std::vector<double>>& paper, const std::string& scenario) {
  ResultsTable table;
  table.scenario = scenario;
  table.header = {"method"};
  if (!runs.empty()) {
    for (const auto& c : runs.front().costs) table.header.push_back(c.id);
  }
  table.header.insert(table.header.end(), {"total", "state only", "collisions"});
  const std::size_t columns = table.header.size() - 1;
  for (const RunData& run : runs) {
    ResultsTable::Row row{run.method, false, {}};
    for (const auto& c : run.costs) row.values.push_back(c.cost);
    row.values.push_back(run.total_cost);
    row.values.push_back(run.total_state_cost.value_or(kNan));
    row.values.push_back(static_cast<double>(run.collisions.size()));
    row.values.resize(columns, kNan);
    table.rows.push_back(std::move(row));
  }
  for (const auto& [method, values] : paper) {
    ResultsTable::Row row{method, true, values};
    row.values.resize(columns, kNan);
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::vector<std::filesystem::path> WriteResultsTableFiles(const ResultsTable& table, const std::filesystem::path& png) {
  std::vector<std::filesystem::path> written;
  const std::pair<const char*, std::string> files[] = {
      {".csv", Csv(table)}, {".md", Markdown(table)}, {".tex", Tex(table)}};
  for (const auto& [extension, text] : files) {
    std::filesystem::path file = png;
    file.replace_extension(extension);
    WriteFileAtomically(file, text);
    written.push_back(file);
  }
  return written;
}

}  // namespace tandem::render

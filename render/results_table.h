#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "render/run_data.h"

// The results table as data: one model, written as the PNG (plots.cpp)
// and as CSV, Markdown and LaTeX beside it (docs/outputs.md "plots").
namespace tandem::render {

struct ResultsTable {
  std::string scenario;
  std::vector<std::string> header;  // method, one column per vehicle, total, state only, collisions
  struct Row {
    std::string method;
    bool paper{false};           // the paper's Table 1, not a Tandem run
    std::vector<double> values;  // as header after "method"; NaN where none
  };
  std::vector<Row> rows;
};

ResultsTable BuildResultsTable(const std::vector<RunData>& runs,
                               const std::map<std::string, std::vector<double>>& paper, const std::string& scenario);

// `significant` significant digits, never in exponent notation, and at
// least the integer part: 2275.68 -> "2276", 50.257 -> "50.26", 0.0835 ->
// "0.08350"; below 10^-significant "0.000"; "-" for NaN.
std::string FormatSignificant(double value, int significant);

// results_table.csv (numbers exact, as the run files have them),
// results_table.md and results_table.tex (booktabs; 4 significant digits),
// written whole or not at all; returns the files written.
std::vector<std::filesystem::path> WriteResultsTableFiles(const ResultsTable& table, const std::filesystem::path& png);

}  // namespace tandem::render

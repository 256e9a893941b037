#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace tandem {

// Writes a CSV file with a fixed header, a row at a time. Numbers use
// FormatDouble, so the file is byte-identical for identical values. Each row
// is flushed, so a run that stops early keeps every row written before.
class CsvWriter {
 public:
  CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns);

  class Row {
   public:
    Row& Add(double value);
    Row& Add(int value);
    Row& Add(long value);
    Row& Add(std::string_view text);
    Row& AddEmpty();

   private:
    friend class CsvWriter;
    std::vector<std::string> cells_;
  };

  // Throws std::logic_error when the row's width differs from the header's.
  void Write(const Row& row);
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::ofstream out_;
};

}  // namespace tandem

#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

// A CSV file that a run wrote, read whole, with typed access by column.
// Missing files, columns or malformed numbers throw InputError naming the
// file, the column and the line.
namespace tandem::render {

class TableFile {
 public:
  static TableFile Read(const std::filesystem::path& path);

  std::size_t rows() const { return cells_.size(); }
  bool HasColumn(const std::string& name) const;
  std::size_t columns() const { return header_.size(); }
  const std::string& Header(std::size_t column) const { return header_.at(column); }
  // Throws InputError when the column is missing.
  std::size_t Column(const std::string& name) const;
  const std::string& Text(std::size_t row, std::size_t column) const;
  double Number(std::size_t row, std::size_t column) const;
  // Empty cells give nothing; anything else must be a number.
  std::optional<double> OptionalNumber(std::size_t row, std::size_t column) const;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> cells_;
};

}  // namespace tandem::render

#include "core/csv_writer.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace tandem {
namespace {

std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

TEST(CsvWriter, WritesHeaderRowsAndQuotesOnlyWhenNeeded) {
  const auto path = std::filesystem::temp_directory_path() / "tandem_csv_writer_test.csv";
  {
    CsvWriter writer(path, {"k", "name", "value"});
    CsvWriter::Row row;
    row.Add(3).Add("a,b").Add(0.5);
    writer.Write(row);
    CsvWriter::Row second;
    second.Add(4).Add("plain").AddEmpty();
    writer.Write(second);
  }
  EXPECT_EQ(ReadAll(path), "k,name,value\n3,\"a,b\",0.5\n4,plain,\n");
  std::filesystem::remove(path);
}

TEST(CsvWriter, RejectsARowOfTheWrongWidth) {
  const auto path = std::filesystem::temp_directory_path() / "tandem_csv_writer_width.csv";
  CsvWriter writer(path, {"a", "b"});
  CsvWriter::Row row;
  row.Add(1);
  EXPECT_THROW(writer.Write(row), std::logic_error);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace tandem

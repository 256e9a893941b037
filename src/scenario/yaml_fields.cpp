#include "scenario/yaml_fields.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <map>
#include <sstream>

#include "core/errors.h"

namespace tandem::scenario_detail {
namespace {

std::string ShowValue(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "(nothing)";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  return "a mapping";
}

std::optional<double> ParseDouble(const std::string& text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end) return std::nullopt;
  return value;
}

std::optional<long long> ParseInteger(const std::string& text) {
  long long value = 0;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end) return std::nullopt;
  return value;
}

int LineOf(const YAML::Node& node) { return node.Mark().line + 1; }

}  // namespace

MapReader::MapReader(YAML::Node node, std::string path, std::string file)
    : node_(std::move(node)), path_(std::move(path)), file_(std::move(file)) {
  if (!node_.IsMap()) {
    FailAt(LineOf(node_), path_.empty() ? "(top level)" : path_, ShowValue(node_), "a mapping of keys to values");
  }
}

std::string MapReader::FieldPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

int MapReader::Line(const std::string& key) const {
  const YAML::Node child = node_[key];
  return child.IsDefined() ? LineOf(child) : LineOf(node_);
}

bool MapReader::Has(const std::string& key) const {
  const YAML::Node child = node_[key];
  return child.IsDefined() && !child.IsNull();
}

YAML::Node MapReader::Required(const std::string& key) const {
  const YAML::Node child = node_[key];
  if (!child.IsDefined() || child.IsNull()) {
    FailAt(LineOf(node_), FieldPath(key), "(missing)", "this required field");
  }
  return child;
}

void MapReader::FailAt(int line, const std::string& field, const std::string& value,
                       const std::string& expected) const {
  std::ostringstream message;
  message << file_ << ":" << line << ": field '" << field << "' has value " << value << "; expected "
          << expected;
  throw InputError(message.str());
}

void MapReader::Fail(const std::string& key, const std::string& expected) const {
  const YAML::Node child = node_[key];
  FailAt(Line(key), FieldPath(key), ShowValue(child), expected);
}

void MapReader::Check(bool ok, const std::string& key, const std::string& expected) const {
  if (!ok) Fail(key, expected);
}

double MapReader::Number(const std::string& key, std::optional<double> fallback) {
  read_keys_.insert(key);
  if (!Has(key) && fallback) return *fallback;
  const YAML::Node child = Required(key);
  const auto value = child.IsScalar() ? ParseDouble(child.Scalar()) : std::nullopt;
  if (!value) Fail(key, "a number");
  return *value;
}

int MapReader::Integer(const std::string& key, std::optional<int> fallback) {
  read_keys_.insert(key);
  if (!Has(key) && fallback) return *fallback;
  const YAML::Node child = Required(key);
  const auto value = child.IsScalar() ? ParseInteger(child.Scalar()) : std::nullopt;
  if (!value || *value < -2147483647LL || *value > 2147483647LL) Fail(key, "a whole number");
  return static_cast<int>(*value);
}

bool MapReader::Boolean(const std::string& key, std::optional<bool> fallback) {
  read_keys_.insert(key);
  if (!Has(key) && fallback) return *fallback;
  const YAML::Node child = Required(key);
  if (child.IsScalar() && child.Scalar() == "true") return true;
  if (child.IsScalar() && child.Scalar() == "false") return false;
  Fail(key, "true or false");
}

std::string MapReader::Text(const std::string& key, std::optional<std::string> fallback) {
  read_keys_.insert(key);
  if (!Has(key) && fallback) return *fallback;
  const YAML::Node child = Required(key);
  if (!child.IsScalar() || child.Scalar().empty()) Fail(key, "a non-empty text");
  return child.Scalar();
}

std::vector<std::string> MapReader::TextList(const std::string& key) {
  read_keys_.insert(key);
  const YAML::Node child = Required(key);
  if (!child.IsSequence() || child.size() == 0) Fail(key, "a non-empty list of names");
  std::vector<std::string> items;
  for (const auto& item : child) {
    if (!item.IsScalar() || item.Scalar().empty()) {
      FailAt(LineOf(item), FieldPath(key), ShowValue(item), "a name");
    }
    items.push_back(item.Scalar());
  }
  return items;
}

std::string MapReader::Choice(const std::string& key, const std::vector<std::string>& choices,
                              std::optional<std::string> fallback) {
  const std::string value = Text(key, std::move(fallback));
  for (const auto& choice : choices) {
    if (choice == value) return value;
  }
  std::string expected = "one of:";
  for (const auto& choice : choices) expected += " " + choice;
  Fail(key, expected);
}

std::optional<MapReader> MapReader::Child(const std::string& key) {
  read_keys_.insert(key);
  if (!Has(key)) return std::nullopt;
  return MapReader(node_[key], FieldPath(key), file_);
}

std::vector<MapReader> MapReader::ChildList(const std::string& key, bool required) {
  read_keys_.insert(key);
  if (!Has(key)) {
    if (required) Required(key);
    return {};
  }
  const YAML::Node child = node_[key];
  if (!child.IsSequence() || (required && child.size() == 0)) Fail(key, "a non-empty list");
  std::vector<MapReader> items;
  for (std::size_t i = 0; i < child.size(); ++i) {
    items.emplace_back(child[i], FieldPath(key) + "[" + std::to_string(i) + "]", file_);
  }
  return items;
}

void MapReader::Finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (read_keys_.count(key) == 0) {
      std::string known;
      for (const auto& k : read_keys_) known += (known.empty() ? "" : ", ") + k;
      FailAt(LineOf(entry.first), FieldPath(key), "(unknown key)",
             "one of the known keys here: " + known);
    }
  }
}

namespace {

// yaml-cpp keeps a mapping's duplicate keys and answers lookups with the
// first: a second `seed:` would be ignored without a word. Every mapping,
// however deep, may name a key once.
void RejectDuplicateKeys(const YAML::Node& node, const std::string& path, const std::string& file) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) RejectDuplicateKeys(node[i], path + "[" + std::to_string(i) + "]", file);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> first_line;
  for (const auto& entry : node) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "(a non-text key)";
    const std::string field = path.empty() ? key : path + "." + key;
    const auto [it, inserted] = first_line.emplace(key, LineOf(entry.first));
    if (!inserted) {
      throw InputError(file + ":" + std::to_string(LineOf(entry.first)) + ": field '" + field +
                       "' is given again; expected each key once (first given on line " +
                       std::to_string(it->second) + ")");
    }
    RejectDuplicateKeys(entry.second, field, file);
  }
}

}  // namespace

MapReader OpenYamlFile(const std::string& file) {
  std::error_code error_code;
  if (std::filesystem::exists(file, error_code) && !std::filesystem::is_regular_file(file, error_code)) {
    throw InputError(file + ": the scenario is not a regular file; expected a YAML file");
  }
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAllFromFile(file);
  } catch (const YAML::BadFile&) {
    throw InputError(file + ": cannot open the scenario file");
  } catch (const YAML::ParserException& error) {
    throw InputError(file + ":" + std::to_string(error.mark.line + 1) + ": YAML syntax error: " + error.msg);
  }
  if (documents.empty() || !documents.front().IsDefined() || documents.front().IsNull()) {
    throw InputError(file + ":1: the scenario file is empty");
  }
  if (documents.size() > 1) {
    throw InputError(file + ":" + std::to_string(LineOf(documents[1])) + ": a second YAML document ('---'); expected " +
                     "one scenario per file");
  }
  RejectDuplicateKeys(documents.front(), "", file);
  return MapReader(documents.front(), "", file);
}

std::string MapReader::Name(const std::string& key, std::optional<std::string> fallback) {
  const std::string value = Text(key, std::move(fallback));
  const bool safe = value != "." && value != ".." && std::all_of(value.begin(), value.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
  if (!safe || value.size() > 64) {
    Fail(key, "a name of at most 64 letters, digits and the characters _ - . (it names files and folders)");
  }
  return value;
}

}  // namespace tandem::scenario_detail

#include "scenario/yaml_fields.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "core/errors.h"

namespace tandem::scenario_detail {
namespace {

// A value as a message shows it: control characters escaped (a newline or
// an ESC never reaches the terminal raw), and at most 60 characters.
std::string Printable(const std::string& text) {
  constexpr std::size_t kShown = 60;
  std::string shown;
  for (std::size_t i = 0; i < text.size() && i < kShown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "\\x%02x", c);
      shown += code;
    } else {
      shown += text[i];
    }
  }
  if (text.size() > kShown) shown.append("... (").append(std::to_string(text.size())).append(" characters)");
  return shown;
}

std::string ShowValue(const YAML::Node& node) {
  if (!node.IsDefined()) return "(nothing)";
  if (node.IsNull()) return "null";
  if (node.IsScalar()) return "'" + Printable(node.Scalar()) + "'";
  if (node.IsSequence()) return "a list";
  return "a mapping";
}

// Numbers in a scenario are finite and at most this in magnitude: an
// infinite weight or bound, or one near the largest double, turns the
// controllers' arithmetic into inf and NaN.
constexpr double kLargestNumber = 1e12;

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

MapReader::MapReader(YAML::Node node, std::string path, std::string file,
                     std::shared_ptr<const OverrideOrigins> origins)
    : node_(std::move(node)), path_(std::move(path)), file_(std::move(file)), origins_(std::move(origins)) {
  if (!node_.IsMap()) {
    FailAt(LineOf(node_), path_.empty() ? "(top level)" : path_, ShowValue(node_), "a mapping of keys to values");
  }
}

std::string MapReader::FieldPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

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
  // A value shown as what it is ("a list", "a mapping") reads as "is a
  // list"; a quoted scalar, null or a note in parentheses keeps "has value".
  const bool shown_as_kind = value.rfind("a ", 0) == 0;
  message << Location(line, field) << ": field '" << field << "' " << (shown_as_kind ? "is " : "has value ") << value
          << "; expected " << expected;
  throw InputError(message.str());
}

std::string MapReader::Location(int line, const std::string& field) const {
  if (origins_) {
    for (const auto& [path, origin] : *origins_) {
      const bool inside = field == path || field.rfind(path + ".", 0) == 0 || field.rfind(path + "[", 0) == 0;
      if (inside) return origin;
    }
  }
  return file_ + ":" + std::to_string(line);
}

void MapReader::Fail(const std::string& key, const std::string& expected) const {
  const YAML::Node child = node_[key];
  FailAt(Line(key), FieldPath(key), ShowValue(child), expected);
}

void MapReader::Check(bool ok, const std::string& key, const std::string& expected) const {
  if (!ok) Fail(key, expected);
}

void MapReader::RejectNull(const std::string& key, const std::string& expected) const {
  const YAML::Node child = node_[key];
  if (child.IsDefined() && child.IsNull()) Fail(key, expected + " (leave the key out for its default)");
}

double MapReader::Number(const std::string& key, std::optional<double> fallback) {
  read_keys_.insert(key);
  RejectNull(key, "a number");
  if (!Has(key) && fallback) return *fallback;
  const YAML::Node child = Required(key);
  const auto value = child.IsScalar() ? ParseDouble(child.Scalar()) : std::nullopt;
  if (!value) Fail(key, "a number");
  if (!std::isfinite(*value) || std::abs(*value) > kLargestNumber)
    Fail(key, "a finite number, at most 1e12 in magnitude");
  return *value;
}

int MapReader::Integer(const std::string& key, std::optional<int> fallback) {
  read_keys_.insert(key);
  RejectNull(key, "a whole number");
  if (!Has(key) && fallback) return *fallback;
  const YAML::Node child = Required(key);
  const auto value = child.IsScalar() ? ParseInteger(child.Scalar()) : std::nullopt;
  if (!value || *value < -2147483647LL || *value > 2147483647LL) Fail(key, "a whole number");
  return static_cast<int>(*value);
}

bool MapReader::Boolean(const std::string& key, std::optional<bool> fallback) {
  read_keys_.insert(key);
  RejectNull(key, "true or false");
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

namespace {

std::string YamlText(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter flow;
  flow << YAML::Flow << node;
  return flow.c_str();
}

}  // namespace

std::pair<std::string, int> MapReader::ValueText(const std::string& key) {
  read_keys_.insert(key);
  const YAML::Node child = Required(key);
  if (child.IsScalar() && child.Scalar().empty()) Fail(key, "a value");
  return {YamlText(child), LineOf(child)};
}

std::vector<std::pair<std::string, int>> MapReader::ItemTexts(const std::string& key) {
  read_keys_.insert(key);
  const YAML::Node child = Required(key);
  if (!child.IsSequence() || child.size() == 0) Fail(key, "a non-empty list");
  std::vector<std::pair<std::string, int>> items;
  for (const auto& item : child) {
    if (item.IsNull() || (item.IsScalar() && item.Scalar().empty())) {
      FailAt(LineOf(item), FieldPath(key), ShowValue(item), "a value");
    }
    items.emplace_back(YamlText(item), LineOf(item));
  }
  return items;
}

bool MapReader::IsMapping(const std::string& key) const { return node_[key].IsMap(); }

std::vector<std::string> MapReader::Keys() {
  std::vector<std::string> keys;
  for (const auto& entry : node_) {
    keys.push_back(entry.first.Scalar());
    read_keys_.insert(keys.back());
  }
  return keys;
}

std::optional<MapReader> MapReader::Child(const std::string& key) {
  read_keys_.insert(key);
  if (!Has(key)) return std::nullopt;
  return MapReader(node_[key], FieldPath(key), file_, origins_);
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
    items.emplace_back(child[i], FieldPath(key) + "[" + std::to_string(i) + "]", file_, origins_);
  }
  return items;
}

void MapReader::Finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (read_keys_.count(key) == 0) {
      std::string known;
      for (const auto& k : read_keys_) known += (known.empty() ? "" : ", ") + k;
      FailAt(LineOf(entry.first), FieldPath(key), "(unknown key)", "one of the known keys here: " + known);
    }
  }
}

namespace {

// yaml-cpp keeps a mapping's duplicate keys and answers lookups with the
// first: a second `seed:` would be ignored without a word. Every mapping,
// however deep, may name a key once.
// A file that expands to more nodes than this (through aliases: a few
// kilobytes of `&a [*b, *b, ...]` expand exponentially) is refused before
// anything walks it for long.
constexpr std::size_t kMostYamlNodes = 200000;

void RejectDuplicateKeys(const YAML::Node& node, const std::string& path, const std::string& file,
                         std::size_t& visited) {
  if (++visited > kMostYamlNodes) {
    throw InputError(file + ": the file expands to more than " + std::to_string(kMostYamlNodes) +
                     " YAML nodes (through aliases, most likely); expected a file of ordinary size");
  }
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      RejectDuplicateKeys(node[i], path + "[" + std::to_string(i) + "]", file, visited);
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
                       "' is given again; expected each key once (first given on line " + std::to_string(it->second) +
                       ")");
    }
    RejectDuplicateKeys(entry.second, field, file, visited);
  }
}

}  // namespace

YAML::Node LoadYamlTree(const std::string& file, const std::string& kind) {
  std::error_code error_code;
  if (std::filesystem::exists(file, error_code) && !std::filesystem::is_regular_file(file, error_code)) {
    throw InputError(file + ": the " + kind + " is not a regular file; expected a YAML file");
  }
  {
    // yaml-cpp reads a file whose lines end in CR alone as one long line.
    std::ifstream in(file, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find('\r') != std::string::npos && text.find('\n') == std::string::npos) {
      throw InputError(file + ": the lines of the " + kind +
                       " file end in CR alone (an old Mac format); expected LF or CRLF line ends");
    }
  }
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAllFromFile(file);
  } catch (const YAML::BadFile&) {
    throw InputError(file + ": cannot open the " + kind + " file");
  } catch (const YAML::ParserException& error) {
    throw InputError(file + ":" + std::to_string(error.mark.line + 1) + ": YAML syntax error: " + error.msg);
  }
  if (documents.empty() || !documents.front().IsDefined() || documents.front().IsNull()) {
    throw InputError(file + ":1: the " + kind + " file is empty");
  }
  if (documents.size() > 1) {
    throw InputError(file + ":" + std::to_string(LineOf(documents[1])) + ": a second YAML document ('---'); expected " +
                     "one " + kind + " per file");
  }
  std::size_t visited = 0;
  RejectDuplicateKeys(documents.front(), "", file, visited);
  return documents.front();
}

namespace {

struct PathStep {
  std::string key;                   // a mapping key, or
  std::optional<std::size_t> index;  // a list item
};

std::vector<PathStep> SplitPath(const ScenarioOverride& change) {
  auto fail = [&](const std::string& why) -> std::vector<PathStep> {
    throw InputError(change.origin + ": the path '" + change.path + "' " + why +
                     "; expected dotted keys, list items as [i] (e.g. control.weights.input, platoons[0].lane)");
  };
  std::vector<PathStep> steps;
  std::string word;
  auto flush = [&] {
    if (word.empty()) return false;
    const bool digits =
        std::all_of(word.begin(), word.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
    steps.push_back(digits ? PathStep{"", std::stoul(word)} : PathStep{word, std::nullopt});
    word.clear();
    return true;
  };
  for (std::size_t i = 0; i < change.path.size(); ++i) {
    const char c = change.path[i];
    if (c == '.') {
      if (!flush() && (steps.empty() || change.path[i - 1] != ']')) return fail("has an empty key");
    } else if (c == '[') {
      if (!flush() && steps.empty()) return fail("starts with a list item");
      const std::size_t close = change.path.find(']', i);
      if (close == std::string::npos) return fail("has an unclosed [");
      word = change.path.substr(i + 1, close - i - 1);
      if (word.empty() ||
          !std::all_of(word.begin(), word.end(), [](char d) { return std::isdigit(static_cast<unsigned char>(d)); })) {
        return fail("has a list item that is not a whole number");
      }
      flush();
      i = close;
      if (i + 1 < change.path.size() && change.path[i + 1] != '.' && change.path[i + 1] != '[') {
        return fail("has text right after ]");
      }
    } else {
      word += c;
    }
  }
  if (!flush() && (change.path.empty() || change.path.back() != ']')) return fail("ends without a key");
  return steps;
}

std::string StepText(const std::vector<PathStep>& steps, std::size_t count) {
  std::string text;
  for (std::size_t i = 0; i < count; ++i) {
    if (steps[i].index) {
      text += '[';
      text += std::to_string(*steps[i].index);
      text += ']';
    } else {
      if (!text.empty()) text += '.';
      text += steps[i].key;
    }
  }
  return text;
}

YAML::Node ParseValue(const ScenarioOverride& change) {
  if (change.value.empty()) {
    throw InputError(change.origin + ": no value for '" + change.path + "'; expected PATH=VALUE");
  }
  try {
    return YAML::Load(change.value);
  } catch (const YAML::ParserException& error) {
    throw InputError(change.origin + ": the value '" + change.value + "' is not YAML (" + error.msg + ")");
  }
}

// Puts the override's value in the tree, and records the field paths it
// made (as MapReader::FieldPath spells them) with the override's origin.
void Apply(YAML::Node root, const ScenarioOverride& change, OverrideOrigins& origins) {
  const std::vector<PathStep> steps = SplitPath(change);
  YAML::Node node = root;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const PathStep& step = steps[i];
    const bool last = i + 1 == steps.size();
    if (step.index) {
      if (!node.IsSequence() || *step.index >= node.size()) {
        throw InputError(change.origin + ": '" + StepText(steps, i + 1) + "' does not exist (" +
                         (node.IsSequence() ? "the list has " + std::to_string(node.size()) + " items"
                                            : "'" + StepText(steps, i) + "' is not a list") +
                         "); expected a path into the scenario");
      }
    } else if (!node.IsMap() && !(node.IsNull() && i > 0)) {
      throw InputError(change.origin + ": '" + StepText(steps, i) + "' is not a mapping, so it has no key '" +
                       step.key + "'; expected a path into the scenario");
    }
    if (last) {
      if (step.index) {
        node[*step.index] = ParseValue(change);
      } else {
        node[step.key] = ParseValue(change);
      }
      origins[StepText(steps, steps.size())] = change.origin;
      return;
    }
    YAML::Node next = step.index ? node[*step.index] : node[step.key];
    if (!next.IsDefined() || next.IsNull()) {
      if (step.index) {
        node[*step.index] = YAML::Node(YAML::NodeType::Map);
      } else {
        node[step.key] = YAML::Node(YAML::NodeType::Map);
      }
      next.reset(step.index ? node[*step.index] : node[step.key]);
      origins.emplace(StepText(steps, i + 1), change.origin);
    }
    node.reset(next);
  }
}

}  // namespace

MapReader OpenYamlFile(const std::string& file, const std::vector<ScenarioOverride>& overrides) {
  YAML::Node root = LoadYamlTree(file, "scenario");
  if (!root.IsMap()) return MapReader(root, "", file);  // throws: the top level is not a mapping
  auto origins = std::make_shared<OverrideOrigins>();
  for (const ScenarioOverride& change : overrides) Apply(root, change, *origins);
  return MapReader(root, "", file, std::move(origins));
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

namespace tandem {

// Declared in scenario_loader.h: `--set` is parsed where overrides are applied.
ScenarioOverride ParseSetFlag(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0) {
    throw InputError("--set " + scenario_detail::Printable(text) +
                     ": expected PATH=VALUE, e.g. --set control.weights.input=0.1");
  }
  return {text.substr(0, equals), text.substr(equals + 1), "--set " + scenario_detail::Printable(text)};
}

}  // namespace tandem

#include "scenario/sumo_net.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/errors.h"

namespace tandem {
namespace {

// One start tag: its name, attributes, whether it closes itself, and line.
struct Tag {
  std::string name;
  std::map<std::string, std::string> attributes;
  bool self_closing{false};
  bool end{false};
  int line{};
};

// A reader of exactly what .net.xml files hold: tags with quoted
// attributes, comments, processing instructions and text, which it skips.
class XmlTags {
 public:
  XmlTags(std::string text, std::string file) : text_(std::move(text)), file_(std::move(file)) {}

  std::optional<Tag> Next() {
    while (true) {
      const std::size_t open = text_.find('<', pos_);
      if (open == std::string::npos) return std::nullopt;
      line_ += static_cast<int>(
          std::count(text_.begin() + static_cast<long>(pos_), text_.begin() + static_cast<long>(open), '\n'));
      pos_ = open;
      if (Skip("<!--", "-->") || Skip("<?", "?>") || Skip("<!", ">")) continue;
      return ReadTag();
    }
  }

  [[noreturn]] void Fail(int line, const std::string& what) const {
    throw InputError(file_ + ":" + std::to_string(line) + ": " + what);
  }

 private:
  bool Skip(const std::string& start, const std::string& stop) {
    if (text_.compare(pos_, start.size(), start) != 0) return false;
    const std::size_t close = text_.find(stop, pos_ + start.size());
    if (close == std::string::npos) Fail(line_, "unterminated '" + start + "'; expected '" + stop + "'");
    line_ += static_cast<int>(
        std::count(text_.begin() + static_cast<long>(pos_), text_.begin() + static_cast<long>(close), '\n'));
    pos_ = close + stop.size();
    return true;
  }

  Tag ReadTag() {
    Tag tag;
    tag.line = line_;
    std::size_t i = pos_ + 1;
    if (i < text_.size() && text_[i] == '/') {
      tag.end = true;
      ++i;
    }
    const std::size_t name_end = text_.find_first_of(" \t\r\n/>", i);
    if (name_end == std::string::npos || name_end == i) Fail(line_, "malformed XML tag");
    tag.name = text_.substr(i, name_end - i);
    i = name_end;
    while (true) {
      i = text_.find_first_not_of(" \t\r\n", i);
      if (i == std::string::npos) Fail(tag.line, "unterminated tag <" + tag.name + ">");
      if (text_[i] == '>') break;
      if (text_.compare(i, 2, "/>") == 0) {
        tag.self_closing = true;
        ++i;
        break;
      }
      const std::size_t equals = text_.find('=', i);
      if (equals == std::string::npos || equals + 1 >= text_.size())
        Fail(tag.line, "malformed attribute in <" + tag.name + ">");
      const char quote = text_[equals + 1];
      const std::size_t close = quote == '"' || quote == '\'' ? text_.find(quote, equals + 2) : std::string::npos;
      if (close == std::string::npos) Fail(tag.line, "unquoted or unterminated attribute in <" + tag.name + ">");
      std::string key = text_.substr(i, equals - i);
      key.erase(std::remove_if(key.begin(), key.end(), [](char c) { return c == ' ' || c == '\t'; }), key.end());
      tag.attributes[key] = text_.substr(equals + 2, close - equals - 2);
      i = close + 1;
    }
    line_ += static_cast<int>(
        std::count(text_.begin() + static_cast<long>(pos_), text_.begin() + static_cast<long>(i), '\n'));
    pos_ = i + 1;
    return tag;
  }

  std::string text_;
  std::string file_;
  std::size_t pos_{0};
  int line_{1};
};

double PositiveNumber(const XmlTags& xml, const Tag& tag, const std::string& attribute) {
  const auto found = tag.attributes.find(attribute);
  const std::string id = tag.attributes.count("id") ? tag.attributes.at("id") : "?";
  if (found == tag.attributes.end()) xml.Fail(tag.line, "lane '" + id + "' has no '" + attribute + "'");
  double value = 0.0;
  const std::string& text = found->second;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  // SUMO aborts on an infinite length: finite, too.
  if (result.ec != std::errc() || result.ptr != text.data() + text.size() || !(value > 0.0)) {
    xml.Fail(tag.line, "lane '" + id + "' has " + attribute + " '" + text + "'; expected a number > 0");
  }
  if (!std::isfinite(value)) {
    xml.Fail(tag.line, "lane '" + id + "' has " + attribute + " '" + text + "'; expected a finite number");
  }
  return value;
}

// SUMO's vehicle classes as a lane lists them: "all" or names.
bool Lists(const std::string& classes, const std::string& wanted) {
  std::istringstream words(classes);
  for (std::string word; words >> word;) {
    if (word == wanted || word == "all") return true;
  }
  return false;
}

// "x1,y1 x2,y2 ...": a malformed or non-finite shape leaves the lane without
// one (the shape is only drawn and used by tandem init, never checked), so
// that no NaN coordinate reaches an output.
std::vector<std::pair<double, double>> Shape(const std::string& text) {
  std::vector<std::pair<double, double>> points;
  std::istringstream words(text);
  for (std::string word; words >> word;) {
    const std::size_t comma = word.find(',');
    if (comma == std::string::npos) return {};
    double x = 0.0, y = 0.0;
    const auto rx = std::from_chars(word.data(), word.data() + comma, x);
    const auto ry = std::from_chars(word.data() + comma + 1, word.data() + word.size(), y);
    if (rx.ec != std::errc() || ry.ec != std::errc() || !std::isfinite(x) || !std::isfinite(y)) return {};
    points.emplace_back(x, y);
  }
  return points;
}

}  // namespace

double SumoEdge::speed_limit_mps() const {
  double limit = 0.0;
  for (const SumoLane& lane : lanes) limit = std::max(limit, lane.speed_limit_mps);
  return limit;
}

SumoNet ReadSumoNet(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read the SUMO network");
  std::stringstream buffer;
  buffer << in.rdbuf();
  XmlTags xml(buffer.str(), file.string());
  const std::optional<Tag> root = xml.Next();
  constexpr const char* kExpected = "expected <net>, a SUMO network as netconvert writes it (not a node or edge file)";
  if (!root) xml.Fail(1, std::string("no XML element; ") + kExpected);
  if (root->name != "net") xml.Fail(root->line, "the root element is <" + root->name + ">; " + kExpected);
  SumoNet net;
  SumoEdge* edge = nullptr;
  while (const std::optional<Tag> tag = xml.Next()) {
    if (tag->end) {
      if (tag->name == "edge") edge = nullptr;
      continue;
    }
    const auto& a = tag->attributes;
    if (tag->name == "edge") {
      const bool internal = a.count("function") && a.at("function") == "internal";
      if (!a.count("id")) xml.Fail(tag->line, "an <edge> without an id");
      edge = nullptr;
      if (!internal) {
        edge = &net.edges[a.at("id")];
        edge->id = a.at("id");
      }
      if (tag->self_closing) edge = nullptr;
    } else if (tag->name == "lane" && edge) {
      SumoLane lane;
      lane.index = a.count("index") ? std::atoi(a.at("index").c_str()) : static_cast<int>(edge->lanes.size());
      lane.length_m = PositiveNumber(xml, *tag, "length");
      lane.speed_limit_mps = PositiveNumber(xml, *tag, "speed");
      if (a.count("allow")) lane.allows_passenger = Lists(a.at("allow"), "passenger");
      if (a.count("disallow")) lane.allows_passenger = !Lists(a.at("disallow"), "passenger");
      if (a.count("shape")) lane.shape = Shape(a.at("shape"));
      edge->lanes.push_back(lane);
    } else if (tag->name == "connection" && a.count("from") && a.count("to")) {
      if (a.at("from").rfind(':', 0) != 0) net.connections.insert({a.at("from"), a.at("to")});
    }
  }
  if (net.edges.empty()) xml.Fail(1, "the network has no edges");
  return net;
}

}  // namespace tandem

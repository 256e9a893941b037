#include "scenario/sumo_net.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>

#include "core/errors.h"
#include "scenario/xml_tags.h"

namespace tandem {
namespace {

double PositiveNumber(const XmlTags& xml, const XmlTag& tag, const std::string& attribute) {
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
  XmlTags xml = XmlTags::OfFile(file, "SUMO network");
  xml.Root({"net"}, "expected <net>, a SUMO network as netconvert writes it (not a node or edge file)");
  SumoNet net;
  SumoEdge* edge = nullptr;
  while (const std::optional<XmlTag> tag = xml.Next()) {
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

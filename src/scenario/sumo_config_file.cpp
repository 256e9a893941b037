#include "scenario/sumo_config_file.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "scenario/xml_tags.h"

namespace tandem {
namespace {

// SUMO's file lists are separated by commas (or spaces, which it accepts too).
std::vector<std::filesystem::path> Files(const std::string& value, const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  std::string item;
  for (std::istringstream in(value); std::getline(in, item, ',');) {
    std::istringstream words(item);
    for (std::string word; words >> word;) {
      const std::filesystem::path path(word);
      files.push_back(path.is_absolute() ? path : (dir / path).lexically_normal());
    }
  }
  return files;
}

double Seconds(const XmlTags& xml, const XmlTag& tag, const std::string& value, bool positive) {
  double seconds = 0.0;
  const auto result = std::from_chars(value.data(), value.data() + value.size(), seconds);
  const bool ok = result.ec == std::errc() && result.ptr == value.data() + value.size() && std::isfinite(seconds) &&
                  (positive ? seconds > 0.0 : seconds >= 0.0);
  if (!ok) {
    xml.Fail(tag.line, "option '" + tag.name + "' has value '" + value + "'; expected a number of seconds" +
                           (positive ? " > 0" : " >= 0") + " (SUMO's time in seconds; Tandem reads no other form)");
  }
  return seconds;
}

}  // namespace

SumoConfigFile ReadSumoConfigFile(const std::filesystem::path& file) {
  XmlTags xml = XmlTags::OfFile(file, "SUMO configuration");
  xml.Root({"configuration", "sumoConfiguration"},
           "expected <configuration>, a SUMO configuration as sumo --save-configuration writes it");
  const std::filesystem::path dir = std::filesystem::absolute(file).parent_path();
  SumoConfigFile config;
  while (const std::optional<XmlTag> tag = xml.Next()) {
    const auto value = tag->attributes.find("value");
    if (tag->end || value == tag->attributes.end()) continue;
    const std::string& name = tag->name;
    if (name == "net-file" || name == "n") {
      const std::vector<std::filesystem::path> nets = Files(value->second, dir);
      if (nets.size() != 1)
        xml.Fail(tag->line, "option 'net-file' has value '" + value->second + "'; expected one file");
      config.network_file = nets.front();
    } else if (name == "route-files" || name == "r") {
      config.route_files = Files(value->second, dir);
    } else if (name == "additional-files" || name == "a") {
      config.additional_files = Files(value->second, dir);
    } else if (name == "begin" || name == "b") {
      config.begin_s = Seconds(xml, *tag, value->second, false);
    } else if (name == "step-length") {
      config.step_length_s = Seconds(xml, *tag, value->second, true);
    }
  }
  return config;
}

bool LooksLikeSumoConfig(const std::filesystem::path& file) {
  if (file.extension() == ".sumocfg") return true;
  std::ifstream in(file, std::ios::binary);
  std::string start(64, '\0');
  in.read(start.data(), static_cast<std::streamsize>(start.size()));
  start.resize(static_cast<std::size_t>(in.gcount()));
  const std::size_t first = start.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
  return first != std::string::npos && start[first] == '<';
}

}  // namespace tandem

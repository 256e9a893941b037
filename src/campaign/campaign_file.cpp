#include "campaign/campaign_file.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include "control/method.h"
#include "core/errors.h"
#include "scenario/yaml_fields.h"

namespace tandem::campaign {
namespace {

using scenario_detail::MapReader;

std::vector<std::uint64_t> ReadSeeds(MapReader& root) {
  std::vector<std::uint64_t> seeds;
  if (root.IsMapping("seeds")) {
    MapReader range = *root.Child("seeds");
    const int first = range.Integer("first");
    range.Check(first >= 0, "first", "a seed >= 0");
    const int count = range.Integer("count");
    range.Check(count >= 1 && count <= 100000, "count", "a number of seeds from 1 to 100000");
    range.Finish();
    for (int i = 0; i < count; ++i) seeds.push_back(static_cast<std::uint64_t>(first) + static_cast<std::uint64_t>(i));
    return seeds;
  }
  std::set<std::uint64_t> seen;
  for (const auto& [text, line] : root.ItemTexts("seeds")) {
    const bool digits = std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!digits || text.size() > 18) {
      throw InputError(root.Location(line, "seeds") + ": field 'seeds' has value '" + text +
                       "'; expected whole numbers >= 0, or {first: S, count: N}");
    }
    const std::uint64_t seed = std::stoull(text);
    if (!seen.insert(seed).second) {
      throw InputError(root.Location(line, "seeds") + ": field 'seeds' has value '" + text +
                       "' twice; expected each seed once");
    }
    seeds.push_back(seed);
  }
  return seeds;
}

std::vector<std::string> ReadMethods(MapReader& root) {
  const std::vector<std::string> known = control::MethodNames();
  if (!root.Has("methods")) return known;
  std::vector<std::string> methods;
  std::string choices;
  for (const std::string& name : known) choices += " " + name;
  for (const auto& [name, line] : root.ItemTexts("methods")) {
    const std::string where = root.Location(line, "methods") + ": field 'methods' has value '" + name + "'";
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      throw InputError(where + "; expected one of:" + choices);
    }
    if (std::find(methods.begin(), methods.end(), name) != methods.end()) {
      throw InputError(where + " twice; expected each method once");
    }
    methods.push_back(name);
  }
  return methods;
}

std::vector<std::vector<std::string>> ReadZipGroups(MapReader& root, const std::vector<std::string>& grid_paths) {
  std::vector<std::vector<std::string>> groups;
  if (!root.Has("zip")) return groups;
  std::set<std::string> zipped;
  for (const auto& [text, line] : root.ItemTexts("zip")) {
    const YAML::Node group = YAML::Load(text);
    const std::string where = root.Location(line, "zip") + ": field 'zip' has value '" + text + "'";
    if (!group.IsSequence() || group.size() < 2) {
      throw InputError(where + "; expected lists of two or more grid paths that vary together");
    }
    std::vector<std::string> paths;
    for (const auto& item : group) {
      const std::string path = item.IsScalar() ? item.Scalar() : "";
      if (std::find(grid_paths.begin(), grid_paths.end(), path) == grid_paths.end()) {
        throw InputError(where + "; expected paths given in 'grid' ('" + path + "' is not)");
      }
      if (!zipped.insert(path).second)
        throw InputError(where + "; expected each path in one zip group ('" + path + "' is twice)");
      paths.push_back(path);
    }
    groups.push_back(paths);
  }
  return groups;
}

// The grid's paths, as axes: one per path, except that a zip group is one.
std::vector<GridAxis> ReadGrid(MapReader& root) {
  std::map<std::string, GridAxis> single;
  std::vector<std::string> order;
  if (auto grid = root.Child("grid")) {
    for (const std::string& path : grid->Keys()) {
      GridAxis axis;
      axis.paths = {path};
      axis.values.emplace_back();
      axis.lines.emplace_back();
      for (const auto& [text, line] : grid->ItemTexts(path)) {
        axis.values.back().push_back(text);
        axis.lines.back().push_back(line);
      }
      single.emplace(path, axis);
      order.push_back(path);
    }
    grid->Finish();
  }
  const auto groups = ReadZipGroups(root, order);
  std::vector<GridAxis> axes;
  std::set<std::string> done;
  for (const std::string& path : order) {
    if (done.count(path)) continue;
    const auto group = std::find_if(groups.begin(), groups.end(),
                                    [&](const auto& g) { return std::find(g.begin(), g.end(), path) != g.end(); });
    if (group == groups.end()) {
      axes.push_back(single.at(path));
      done.insert(path);
      continue;
    }
    GridAxis zipped;
    for (const std::string& member : *group) {
      const GridAxis& one = single.at(member);
      if (!zipped.paths.empty() && one.size() != zipped.size()) {
        root.Fail("zip", "grid lists of one length in each zip group ('" + member + "' has " +
                             std::to_string(one.size()) + " values, '" + zipped.paths.front() + "' has " +
                             std::to_string(zipped.size()) + ")");
      }
      zipped.paths.push_back(member);
      zipped.values.push_back(one.values.front());
      zipped.lines.push_back(one.lines.front());
      done.insert(member);
    }
    axes.push_back(zipped);
  }
  return axes;
}

std::vector<ScenarioOverride> ReadFixed(MapReader& root) {
  std::vector<ScenarioOverride> fixed;
  auto set = root.Child("set");
  if (!set) return fixed;
  for (const std::string& path : set->Keys()) {
    const auto [value, line] = set->ValueText(path);
    fixed.push_back({path, value, set->Location(line, "set." + path) + " (set " + path + ": " + value + ")"});
  }
  return fixed;
}

std::string RunId(const Variant& variant, std::uint64_t seed, const std::string& method, std::size_t seed_width) {
  char seed_text[32];
  std::snprintf(seed_text, sizeof seed_text, "s%0*llu", static_cast<int>(seed_width),
                static_cast<unsigned long long>(seed));
  return variant.id + "-" + seed_text + "-" + method;
}

}  // namespace

std::vector<std::string> Campaign::GridPaths() const {
  std::vector<std::string> paths;
  for (const GridAxis& axis : axes) paths.insert(paths.end(), axis.paths.begin(), axis.paths.end());
  return paths;
}

std::string Variant::Label() const {
  std::string label;
  for (const auto& [path, value] : values) {
    if (!label.empty()) label += ", ";
    label += path;
    label += '=';
    label += value;
  }
  return label.empty() ? "(the scenario as it is)" : label;
}

Campaign LoadCampaign(const std::filesystem::path& file) {
  const std::string file_text = file.string();
  MapReader root(scenario_detail::LoadYamlTree(file_text, "campaign"), "", file_text);
  Campaign campaign;
  campaign.file = std::filesystem::absolute(file);
  campaign.file_label = file_text;
  campaign.name = root.Name("name");
  root.Text("description", "");
  const std::string scenario = root.Text("scenario");
  campaign.scenario_file = (campaign.file.parent_path() / scenario).lexically_normal();
  root.Check(std::filesystem::is_regular_file(campaign.scenario_file), "scenario",
             "a scenario file, relative to the campaign file (" + campaign.scenario_file.string() + " is not a file)");
  campaign.methods = ReadMethods(root);
  campaign.seeds = ReadSeeds(root);
  campaign.axes = ReadGrid(root);
  campaign.fixed = ReadFixed(root);
  campaign.plant = root.Choice("plant", {"sumo", "model"}, "sumo");
  if (root.Has("max_steps")) {
    campaign.max_steps = root.Integer("max_steps");
    root.Check(*campaign.max_steps >= 1, "max_steps", "a number of steps >= 1");
  }
  campaign.render = root.Boolean("render", false);
  campaign.check_sumo_network = root.Boolean("network_check", true);
  root.Finish();
  std::size_t runs = campaign.methods.size() * campaign.seeds.size();
  for (const GridAxis& axis : campaign.axes) runs *= axis.size();
  root.Check(runs <= 1000000, "grid", "at most a million runs (this campaign asks for " + std::to_string(runs) + ")");
  return campaign;
}

std::vector<Variant> ExpandVariants(const Campaign& campaign) {
  std::size_t count = 1;
  for (const GridAxis& axis : campaign.axes) count *= axis.size();
  const std::size_t width = std::max<std::size_t>(2, std::to_string(count - 1).size());
  std::vector<Variant> variants;
  for (std::size_t index = 0; index < count; ++index) {
    Variant variant;
    variant.index = static_cast<int>(index);
    char id[32];
    std::snprintf(id, sizeof id, "v%0*zu", static_cast<int>(width), index);
    variant.id = id;
    variant.overrides = campaign.fixed;
    // Mixed radix, the first axis slowest.
    std::size_t rest = index;
    std::size_t stride = count;
    for (const GridAxis& axis : campaign.axes) {
      stride /= axis.size();
      const std::size_t at = rest / stride;
      rest %= stride;
      for (std::size_t p = 0; p < axis.paths.size(); ++p) {
        const std::string& value = axis.values[p][at];
        variant.values.emplace_back(axis.paths[p], value);
        variant.overrides.push_back({axis.paths[p], value,
                                     campaign.file_label + ":" + std::to_string(axis.lines[p][at]) + " (grid " +
                                         axis.paths[p] + ": " + value + ")"});
      }
    }
    variants.push_back(variant);
  }
  return variants;
}

std::vector<RunSpec> ExpandRuns(const Campaign& campaign, const std::vector<Variant>& variants) {
  std::uint64_t largest = 0;
  for (std::uint64_t seed : campaign.seeds) largest = std::max(largest, seed);
  const std::size_t seed_width = std::max<std::size_t>(4, std::to_string(largest).size());
  std::vector<RunSpec> runs;
  for (const Variant& variant : variants) {
    for (std::uint64_t seed : campaign.seeds) {
      for (const std::string& method : campaign.methods) {
        runs.push_back({RunId(variant, seed, method, seed_width), variant.index, seed, method});
      }
    }
  }
  return runs;
}

ScenarioLoadOptions LoadOptionsOf(const Campaign& campaign, const Variant& variant) {
  ScenarioLoadOptions options;
  options.check_sumo_network = campaign.check_sumo_network;
  options.overrides = variant.overrides;
  return options;
}

void ValidateVariants(const Campaign& campaign, const std::vector<Variant>& variants) {
  for (const Variant& variant : variants) {
    try {
      LoadScenario(campaign.scenario_file, LoadOptionsOf(campaign, variant));
    } catch (const InputError& error) {
      throw InputError(std::string(error.what()) + "\n(in variant " + variant.id + ": " + variant.Label() + ")");
    }
  }
}

}  // namespace tandem::campaign

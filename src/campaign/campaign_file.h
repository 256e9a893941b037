#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario_loader.h"

// A campaign file: one scenario, methods, seeds and a grid of scenario
// fields (docs/campaigns.md), expanded into the runs it asks for.
namespace tandem::campaign {

// One swept dimension: a grid path alone, or a `zip` group of paths whose
// lists have one length and vary together.
struct GridAxis {
  std::vector<std::string> paths;
  std::vector<std::vector<std::string>> values;  // per path, the YAML text of each value
  std::vector<std::vector<int>> lines;           // per path, the campaign file's line of each value
  std::size_t size() const { return values.front().size(); }
};

struct Campaign {
  std::string name;
  std::filesystem::path file;           // the campaign file, absolute
  std::string file_label;               // the campaign file as given, for messages
  std::filesystem::path scenario_file;  // absolute
  std::vector<std::string> methods;
  std::vector<std::uint64_t> seeds;
  std::vector<GridAxis> axes;           // in the file's order
  std::vector<ScenarioOverride> fixed;  // `set:`, applied to every variant before the grid
  std::string plant{"sumo"};
  std::optional<int> max_steps;
  bool render{false};
  bool check_sumo_network{true};
  std::vector<std::string> GridPaths() const;  // every axis's paths, in order
};

// One combination of grid values.
struct Variant {
  int index{};
  std::string id;                                           // v00, v01, ...
  std::vector<std::pair<std::string, std::string>> values;  // grid path -> YAML text
  std::vector<ScenarioOverride> overrides;                  // fixed, then the grid's
  std::string Label() const;                                // "path=value, path=value"
};

// One run of the campaign: a variant, a seed and a method.
struct RunSpec {
  std::string run_id;  // v00-s0001-predicted: sortable, and a folder name
  int variant{};
  std::uint64_t seed{};
  std::string method;
};

// Reads and checks a campaign file. Throws InputError naming the file, the
// line, the field, the value and what was expected.
Campaign LoadCampaign(const std::filesystem::path& file);

// Every combination of the axes, the first axis slowest.
std::vector<Variant> ExpandVariants(const Campaign& campaign);

// Every (variant, seed, method), in that order of nesting.
std::vector<RunSpec> ExpandRuns(const Campaign& campaign, const std::vector<Variant>& variants);

// Loads every variant's scenario as its runs will, so that a bad grid value
// stops the campaign before its first run. Throws InputError.
void ValidateVariants(const Campaign& campaign, const std::vector<Variant>& variants);

// The load options of one variant's runs.
ScenarioLoadOptions LoadOptionsOf(const Campaign& campaign, const Variant& variant);

}  // namespace tandem::campaign

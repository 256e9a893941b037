#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "scenario/scenario_loader.h"

// Strict, located reading of YAML mappings for the scenario and campaign
// readers. Every failure names the file, the line, the field, the value and
// what was expected, and throws InputError. Keys that are never read are
// errors. A value that an override put in place is blamed on the override
// (`--set PATH=VALUE`, or the campaign line), not on the file.
namespace tandem::scenario_detail {

// Field path (as FieldPath writes it) -> where the value came from.
using OverrideOrigins = std::map<std::string, std::string>;

class MapReader {
 public:
  MapReader(YAML::Node node, std::string path, std::string file,
            std::shared_ptr<const OverrideOrigins> origins = nullptr);

  bool Has(const std::string& key) const;
  double Number(const std::string& key, std::optional<double> fallback = std::nullopt);
  int Integer(const std::string& key, std::optional<int> fallback = std::nullopt);
  bool Boolean(const std::string& key, std::optional<bool> fallback = std::nullopt);
  std::string Text(const std::string& key, std::optional<std::string> fallback = std::nullopt);
  std::vector<std::string> TextList(const std::string& key);
  // A text that is safe as a file or folder name and in a CSV cell: letters,
  // digits and _ - . only, at most 64 of them, neither "." nor "..".
  std::string Name(const std::string& key, std::optional<std::string> fallback = std::nullopt);
  // The text must be one of `choices`.
  std::string Choice(const std::string& key, const std::vector<std::string>& choices,
                     std::optional<std::string> fallback = std::nullopt);

  // The items of a non-empty list, each as YAML text with its line (a
  // campaign's grid values and methods).
  std::vector<std::pair<std::string, int>> ItemTexts(const std::string& key);
  // A required value of any kind, as YAML text, with its line.
  std::pair<std::string, int> ValueText(const std::string& key);
  bool IsMapping(const std::string& key) const;
  // Every key of this mapping, in the file's order; all count as read.
  std::vector<std::string> Keys();

  std::optional<MapReader> Child(const std::string& key);
  std::vector<MapReader> ChildList(const std::string& key, bool required);

  // Checks a value already read: throws with the key's line unless ok.
  void Check(bool ok, const std::string& key, const std::string& expected) const;
  [[noreturn]] void Fail(const std::string& key, const std::string& expected) const;

  // Throws if the mapping has a key that was never read.
  void Finish() const;

  const std::string& path() const { return path_; }
  std::string FieldPath(const std::string& key) const;
  int Line(const std::string& key) const;  // 1-based; the mapping's line if the key is absent
  // Where a field's value came from: file:line, or the override that set it.
  std::string Location(int line, const std::string& field) const;

 private:
  YAML::Node Required(const std::string& key) const;
  // A key given as null (`key:`, `~`, `--set key=null`) is refused where a
  // value is expected: it would silently stand for the default.
  void RejectNull(const std::string& key, const std::string& expected) const;
  [[noreturn]] void FailAt(int line, const std::string& field, const std::string& value,
                           const std::string& expected) const;

  YAML::Node node_;
  std::string path_;
  std::string file_;
  std::shared_ptr<const OverrideOrigins> origins_;
  std::set<std::string> read_keys_;
};

// Reads the top-level mapping of a YAML file; throws InputError on a syntax
// error or a missing file. `overrides` are applied in order: a path is
// dotted, with list items as `[i]` (platoons[0].lane) or `.i`; it may end in
// a key the file lacks, and mappings on the way are made as needed.
MapReader OpenYamlFile(const std::string& file, const std::vector<ScenarioOverride>& overrides = {});

// The YAML tree of a file, strictly read (no duplicate keys, one document).
YAML::Node LoadYamlTree(const std::string& file, const std::string& kind);  // kind: "scenario", "campaign"

}  // namespace tandem::scenario_detail

#pragma once

#include <optional>
#include <string>
#include <vector>

namespace tandem::control {

// The control methods Tandem runs side by side (docs/method.md 2.6): the
// paper's DMPC with R-PNC's predicted delays, its worst-case-delay
// baseline, a zero-delay bound, the newest delivered message without
// prediction (latest), and the linear CACCs that Plexe ships as
// familiar references: the PATH CACC and Ploeg's, each over the scenario's
// network or over Plexe's ideal one, and the PATH CACC with same-step
// (acausal) information.
enum class Method {
  kPredicted,
  kWorstCase,
  kZeroDelay,
  kLatest,
  kCacc,
  kCaccIdeal,
  kCaccOracle,
  kPloeg,
  kPloegIdeal,
};

std::string MethodName(Method method);
std::optional<Method> ParseMethod(const std::string& name);
std::vector<Method> AllMethods();
std::vector<std::string> MethodNames();
// The three DMPC methods.
bool IsDmpc(Method method);
// Whether the method's messages cross the scenario's network (R-PNC).
bool UsesNetwork(Method method);
// What information the method's controllers have, in a few words.
std::string MethodInformation(Method method);

}  // namespace tandem::control

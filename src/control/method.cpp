#include "control/method.h"

#include <stdexcept>

namespace tandem::control {
namespace {

// Every method, named once. docs/method.md 2.6 says what each one is, 2.6a
// what codesign adds.
const std::vector<MethodSpec> kMethods = {
    {Method::kPredicted, "predicted", "R-PNC cell, predicted delays", Controller::kDmpc, Information::kPredicted, true,
     NetworkKind::kCell, Commitment::kReliable},
    {Method::kWorstCase, "worst-case", "R-PNC cell, delay tau_bar", Controller::kDmpc, Information::kWorstCase, false,
     NetworkKind::kCell, Commitment::kNone},
    {Method::kZeroDelay, "zero-delay", "same step, no loss (bound)", Controller::kDmpc, Information::kSameStep, true,
     NetworkKind::kCellAndSameStepLink, Commitment::kNone},
    {Method::kLatest, "latest", "R-PNC cell, newest, no prediction", Controller::kDmpc, Information::kLatest, false,
     NetworkKind::kCell, Commitment::kNone},
    {Method::kCacc, "cacc", "R-PNC cell, newest beacon", Controller::kPathCacc, Information::kNewestBeacon, false,
     NetworkKind::kCell, Commitment::kNone},
    {Method::kCaccIdeal, "cacc-ideal", "ideal, 1 step old", Controller::kPathCacc, Information::kPlexeIdeal, false,
     NetworkKind::kIdeal, Commitment::kNone},
    {Method::kCaccOracle, "cacc-oracle", "same step (acausal)", Controller::kPathCacc, Information::kSameStep, false,
     NetworkKind::kSameStepLink, Commitment::kNone},
    {Method::kPloeg, "ploeg", "R-PNC cell, newest beacon", Controller::kPloeg, Information::kNewestBeacon, false,
     NetworkKind::kCell, Commitment::kNone},
    {Method::kPloegIdeal, "ploeg-ideal", "ideal, 1 step old", Controller::kPloeg, Information::kPlexeIdeal, false,
     NetworkKind::kIdeal, Commitment::kNone},
    {Method::kCodesign, "codesign", "R-PNC cell, path deadlines, radar, held plans, safety brake", Controller::kDmpc,
     Information::kPredicted, true, NetworkKind::kCell, Commitment::kCodesign},
};

}  // namespace

const std::vector<MethodSpec>& MethodTable() { return kMethods; }

const MethodSpec& SpecOf(Method method) {
  for (const MethodSpec& spec : kMethods) {
    if (spec.method == method) return spec;
  }
  throw std::logic_error("method " + std::to_string(static_cast<int>(method)) + " has no row in the method table");
}

std::string MethodName(Method method) { return std::string(SpecOf(method).name); }

std::optional<Method> ParseMethod(const std::string& name) {
  for (const MethodSpec& spec : kMethods) {
    if (spec.name == name) return spec.method;
  }
  return std::nullopt;
}

std::vector<Method> AllMethods() {
  std::vector<Method> methods;
  for (const MethodSpec& spec : kMethods) methods.push_back(spec.method);
  return methods;
}

std::vector<std::string> MethodNames() {
  std::vector<std::string> names;
  for (const MethodSpec& spec : kMethods) names.emplace_back(spec.name);
  return names;
}

bool IsDmpc(Method method) { return SpecOf(method).controller == Controller::kDmpc; }

bool UsesCell(Method method) {
  switch (SpecOf(method).network) {
    case NetworkKind::kCell:
    case NetworkKind::kCellAndSameStepLink: return true;
    case NetworkKind::kIdeal:
    case NetworkKind::kSameStepLink: return false;
  }
  return false;
}

std::string MethodInformation(Method method) { return std::string(SpecOf(method).description); }

bool DecidesInTurn(Information information) {
  switch (information) {
    case Information::kSameStep: return true;
    case Information::kPredicted:
    case Information::kWorstCase:
    case Information::kLatest:
    case Information::kNewestBeacon:
    case Information::kPlexeIdeal: return false;
  }
  return false;
}

bool NestsPromises(Information information) { return !DecidesInTurn(information); }

bool ReadsSpeedOfNow(Information information) {
  switch (information) {
    case Information::kPlexeIdeal: return true;
    case Information::kPredicted:
    case Information::kWorstCase:
    case Information::kLatest:
    case Information::kSameStep:
    case Information::kNewestBeacon: return false;
  }
  return false;
}

}  // namespace tandem::control

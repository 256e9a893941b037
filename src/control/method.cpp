#include "control/method.h"

namespace tandem::control {

std::string MethodName(Method method) {
  switch (method) {
    case Method::kPredicted: return "predicted";
    case Method::kWorstCase: return "worst-case";
    case Method::kZeroDelay: return "zero-delay";
    case Method::kLatest: return "latest";
    case Method::kCacc: return "cacc";
    case Method::kCaccIdeal: return "cacc-ideal";
    case Method::kCaccOracle: return "cacc-oracle";
    case Method::kPloeg: return "ploeg";
    case Method::kPloegIdeal: return "ploeg-ideal";
  }
  return "predicted";
}

std::optional<Method> ParseMethod(const std::string& name) {
  for (Method method : AllMethods()) {
    if (MethodName(method) == name) return method;
  }
  return std::nullopt;
}

std::vector<Method> AllMethods() {
  return {Method::kPredicted,  Method::kWorstCase,  Method::kZeroDelay, Method::kLatest, Method::kCacc,
          Method::kCaccIdeal,  Method::kCaccOracle, Method::kPloeg,     Method::kPloegIdeal};
}

std::vector<std::string> MethodNames() {
  std::vector<std::string> names;
  for (Method method : AllMethods()) names.push_back(MethodName(method));
  return names;
}

bool IsDmpc(Method method) {
  return method == Method::kPredicted || method == Method::kWorstCase || method == Method::kZeroDelay ||
         method == Method::kLatest;
}

bool UsesNetwork(Method method) { return IsDmpc(method) || method == Method::kCacc || method == Method::kPloeg; }

std::string MethodInformation(Method method) {
  switch (method) {
    case Method::kPredicted: return "R-PNC cell, predicted delays";
    case Method::kWorstCase: return "R-PNC cell, delay tau_bar";
    case Method::kZeroDelay: return "same step, no loss (bound)";
    case Method::kLatest: return "R-PNC cell, newest, no prediction";
    case Method::kCacc: return "R-PNC cell, newest beacon";
    case Method::kCaccIdeal: return "ideal, 1 step old";
    case Method::kCaccOracle: return "same step (acausal)";
    case Method::kPloeg: return "R-PNC cell, newest beacon";
    case Method::kPloegIdeal: return "ideal, 1 step old";
  }
  return "";
}

}  // namespace tandem::control

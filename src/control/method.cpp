#include "control/method.h"

namespace tandem::control {

std::string MethodName(Method method) {
  switch (method) {
    case Method::kPredicted: return "predicted";
    case Method::kWorstCase: return "worst-case";
    case Method::kZeroDelay: return "zero-delay";
    case Method::kCacc: return "cacc";
  }
  return "predicted";
}

std::optional<Method> ParseMethod(const std::string& name) {
  for (Method method : AllMethods()) {
    if (MethodName(method) == name) return method;
  }
  return std::nullopt;
}

std::vector<Method> AllMethods() { return {Method::kPredicted, Method::kWorstCase, Method::kZeroDelay, Method::kCacc}; }

std::vector<std::string> MethodNames() {
  std::vector<std::string> names;
  for (Method method : AllMethods()) names.push_back(MethodName(method));
  return names;
}

bool IsDmpc(Method method) { return method != Method::kCacc; }

}  // namespace tandem::control

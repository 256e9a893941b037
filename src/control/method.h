#pragma once

#include <optional>
#include <string>
#include <vector>

namespace tandem::control {

// The control methods Tandem runs side by side (docs/method.md 2.6): the
// paper's DMPC with R-PNC's predicted delays, its worst-case-delay
// baseline, a zero-delay bound, and the PATH CACC as a familiar reference.
enum class Method { kPredicted, kWorstCase, kZeroDelay, kCacc };

std::string MethodName(Method method);
std::optional<Method> ParseMethod(const std::string& name);
std::vector<Method> AllMethods();
std::vector<std::string> MethodNames();
// The three DMPC methods; cacc is not one.
bool IsDmpc(Method method);

}  // namespace tandem::control

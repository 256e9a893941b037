#pragma once

#include <string>

namespace tandem {

// The shortest decimal text that reads back as exactly the same double
// (std::to_chars). Deterministic, lossless, and readable by pandas and json.
std::string FormatDouble(double value);

}  // namespace tandem

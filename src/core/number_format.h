#pragma once

#include <string>

namespace tandem {

// The shortest decimal text that reads back as exactly the same double
// (std::to_chars). Deterministic, lossless, and readable by pandas and json.
std::string FormatDouble(double value);

// For people: `decimals` digits after the point (5361.6 m, 0.9917), the
// same folding of -0 and the same words for NaN and infinities.
std::string FormatFixed(double value, int decimals);

}  // namespace tandem

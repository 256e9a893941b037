#include "core/number_format.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>

namespace tandem {
namespace {

TEST(FormatDouble, RoundTripsExactly) {
  for (double value : {0.1, 1.0 / 3.0, 107.49999999999999, -4.0, 1e-300, 12345678.9}) {
    const std::string text = FormatDouble(value);
    double back = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), back);
    EXPECT_EQ(back, value) << text;
  }
}

TEST(FormatDouble, ShortAndWithoutNegativeZero) {
  EXPECT_EQ(FormatDouble(0.3), "0.3");
  EXPECT_EQ(FormatDouble(25.0), "25");
  EXPECT_EQ(FormatDouble(-0.0), "0");
  EXPECT_EQ(FormatDouble(std::numeric_limits<double>::quiet_NaN()), "nan");
}

}  // namespace
}  // namespace tandem

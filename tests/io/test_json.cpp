// The JSON fracdem writes is always JSON: numbers read back as the same doubles, and a value that
// is not finite (which JSON cannot hold) is null.
#include "io/json.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>

namespace fracdem::io {
namespace {

TEST(Json, NumbersReadBackAndNonFiniteOnesAreNull) {
  for (const double v : {0.1, -2.5e-300, 1.0 / 3.0, 6.02214076e23, 0.0, -0.0, 5e-324})
    EXPECT_EQ(std::strtod(json_number(v).c_str(), nullptr), v) << json_number(v);
  EXPECT_EQ(json_number(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(json_number(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(json_number(-std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(json_number(1.23456789, 3), "1.23");
}

TEST(Json, StringsAreEscaped) {
  EXPECT_EQ(json_string("a \"b\" \\ c\nd\t"), "\"a \\\"b\\\" \\\\ c\\nd\\u0009\"");
  EXPECT_EQ(json_string("caf\xc3\xa9"), "\"caf\xc3\xa9\"");  // UTF-8 as it is
}

}  // namespace
}  // namespace fracdem::io

// The Mittag-Leffler function against closed forms and 20-digit references computed independently
// (mpmath, tests/fractional/data/gen_mittag_leffler.py).
#include "fractional/mittag_leffler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fracdem::fractional {
namespace {

// The accuracy promised in mittag_leffler.hpp: relative 1e-12, or absolute 1e-14 near zeros.
bool within_promise(double got, double want) { return std::abs(got - want) <= std::max(1e-12 * std::abs(want), 1e-14); }

TEST(MittagLeffler, ExponentialIsE11) {
  for (double x : {0.0, 1e-8, 0.3, 1.0, 2.5, 10.0, 40.0, 100.0}) {
    EXPECT_TRUE(within_promise(mittag_leffler(1.0, 1.0, -x), std::exp(-x))) << "x = " << x;
  }
}

TEST(MittagLeffler, CosineIsE21) {
  for (double x : {0.0, 0.1, 1.0, 1.5707963267948966, 3.0, 10.0, 31.0, 77.7, 100.0}) {
    EXPECT_TRUE(within_promise(mittag_leffler(2.0, 1.0, -x * x), std::cos(x))) << "x = " << x;
  }
}

TEST(MittagLeffler, SincIsE22) {
  for (double x : {0.05, 1.0, 3.14159, 10.0, 31.0, 77.7, 100.0}) {
    EXPECT_TRUE(within_promise(mittag_leffler(2.0, 2.0, -x * x), std::sin(x) / x)) << "x = " << x;
  }
}

TEST(MittagLeffler, ErfcIsEHalf1) {
  // exp(x^2) erfc(x); x chosen so that x^2 is exact
  for (double x : {0.0, 0.125, 0.5, 1.0, 2.0, 3.5, 5.0, 7.25, 10.0}) {
    const double want = std::exp(x * x) * std::erfc(x);
    EXPECT_NEAR(mittag_leffler(0.5, 1.0, -x), want, 4e-15 * want) << "x = " << x;
  }
}

TEST(MittagLeffler, MatchesHighPrecisionReferences) {
  std::ifstream in(std::string(FRACDEM_TEST_DATA) + "/fractional/data/mittag_leffler_reference.csv");
  ASSERT_TRUE(in) << "reference table missing";
  std::string line;
  std::getline(in, line);  // header
  int count = 0, failed = 0;
  double worst_rel = 0.0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<double> v;
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 4u);
    const double got = mittag_leffler(v[0], v[1], v[2]);
    ++count;
    if (std::abs(v[3]) > 1e-2) worst_rel = std::max(worst_rel, std::abs(got - v[3]) / std::abs(v[3]));
    if (!within_promise(got, v[3])) {
      ++failed;
      ADD_FAILURE() << "E_{" << v[0] << "," << v[1] << "}(" << v[2] << ") = " << got << ", want " << v[3] << " (rel "
                    << std::abs(got - v[3]) / std::abs(v[3]) << ")";
    }
  }
  EXPECT_GT(count, 1500);
  EXPECT_EQ(failed, 0);
  RecordProperty("worst_relative_error", std::to_string(worst_rel));
}

TEST(MittagLeffler, RejectsOutsideItsDomain) {
  EXPECT_THROW(mittag_leffler(0.0, 1.0, -1.0), std::domain_error);
  EXPECT_THROW(mittag_leffler(2.5, 1.0, -1.0), std::domain_error);
  EXPECT_THROW(mittag_leffler(1.0, 1.0, 1.0), std::domain_error);
  EXPECT_THROW(mittag_leffler(1.0, 1.0, std::nan("")), std::domain_error);
}

}  // namespace
}  // namespace fracdem::fractional

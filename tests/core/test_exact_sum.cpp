// The exact sum: the true total (against integer arithmetic), rounded once, whatever the order
// and grouping of the terms.
#include "core/exact_sum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace fracdem::core {
namespace {

__extension__ typedef __int128 Int128;  // (GCC's: the reference sums below are exact in it)

double sum_of(const std::vector<double>& terms) {
  ExactSum s;
  for (double x : terms) s.add(x);
  return s.value();
}

TEST(ExactSum, CancellationLeavesTheSmallTerm) {
  EXPECT_EQ(sum_of({1e100, 1.0, -1e100}), 1.0);
  EXPECT_EQ(sum_of({1.0, 1e-300, -1.0}), 1e-300);
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(sum_of({std::numeric_limits<double>::max(), tiny, -std::numeric_limits<double>::max()}), tiny);
  EXPECT_EQ(sum_of({}), 0.0);
  EXPECT_EQ(sum_of({-2.5}), -2.5);
  // the largest doubles add beyond the double range without overflowing the accumulator
  const double big = std::numeric_limits<double>::max();
  EXPECT_EQ(sum_of({big, big, -big}), big);
}

TEST(ExactSum, NonFiniteTermsMakeTheSum) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(sum_of({1.0, inf, 2.0}), inf);
  EXPECT_TRUE(std::isnan(sum_of({1.0, inf, -inf})));
  EXPECT_TRUE(std::isnan(sum_of({std::nan(""), 1.0})));
}

// terms that are multiples of 2^-60 below 2^60 in magnitude: their sum is exact in 128-bit
// integers, and GCC's conversion of one to a double rounds to nearest
TEST(ExactSum, IsTheTrueSumRoundedAndTheSameBitsInAnyOrder) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> exponent(-60, 50);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> terms(1 + trial * 37);
    Int128 exact = 0;
    for (double& x : terms) {
      x = std::ldexp(std::round(std::ldexp(unit(rng), 52)), exponent(rng) - 52);
      if (std::abs(x) < 0x1p-60) x = 0x1p-60;
      exact += static_cast<Int128>(std::ldexp(x, 60));
    }
    const double reference = std::ldexp(static_cast<double>(exact), -60);
    const double s = sum_of(terms);
    EXPECT_LE(std::abs(s - reference), std::abs(std::nextafter(reference, 2 * reference + 1) - reference))
        << "trial " << trial;
    // shuffled, and split into parts summed apart and then joined: the same bits
    for (int again = 0; again < 3; ++again) {
      std::shuffle(terms.begin(), terms.end(), rng);
      ExactSum a, b, c;
      for (std::size_t q = 0; q < terms.size(); ++q) (q % 3 == 0 ? a : q % 3 == 1 ? b : c).add(terms[q]);
      b += c;
      a += b;
      EXPECT_EQ(a.value(), s) << "trial " << trial;
      EXPECT_EQ(sum_of(terms), s);
    }
  }
}

// the words another process adds as integers: a sum rebuilt from its carried words is the same sum,
// and two sums' words added are their sum's
TEST(ExactSum, CarriedWordsHoldTheSum) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  ExactSum a, b, both;
  for (int q = 0; q < 5000; ++q) {
    const double x = std::ldexp(unit(rng), q % 90 - 45);
    (q % 2 ? a : b).add(x);
    both.add(x);
  }
  EXPECT_EQ(ExactSum::of_words(a.carried_words(), a.special()).value(), a.value());
  ExactSum::Words w = a.carried_words();
  const ExactSum::Words wb = b.carried_words();
  for (int k = 0; k < ExactSum::kWords; ++k) w[k] += wb[k];
  ExactSum joined = ExactSum::of_words(w, 0.0);
  EXPECT_EQ(joined.value(), both.value());
  joined.add(1e-3), both.add(1e-3);  // and it goes on adding
  EXPECT_EQ(joined.value(), both.value());
}

// where a plain double sum of the same terms depends on their order, the exact one does not
TEST(ExactSum, DiffersFromTheNaiveSumWhereThatDependsOnOrder) {
  const std::vector<double> terms{1.0, 1e-16, 1e-16, 1e-16, 1e-16};
  double forward = 0.0, backward = 0.0;
  for (double x : terms) forward += x;
  for (auto it = terms.rbegin(); it != terms.rend(); ++it) backward += *it;
  ASSERT_NE(forward, backward);
  EXPECT_EQ(sum_of(terms), backward);  // 1 + 4e-16, rounded once
}

}  // namespace
}  // namespace fracdem::core

// The neighbour list (linked cells) gives exactly the brute-force pair set, in both rows of each
// pair, sorted; a list with skin holds every touching pair until a particle has moved skin / 2;
// the space-filling order is a permutation that keeps cells together.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "neighbor/list.hpp"
#include "neighbor/order.hpp"

namespace fracdem::neighbor {
namespace {

struct Cloud {
  Box box;
  std::vector<Vec3> x;
  std::vector<double> radius;
};

// a random polydisperse configuration (overlaps allowed: this is geometry only)
Cloud random_cloud(std::mt19937_64& rng, int dim, std::array<bool, 3> periodic, int n) {
  Model m;
  m.dim = dim;
  m.domain.bounded = true;
  m.domain.periodic = periodic;
  std::uniform_real_distribution<double> radius(0.2, 1.0);
  const double len = std::pow(n, 1.0 / dim) * 2.0;
  for (int k = 0; k < dim; ++k) m.domain.lower[k] = -0.3 * len, m.domain.upper[k] = 0.7 * len;
  std::uniform_real_distribution<double> pos(-0.3 * len, 0.7 * len);
  Cloud c;
  c.box = Box::of(m);
  for (int i = 0; i < n; ++i) {
    c.radius.push_back(radius(rng));
    Vec3 p;
    for (int k = 0; k < dim; ++k) p[k] = pos(rng);
    c.x.push_back(p);
  }
  return c;
}

std::vector<std::pair<int, int>> brute_pairs(const Cloud& c, double reach) {
  std::vector<std::pair<int, int>> out;
  const int n = static_cast<int>(c.x.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const Vec3 d = c.box.separation(c.x[i], c.x[j]);
      const double r = c.radius[i] + c.radius[j] + reach;
      if (dot(d, d) < r * r) out.emplace_back(i, j);
    }
  return out;
}

// the pairs of the upper halves of the rows; checks each row's lower half mirrors them
std::vector<std::pair<int, int>> listed_pairs(const List& list) {
  std::vector<std::pair<int, int>> upper;
  std::set<std::pair<int, int>> lower;
  for (std::size_t i = 0; i < list.rows(); ++i) {
    EXPECT_TRUE(std::is_sorted(list.partner.begin() + list.row_begin(i), list.partner.begin() + list.row_end(i)));
    for (auto s = list.row_begin(i); s < list.row_end(i); ++s) {
      const int j = list.partner[s], ii = static_cast<int>(i);
      EXPECT_NE(j, ii);
      EXPECT_EQ(s < list.row_upper(i), j < ii);
      if (j > ii)
        upper.emplace_back(ii, j);
      else
        lower.emplace(j, ii);
    }
  }
  const std::set<std::pair<int, int>> mirrored(upper.begin(), upper.end());
  EXPECT_EQ(lower, mirrored);
  return upper;
}

TEST(Pairs, ListMatchesBruteForce) {
  std::mt19937_64 rng(11);
  int cases = 0;
  for (int dim = 1; dim <= 3; ++dim) {
    for (int mask = 0; mask < (1 << dim); ++mask) {
      std::array<bool, 3> periodic{(mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0};
      for (int n : {2, 17, 300, 1500}) {
        for (double reach : {0.0, 0.3}) {
          for (int threads : {1, 3}) {
            const Cloud c = random_cloud(rng, dim, periodic, n);
            List list;
            list.build(c.box, c.x, c.radius, reach, threads);
            const auto brute = brute_pairs(c, reach);
            EXPECT_EQ(listed_pairs(list), brute)
                << "dim " << dim << " periodic mask " << mask << " n " << n << " reach " << reach;
            EXPECT_FALSE(brute.empty() && n > 100);
            ++cases;
          }
        }
      }
    }
  }
  EXPECT_EQ(cases, 2 * 2 * 4 * (2 + 4 + 8));
}

TEST(Pairs, ListWithSkinHoldsEveryTouchingPairUntilItRebuilds) {
  std::mt19937_64 rng(12);
  for (int dim = 1; dim <= 3; ++dim) {
    Cloud c = random_cloud(rng, dim, {true, false, true}, 800);
    List list;
    const double skin = 0.4;
    list.build(c.box, c.x, c.radius, skin, 1);
    std::normal_distribution<double> jiggle(0.0, 0.02);
    for (int move = 0; move < 60; ++move) {
      for (auto& p : c.x)
        for (int k = 0; k < dim; ++k) p[k] += jiggle(rng);
      bool moved = false;
      for (std::size_t i = 0; i < c.x.size(); ++i) {
        const Vec3 d = c.box.separation(list.x_ref[i], c.x[i]);
        moved = moved || dot(d, d) > 0.25 * skin * skin;
      }
      if (moved) list.build(c.box, c.x, c.radius, skin, 1);
      for (const auto& [i, j] : brute_pairs(c, 0.0))
        EXPECT_GE(list.slot(i, j), 0) << "pair " << i << "-" << j << " missing after move " << move;
    }
    EXPECT_GT(list.builds, 1);   // the drift forced rebuilds
    EXPECT_LT(list.builds, 60);  // but not every move
  }
}

TEST(Pairs, MinimumImageAndWrap) {
  Model m;
  m.dim = 2;
  m.domain.bounded = true;
  m.domain.lower = {0, 0, 0};
  m.domain.upper = {10, 10, 0};
  m.domain.periodic = {true, false, false};
  const Vec3 d = separation(m, {0.5, 1, 0}, {9.5, 2, 0});
  EXPECT_DOUBLE_EQ(d.x, -1.0);
  EXPECT_DOUBLE_EQ(d.y, 1.0);
  EXPECT_DOUBLE_EQ(wrap(m, {-0.5, 12, 0}).x, 9.5);
  EXPECT_DOUBLE_EQ(wrap(m, {-0.5, 12, 0}).y, 12.0);  // not periodic: untouched
}

// The Morton order is a permutation, and particles in one cell end up next to each other.
TEST(Pairs, SpatialOrderIsAPermutationThatKeepsCellsTogether) {
  std::mt19937_64 rng(13);
  const Cloud c = random_cloud(rng, 3, {true, true, true}, 4000);
  Grid grid;
  std::vector<std::pair<std::uint64_t, std::int32_t>> keys;
  std::vector<std::int32_t> from;
  spatial_order(c.box, c.x, 2.0, grid, keys, from);
  std::vector<std::int32_t> sorted = from;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], static_cast<std::int32_t>(k));
  // each cell's particles form one contiguous run in the new order
  std::set<std::int32_t> done;
  std::int32_t current = -1;
  for (const auto i : from) {
    const std::int32_t cell = grid.cell_of(static_cast<std::size_t>(i));
    if (cell != current) {
      EXPECT_TRUE(done.insert(cell).second) << "cell " << cell << " split";
      current = cell;
    }
  }
  EXPECT_EQ(morton(1, 0, 0), 1u);
  EXPECT_EQ(morton(0, 1, 0), 2u);
  EXPECT_EQ(morton(0, 0, 1), 4u);
  EXPECT_EQ(morton(3, 3, 3), 63u);
}

}  // namespace
}  // namespace fracdem::neighbor

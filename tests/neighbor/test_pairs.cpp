// Linked cells and the Verlet list give exactly the brute-force pair set.
#include "neighbor/pairs.hpp"

#include <gtest/gtest.h>

#include <random>

namespace fracdem::neighbor {
namespace {

// a random polydisperse configuration (overlaps allowed: this is geometry only)
Model random_model(std::mt19937_64& rng, int dim, std::array<bool, 3> periodic, int n, std::vector<Vec3>& x) {
  Model m;
  m.dim = dim;
  m.domain.bounded = true;
  m.domain.periodic = periodic;
  std::uniform_real_distribution<double> radius(0.2, 1.0);
  const double len = std::pow(n, 1.0 / dim) * 2.0;
  for (int k = 0; k < dim; ++k) m.domain.lower[k] = -0.3 * len, m.domain.upper[k] = 0.7 * len;
  std::uniform_real_distribution<double> pos(-0.3 * len, 0.7 * len);
  x.clear();
  for (int i = 0; i < n; ++i) {
    m.radius.push_back(radius(rng));
    Vec3 p;
    for (int k = 0; k < dim; ++k) p[k] = pos(rng);
    x.push_back(p);
  }
  return m;
}

TEST(Pairs, CellsMatchBruteForce) {
  std::mt19937_64 rng(11);
  int cases = 0;
  for (int dim = 1; dim <= 3; ++dim) {
    for (int mask = 0; mask < (1 << dim); ++mask) {
      std::array<bool, 3> periodic{(mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0};
      for (int n : {2, 17, 300, 1500}) {
        for (double reach : {0.0, 0.3}) {
          std::vector<Vec3> x;
          const Model m = random_model(rng, dim, periodic, n, x);
          std::vector<Pair> cells, brute;
          cell_pairs(m, x, reach, cells);
          brute_pairs(m, x, reach, brute);
          EXPECT_EQ(cells, brute) << "dim " << dim << " periodic mask " << mask << " n " << n << " reach " << reach;
          EXPECT_FALSE(brute.empty() && n > 100);
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(cases, 2 * 4 * (2 + 4 + 8));
}

TEST(Pairs, VerletListHoldsEveryContactUntilItRebuilds) {
  std::mt19937_64 rng(12);
  for (int dim = 1; dim <= 3; ++dim) {
    std::vector<Vec3> x;
    const Model m = random_model(rng, dim, {true, false, true}, 800, x);
    VerletList list;
    const double skin = 0.4;
    EXPECT_TRUE(list.update(m, x, skin));
    std::normal_distribution<double> jiggle(0.0, 0.02);
    for (int move = 0; move < 60; ++move) {
      for (auto& p : x)
        for (int k = 0; k < dim; ++k) p[k] += jiggle(rng);
      list.update(m, x, skin);
      std::vector<Pair> touching;
      brute_pairs(m, x, 0.0, touching);
      const auto& listed = list.pairs();
      for (const auto& pr : touching)
        EXPECT_TRUE(std::binary_search(listed.begin(), listed.end(), pr,
                                       [](const Pair& a, const Pair& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; }))
            << "pair " << pr.i << "-" << pr.j << " missing after move " << move;
    }
    EXPECT_GT(list.builds(), 1);   // the drift forced rebuilds
    EXPECT_LT(list.builds(), 60);  // but not every move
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

}  // namespace
}  // namespace fracdem::neighbor

// The processes' bricks: the least surface over every factorisation (against brute force), the
// counts given, and one owner for every position (within its brick, through periodic wraps).
#include "domain/bricks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fracdem::domain {
namespace {

Model box_model(int dim, Vec3 len, std::array<bool, 3> periodic) {
  Model m;
  m.dim = dim;
  m.domain.bounded = true;
  m.domain.lower = {-1.0, 0.5, 2.0};
  m.domain.upper = m.domain.lower + len;
  m.domain.periodic = periodic;
  return m;
}

double surface(int dim, const Vec3& len, const std::array<int, 3>& c) {
  const double lx = len[0] / c[0], ly = len[1] / c[1], lz = len[2] / c[2];
  return dim == 1 ? 0.0 : dim == 2 ? lx + ly : lx * ly + ly * lz + lx * lz;
}

TEST(Bricks, TheLeastSurfaceOfEveryFactorisation) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> side(0.1, 5.0);
  for (int dim = 1; dim <= 3; ++dim)
    for (int n = 1; n <= 24; ++n)
      for (int trial = 0; trial < 5; ++trial) {
        const Vec3 len{side(rng), side(rng), side(rng)};
        std::string why;
        const auto b = bricks_for(box_model(dim, len, {}), {}, n, std::nullopt, why);
        ASSERT_TRUE(b);
        EXPECT_EQ(b->size(), n);
        for (int a = dim; a < 3; ++a) EXPECT_EQ(b->counts[a], 1);
        double best = INFINITY;  // brute force over every triple
        for (int px = 1; px <= n; ++px)
          for (int py = 1; py <= (dim > 1 ? n : 1); ++py)
            for (int pz = 1; pz <= (dim > 2 ? n : 1); ++pz)
              if (px * py * pz == n) best = std::min(best, surface(dim, len, {px, py, pz}));
        EXPECT_LE(surface(dim, len, b->counts), best * (1 + 1e-12)) << dim << "-D, " << n << " processes";
      }
  std::string why;
  EXPECT_EQ(bricks_for(box_model(3, {1, 1, 1}, {}), {}, 8, std::nullopt, why)->counts, (std::array<int, 3>{2, 2, 2}));
  EXPECT_EQ(bricks_for(box_model(3, {4, 1, 1}, {}), {}, 4, std::nullopt, why)->counts, (std::array<int, 3>{4, 1, 1}));
  EXPECT_EQ(bricks_for(box_model(2, {1, 3, 1}, {}), {}, 7, std::nullopt, why)->counts, (std::array<int, 3>{1, 7, 1}));
}

TEST(Bricks, CountsGivenAreTakenOrRefused) {
  std::string why;
  const Model m = box_model(2, {1, 1, 1}, {});
  EXPECT_EQ(bricks_for(m, {}, 4, std::array<int, 3>{4, 1, 1}, why)->counts, (std::array<int, 3>{4, 1, 1}));
  EXPECT_FALSE(bricks_for(m, {}, 4, std::array<int, 3>{3, 1, 1}, why));
  EXPECT_EQ(why, "the decomposition 3 x 1 x 1 is 3 bricks, for 4 processes");
  EXPECT_FALSE(bricks_for(m, {}, 4, std::array<int, 3>{2, 1, 2}, why));
  EXPECT_EQ(why, "the decomposition cuts axis z of a 2-D model");
}

TEST(Bricks, EveryPositionHasOneOwnerWithinItsBrick) {
  std::mt19937 rng(5);
  for (const bool periodic : {false, true}) {
    const Model m = box_model(3, {2.0, 1.0, 1.5}, {periodic, periodic, false});
    std::string why;
    const Bricks b = *bricks_for(m, {}, 12, std::nullopt, why);
    std::uniform_real_distribution<double> u(-0.5, 1.5);  // beyond the box too
    for (int q = 0; q < 2000; ++q) {
      const Vec3 x = m.domain.lower + Vec3{u(rng) * 2.0, u(rng) * 1.0, u(rng) * 1.5};
      const int r = b.rank_of(x);
      ASSERT_GE(r, 0);
      ASSERT_LT(r, b.size());
      for (int a = 0; a < 3; ++a) {
        double y = x[a];
        if (b.periodic[a]) y -= std::floor((y - b.lower[a]) / (b.upper[a] - b.lower[a])) * (b.upper[a] - b.lower[a]);
        EXPECT_LE(b.from(r, a), y) << "axis " << a;
        EXPECT_GT(b.to(r, a), y) << "axis " << a;
      }
      if (periodic) {
        EXPECT_EQ(b.rank_of(x + Vec3{2.0, -1.0, 0.0}), r);  // a period away: the same owner
      }
    }
  }
}

TEST(Bricks, ABoundedAxisNotPeriodicIsCutAcrossThePositions) {
  // a bed at the bottom of a tall box: the cut is through the bed, not through the box's middle
  const Model m = box_model(3, {1.0, 1.0, 4.0}, {true, true, false});
  const std::vector<Vec3> x{{-0.9, 0.6, 2.0}, {-0.1, 1.4, 2.5}, {-0.5, 1.0, 2.2}};
  std::string why;
  const Bricks b = *bricks_for(m, x, 2, std::nullopt, why);
  EXPECT_EQ(b.counts[2], 1);  // (the bed is thinner in z than across: cut across)
  const Bricks tall = *bricks_for(m, x, 2, std::array<int, 3>{1, 1, 2}, why);
  EXPECT_EQ(tall.rank_of({-0.5, 1.0, 2.2}), 0);  // (the cut at 2.25)
  EXPECT_EQ(tall.rank_of({-0.5, 1.0, 2.3}), 1);
  EXPECT_EQ(tall.from(0, 2), -INFINITY);
  EXPECT_EQ(tall.to(1, 2), INFINITY);
}

TEST(Bricks, AnUnboundedAxisIsCutAcrossThePositions) {
  Model m;
  m.dim = 3;
  const std::vector<Vec3> x{{0, 0, 0}, {10, 1, 1}, {3, 0.5, 0.2}};
  std::string why;
  const Bricks b = *bricks_for(m, x, 5, std::nullopt, why);
  EXPECT_EQ(b.counts, (std::array<int, 3>{5, 1, 1}));  // the long axis
  EXPECT_EQ(b.rank_of({-100, 0, 0}), 0);
  EXPECT_EQ(b.rank_of({100, 0, 0}), 4);
  EXPECT_EQ(b.rank_of({4.5, 0, 0}), 2);
  EXPECT_EQ(b.from(0, 0), -INFINITY);
  EXPECT_EQ(b.to(4, 0), INFINITY);
}

}  // namespace
}  // namespace fracdem::domain

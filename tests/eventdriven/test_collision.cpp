// Hard-sphere geometry and collision rules (src/eventdriven/collision.hpp) against hand solutions.
#include <gtest/gtest.h>

#include <cmath>

#include "eventdriven/collision.hpp"

namespace fracdem::eventdriven {
namespace {

TEST(PairTime, HeadOnIsTheGapOverTheClosingSpeed) {
  // centres 10 mm apart, radii 1 and 2 mm, closing at 1.5 m/s: a 7 mm gap closes in 7/1.5 ms
  EXPECT_NEAR(pair_time({0.01, 0, 0}, {-1.5, 0, 0}, 0.003), 0.007 / 1.5, 1e-17);
}

TEST(PairTime, ObliqueMeetsWhereTheCentresAreSigmaApart) {
  // impact parameter 2 mm, sigma 3 mm: they touch when the x gap is sqrt(9 - 4) mm
  const double t = pair_time({0.01, 0.002, 0}, {-1.0, 0, 0}, 0.003);
  EXPECT_NEAR(t, 0.01 - std::sqrt(5e-6), 1e-17);
  EXPECT_EQ(pair_time({0.01, 0.0031, 0}, {-1.0, 0, 0}, 0.003), kNever);  // passes by
  EXPECT_EQ(pair_time({0.01, 0, 0}, {1.0, 0, 0}, 0.003), kNever);        // receding
  EXPECT_EQ(pair_time({0.003, 0, 0}, {-1.0, 0, 0}, 0.003), 0.0);         // touching, approaching: now
  EXPECT_EQ(pair_time({0.003, 0, 0}, {0.0, 1.0, 0}, 0.003), kNever);     // touching, sliding past
}

TEST(WallTime, FreeFlightAndParabolas) {
  EXPECT_NEAR(wall_time(0.02, -4.0, 0.0), 0.005, 1e-18);
  EXPECT_EQ(wall_time(0.02, 4.0, 0.0), kNever);
  const double g = 9.81;
  EXPECT_NEAR(wall_time(0.05, 0.0, -g), std::sqrt(2 * 0.05 / g), 1e-15);  // dropped from rest
  EXPECT_NEAR(wall_time(0.0, 1.0, -g), 2.0 / g, 1e-15);                   // thrown up from the wall
  // thrown up from 5 cm at 1 m/s: 0.05 + t - g t^2 / 2 = 0
  EXPECT_NEAR(wall_time(0.05, 1.0, -g), (1.0 + std::sqrt(1.0 + 2 * g * 0.05)) / g, 1e-15);
  // towards the wall at 1 m/s, pushed back at 100 m/s^2: turns 5 mm short of it
  EXPECT_EQ(wall_time(0.01, -1.0, 100.0), kNever);
  EXPECT_NEAR(wall_time(0.004, -1.0, 100.0), (1.0 - std::sqrt(1.0 - 0.8)) / 100.0, 1e-15);
  EXPECT_EQ(wall_time(0.0, -1.0, -g), 0.0);  // touching, approaching: now
}

TEST(Collide, KeepsMomentumAndReversesTheNormalVelocityTimesE) {
  Vec3 vi{1.0, 0.3, -0.2}, vj{-0.5, 0.1, 0.4};
  const double mi = 1e-5, mj = 3e-5, e = 0.8;
  const Vec3 n = Vec3{0.6, 0.8, 0.0};
  const Vec3 p0 = vi * mi + vj * mj;
  const double k0 = 0.5 * mi * dot(vi, vi) + 0.5 * mj * dot(vj, vj);
  const Vec3 u0 = vj - vi;
  const double lost = collide(vi, vj, mi, mj, n, e);
  const Vec3 p1 = vi * mi + vj * mj, u1 = vj - vi;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(p1[k], p0[k], 1e-20);
  EXPECT_NEAR(dot(u1, n), -e * dot(u0, n), 1e-15);
  const Vec3 t0 = u0 - n * dot(u0, n), t1 = u1 - n * dot(u1, n);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(t1[k], t0[k], 1e-15);  // no friction
  const double k1 = 0.5 * mi * dot(vi, vi) + 0.5 * mj * dot(vj, vj);
  EXPECT_NEAR(lost, k0 - k1, 1e-20);
  EXPECT_GT(lost, 0.0);
  // receding pairs are left alone
  Vec3 a{0, 0, 0}, b{1, 0, 0};
  EXPECT_EQ(collide(a, b, 1, 1, {1, 0, 0}, 0.5), 0.0);
  EXPECT_EQ(b.x, 1.0);
}

TEST(Collide, WallReflectsTheNormalPartTimesE) {
  Vec3 v{0.3, -2.0, 0.0};
  const double lost = collide_wall(v, 2e-5, {0, 1, 0}, 0.5);
  EXPECT_DOUBLE_EQ(v.x, 0.3);
  EXPECT_DOUBLE_EQ(v.y, 1.0);
  EXPECT_NEAR(lost, 0.5 * 2e-5 * (1 - 0.25) * 4.0, 1e-20);
}

}  // namespace
}  // namespace fracdem::eventdriven

// The wall kinds' nearest points against brute force (the surface sampled densely), and a sphere
// resting on a plate's face, edge and corner against the plane's exact rest overlap.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>

#include "fracdem/simulation.hpp"
#include "walls/motion.hpp"
#include "walls/shape.hpp"

namespace fracdem {
namespace {

constexpr double kPi = std::numbers::pi;

Wall compiled_wall(const WallSpec& ws) {
  Spec s;
  s.dimension = 3;
  s.step = 1e-6;
  s.contact.kind = laws::Kind::SpringDashpot;
  s.contact.contact_time = 1e-4, s.contact.restitution = 0.9;
  s.walls.push_back(ws);
  s.particles.push_back({1e-3, 1e-5, "grain", {5.0, 5.0, 5.0}, {}, {}, std::nullopt});
  const Compiled c = compile(s);
  EXPECT_TRUE(c.ok()) << (c.problems.empty() ? "" : c.problems[0].where + ": " + c.problems[0].what);
  return c.model.walls.at(0);
}

// the distance from x to the surface sampled at `points` (a fine grid of it)
double brute_distance(const std::vector<Vec3>& points, const Vec3& x) {
  double best = INFINITY;
  for (const auto& p : points) best = std::min(best, norm(x - p));
  return best;
}

// random points around the surface; the nearest point's gap (unsigned) agrees with the sampled
// distance to within the sampling's resolution h, and the normal points from the surface to x
void check_against_samples(const Wall& w, const std::vector<Vec3>& points, double h, const Vec3& lo, const Vec3& hi,
                           const std::function<bool(const Vec3&)>& one_sided_behind) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  for (int q = 0; q < 400; ++q) {
    const Vec3 x{lo.x + (hi.x - lo.x) * u(rng), lo.y + (hi.y - lo.y) * u(rng), lo.z + (hi.z - lo.z) * u(rng)};
    const walls::Surface s = walls::nearest(w, x);
    if (one_sided_behind && one_sided_behind(x)) {
      EXPECT_LT(s.gap, 1e-12) << "behind a one-sided surface the gap is negative";
      continue;
    }
    const double d = brute_distance(points, x);
    worst = std::max(worst, std::abs(std::abs(s.gap) - d));
    // the nearest point x - gap n is on the sampled surface
    EXPECT_LT(brute_distance(points, x - s.normal * s.gap), h) << x.x << " " << x.y << " " << x.z;
    EXPECT_NEAR(norm(s.normal), 1.0, 1e-12);
  }
  std::printf("largest |gap - sampled distance| = %.2e (sampling h = %.1e)\n", worst, h);
  EXPECT_LT(worst, h);
}

TEST(WallShapes, RectangleFaceEdgesCornersMatchBruteForce) {
  WallSpec ws;
  ws.kind = WallKind::Rectangle;
  ws.point = {0.1, 0.2, 0.3};
  ws.normal = {0.0, 0.6, 0.8};
  ws.u = {1.0, 0.0, 0.0};
  ws.size[0] = 0.4, ws.size[1] = 0.2;
  const Wall w = compiled_wall(ws);
  std::vector<Vec3> pts;
  const int n = 400;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n / 2; ++b)
      pts.push_back(w.point + w.u * (-0.2 + 0.4 * a / n) + w.v * (-0.1 + 0.2 * b / (n / 2)));
  check_against_samples(w, pts, 1.5e-3, {-0.3, -0.1, 0.0}, {0.5, 0.5, 0.6}, nullptr);
}

TEST(WallShapes, DiscMatchesBruteForce) {
  WallSpec ws;
  ws.kind = WallKind::Disc;
  ws.point = {0.0, 0.0, 0.1};
  ws.normal = {1.0, 1.0, 1.0};
  ws.radius = 0.2;
  const Wall w = compiled_wall(ws);
  const Vec3 a = walls::normal_to(w.normal), b = cross(w.normal, a);
  std::vector<Vec3> pts;
  for (int i = 0; i <= 200; ++i)
    for (int j = 0; j < 720; ++j) {
      const double r = 0.2 * i / 200, t = 2 * kPi * j / 720;
      pts.push_back(w.point + a * (r * std::cos(t)) + b * (r * std::sin(t)));
    }
  check_against_samples(w, pts, 2e-3, {-0.4, -0.4, -0.3}, {0.4, 0.4, 0.5}, nullptr);
}

// an annulus (a silo's floor with its outlet): its rims, outer and inner, from both sides
TEST(WallShapes, AnnulusMatchesBruteForce) {
  WallSpec ws;
  ws.kind = WallKind::Disc;
  ws.point = {0.0, 0.0, 0.0};
  ws.normal = {0.0, 0.0, 1.0};
  ws.radius = 0.2, ws.inner_radius = 0.05;
  const Wall w = compiled_wall(ws);
  std::vector<Vec3> pts;
  for (int i = 0; i <= 150; ++i)
    for (int j = 0; j < 720; ++j) {
      const double r = 0.05 + 0.15 * i / 150, t = 2 * kPi * j / 720;
      pts.push_back({r * std::cos(t), r * std::sin(t), 0.0});
    }
  check_against_samples(w, pts, 2e-3, {-0.3, -0.3, -0.2}, {0.3, 0.3, 0.2}, nullptr);
  const walls::Surface s = walls::nearest(w, {0.01, 0.0, 0.03});  // over the hole: the inner rim
  EXPECT_NEAR(s.gap, std::hypot(0.04, 0.03), 1e-15);
}

// a finite cylinder, inner side: the points outside it and within its length are behind it
TEST(WallShapes, FiniteCylinderMatchesBruteForceOnItsSide) {
  for (WallSide side : {WallSide::Inner, WallSide::Outer}) {
    WallSpec ws;
    ws.kind = WallKind::Cylinder;
    ws.point = {0.0, 0.0, 0.0};
    ws.axis = {0.0, 0.0, 1.0};
    ws.radius = 0.1;
    ws.length = 0.2;
    ws.side = side;
    const Wall w = compiled_wall(ws);
    std::vector<Vec3> pts;
    for (int i = 0; i <= 400; ++i)
      for (int j = 0; j < 720; ++j) {
        const double t = 2 * kPi * j / 720;
        pts.push_back({0.1 * std::cos(t), 0.1 * std::sin(t), 0.2 * i / 400});
      }
    const auto behind = [&](const Vec3& x) {
      const double rho = std::hypot(x.x, x.y);
      return x.z > 0.0 && x.z < 0.2 && (side == WallSide::Inner ? rho > 0.1 : rho < 0.1);
    };
    check_against_samples(w, pts, 1.5e-3, {-0.2, -0.2, -0.1}, {0.2, 0.2, 0.3}, behind);
    // on its side along the length, the gap is the distance to the surface, exactly
    const walls::Surface s = walls::nearest(w, {0.03, 0.04, 0.1});
    EXPECT_NEAR(s.gap, side == WallSide::Inner ? 0.05 : -0.05, 1e-15);
  }
}

TEST(WallShapes, ConeMatchesBruteForceOnItsSide) {
  WallSpec ws;
  ws.kind = WallKind::Cone;
  ws.point = {0.0, 0.0, -0.05};
  ws.axis = {0.0, 0.0, 1.0};
  ws.half_angle = 0.5;
  ws.from = 0.05, ws.to = 0.25;
  ws.side = WallSide::Inner;
  const Wall w = compiled_wall(ws);
  std::vector<Vec3> pts;
  for (int i = 0; i <= 400; ++i)
    for (int j = 0; j < 720; ++j) {
      const double s = 0.05 + 0.2 * i / 400, r = s * std::tan(0.5), t = 2 * kPi * j / 720;
      pts.push_back({r * std::cos(t), r * std::sin(t), -0.05 + s});
    }
  // behind: outside the cone's surface, where the nearest point is inside the segment (the normal region)
  const auto behind = [&](const Vec3& x) {
    const double s = x.z + 0.05, rho = std::hypot(x.x, x.y);
    const double along = s * std::cos(0.5) + rho * std::sin(0.5);  // along the generatrix
    return rho * std::cos(0.5) - s * std::sin(0.5) > 0.0 && along > 0.05 / std::cos(0.5) &&
           along < 0.25 / std::cos(0.5);
  };
  check_against_samples(w, pts, 2e-3, {-0.2, -0.2, -0.1}, {0.2, 0.2, 0.3}, behind);
}

// A sphere on a linear spring resting on a rectangle: on its face, over an edge and over a
// corner (its centre straight above them) it rests at the plane's overlap m g / k, pushed along
// the line from the edge or corner to its centre.
TEST(WallShapes, SphereRestsOnFaceEdgeAndCornerAtThePlanesOverlap) {
  const double m = 1e-5, R = 1e-3, tc = 1e-4, e = 0.3, g = 9.81;
  const double le = std::log(e), k = m * (kPi * kPi + le * le) / (tc * tc);
  const Vec3 corners[] = {{0.0, 0.0, 0.0}, {0.01, 0.0, 0.0}, {0.01, 0.005, 0.0}};  // face, edge, corner
  const char* names[] = {"face", "edge", "corner"};
  for (int c = 0; c < 3; ++c) {
    Spec s;
    s.dimension = 3;
    s.step = 2e-6;
    s.gravity = {0, 0, -g};
    s.contact.kind = laws::Kind::SpringDashpot;
    s.contact.contact_time = tc, s.contact.restitution = e;
    WallSpec ws;
    ws.name = "plate";
    ws.kind = WallKind::Rectangle;
    ws.normal = {0, 0, 1};
    ws.u = {1, 0, 0};
    ws.size[0] = 0.02, ws.size[1] = 0.01;
    s.walls.push_back(ws);
    s.particles.push_back({R, m, "grain", corners[c] + Vec3{0, 0, R}, {}, {}, std::nullopt});
    Compiled cc = compile(s);
    ASSERT_TRUE(cc.ok());
    while (cc.state.time < 0.02) step(cc.model, cc.state);
    const double overlap = R - cc.state.position(0).z;
    std::printf("%s: rest overlap %.6e, m g / k %.6e\n", names[c], overlap, m * g / k);
    EXPECT_NEAR(overlap, m * g / k, 1e-9 * m * g / k);
    EXPECT_NEAR(cc.state.position(0).x, corners[c].x, 1e-15);
    const auto loads = wall_loads(cc.model, cc.state);
    EXPECT_NEAR(loads[0].force.z, -m * g, 1e-9 * m * g);  // the weight, on the plate
  }
}

}  // namespace
}  // namespace fracdem

// Mesh walls against the analytic walls and exact answers: a flat mesh of many triangles is the
// plane to round-off (one contact across every seam, friction and spin included); a sphere on a
// convex edge has one contact, along the line from the edge; a sphere in a concave groove rests on
// both faces with the forces statics gives; a mesh with a bad triangle is refused with its place.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "fracdem/simulation.hpp"

namespace fracdem {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kR = 1e-3, kM = 1e-5, kTc = 1e-4, kE = 0.5;

double stiffness() {
  const double le = std::log(kE);
  return kM * (kPi * kPi + le * le) / (kTc * kTc);
}

// the square [-h, h]^2 of the plane z = 0 in n x n cells, each split along one of its diagonals
// (alternating), normals up
std::vector<std::array<Vec3, 3>> flat(double h, int n) {
  std::vector<std::array<Vec3, 3>> t;
  const auto at = [&](int i, int j) { return Vec3{-h + 2 * h * i / n, -h + 2 * h * j / n, 0.0}; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if ((i + j) % 2)
        t.push_back({a, b, c}), t.push_back({a, c, d});
      else
        t.push_back({a, b, d}), t.push_back({b, c, d});
    }
  return t;
}

Spec base(double dt) {
  Spec s;
  s.dimension = 3;
  s.step = dt;
  s.gravity = {0, 0, -9.81};
  s.contact.kind = laws::Kind::SpringDashpot;
  s.contact.contact_time = kTc, s.contact.restitution = kE;
  return s;
}

WallSpec mesh_wall(std::vector<std::array<Vec3, 3>> triangles) {
  WallSpec w;
  w.name = "mesh";
  w.kind = WallKind::Mesh;
  w.triangles = std::move(triangles);
  return w;
}

TEST(MeshWalls, AFlatMeshIsThePlaneToRoundOff) {
  for (bool friction : {false, true}) {
    std::vector<Vec3> x[2], w[2];
    std::int64_t begun[2];
    for (int k = 0; k < 2; ++k) {
      Spec s = base(2e-6);
      if (friction) s.contact.friction = 0.3, s.contact.rolling_friction = 0.02;
      if (k == 0) {
        s.walls.push_back({"floor", Vec3{}, {0, 0, 1}, std::nullopt});
      } else {
        s.walls.push_back(mesh_wall(flat(0.05, 40)));  // cells of 2.5 mm: the sphere crosses many seams
      }
      ParticleSpec p;
      p.radius = kR, p.mass = kM;
      p.position = {-0.013, 0.0021, kR + 2e-4};
      p.velocity = {0.4, 0.13, -0.3};
      s.particles.push_back(p);
      Compiled c = compile(s);
      ASSERT_TRUE(c.ok()) << c.problems[0].where << ": " << c.problems[0].what;
      if (k == 1) {
        EXPECT_EQ(c.model.walls.size(), 1u);  // one facet
      }
      for (int n = 0; n < 30000; ++n) {
        step(c.model, c.state);
        if (n % 1000 == 0) {
          x[k].push_back(c.state.particles.x[0]);
          if (friction) w[k].push_back(c.state.particles.w[0]);
        }
      }
      begun[k] = c.state.contacts_begun;
    }
    double worst = 0.0;
    for (std::size_t q = 0; q < x[0].size(); ++q) worst = std::max(worst, norm(x[0][q] - x[1][q]));
    std::printf("%s: the mesh's path is the plane's to %.2e m over %zu samples; contacts begun %lld and %lld\n",
                friction ? "friction" : "frictionless", worst, x[0].size(), static_cast<long long>(begun[0]),
                static_cast<long long>(begun[1]));
    EXPECT_LT(worst, 1e-12);
    EXPECT_EQ(begun[0], begun[1]);
    if (friction) {
      EXPECT_NEAR(norm(w[0].back() - w[1].back()), 0.0, 1e-6 * norm(w[0].back()));
    }
  }
}

// a mesh moves as any wall: a flat mesh turning about the vertical axis and rising at a constant
// velocity launches a particle, with friction, as the plane moving the same way does
TEST(MeshWalls, AMovingFlatMeshIsTheMovingPlane) {
  Vec3 x[2], v[2], w[2];
  for (int k = 0; k < 2; ++k) {
    Spec s = base(1e-6);
    s.contact.friction = 0.4;
    WallSpec wall = k == 0 ? WallSpec{"floor", Vec3{}, {0, 0, 1}, std::nullopt} : mesh_wall(flat(0.02, 16));
    wall.velocity = VelocitySpec{{}, {{0.0, 0.0, 0.2}}};
    wall.rotation = RotationSpec{{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, 1.0}, 30.0};
    s.walls.push_back(wall);
    ParticleSpec p;
    p.radius = kR, p.mass = kM;
    p.position = {0.004, 0.001, kR + 1.37e-5};
    s.particles.push_back(p);
    Compiled c = compile(s);
    ASSERT_TRUE(c.ok()) << c.problems[0].where << ": " << c.problems[0].what;
    while (c.state.time < 1e-3) step(c.model, c.state);
    x[k] = c.state.particles.x[0], v[k] = c.state.particles.v[0], w[k] = c.state.particles.w[0];
  }
  std::printf("moving mesh: position %.2e m, velocity %.2e m/s, spin %.2e rad/s from the plane's\n", norm(x[0] - x[1]),
              norm(v[0] - v[1]), norm(w[0] - w[1]));
  EXPECT_LT(norm(x[0] - x[1]), 1e-14);
  EXPECT_LT(norm(v[0] - v[1]), 1e-10);
  EXPECT_GT(norm(Vec3{v[0].x, v[0].y, 0.0}), 1e-3);  // the turning floor dragged it sideways
}

// an L-shaped step: the top face z = 0 over x < 0 and the side face x = 0 under z < 0, a convex
// edge along y. A sphere over the edge, its centre on the bisector, is pushed along it.
std::vector<std::array<Vec3, 3>> step_mesh() {
  const double h = 0.01;
  const Vec3 a{-h, -h, 0}, b{0, -h, 0}, c{0, h, 0}, d{-h, h, 0}, e{0, -h, -h}, f{0, h, -h};
  return {{a, b, c}, {a, c, d}, {b, e, f}, {b, f, c}};
}

TEST(MeshWalls, AConvexEdgeIsOneContactAlongTheLineFromIt) {
  Spec s = base(1e-6);
  s.gravity = {};
  s.walls.push_back(mesh_wall(step_mesh()));
  const double d = 0.99 * kR;  // its centre this far from the edge, along the bisector
  ParticleSpec p;
  p.radius = kR, p.mass = kM;
  p.position = Vec3{1.0, 0.0, 1.0} * (d / std::sqrt(2.0));
  s.particles.push_back(p);
  s.event_tolerance = 1e-12;
  Compiled c = compile(s);
  // a start inside the wall is refused: place it touching, then give it the overlap
  ASSERT_FALSE(c.ok());
  s.particles[0].position = Vec3{1.0, 0.0, 1.0} * (kR / std::sqrt(2.0));
  s.particles[0].velocity = Vec3{-1.0, 0.0, -1.0} * (0.01 / std::sqrt(2.0));
  c = compile(s);
  ASSERT_TRUE(c.ok()) << c.problems[0].where << ": " << c.problems[0].what;
  EXPECT_EQ(c.model.walls.size(), 2u);  // two facets
  std::int64_t most = 0;
  double deepest = 0.0;
  while (c.state.time < 3e-4) {
    step(c.model, c.state);
    std::int64_t touching = 0;
    for (const auto& f : contact_forces(c.model, c.state)) {
      ++touching;
      // along the line from the edge (the y axis) to the centre
      const Vec3 x = c.state.particles.x[0], r{x.x, 0.0, x.z};
      EXPECT_NEAR(norm(f.point - Vec3{0.0, x.y, 0.0}), 0.0, 1e-15);
      deepest = std::max(deepest, kR - norm(r));
    }
    most = std::max(most, touching);
  }
  std::printf("convex edge: at most %lld contact at a time, deepest %.3e m, %lld begun\n", static_cast<long long>(most),
              deepest, static_cast<long long>(c.state.contacts_begun));
  EXPECT_EQ(most, 1);
  EXPECT_EQ(c.state.contacts_begun, 1);
  // the rebound is straight back along the bisector, at e times the speed
  const Vec3 v = c.state.particles.v[0];
  EXPECT_NEAR(v.x, v.z, 1e-12);
  EXPECT_NEAR(norm(v), kE * 0.01, 1e-3 * kE * 0.01);
}

// a groove: two faces at 90 degrees meeting along y (concave), a sphere resting in it under
// gravity: each face pushes with m g / sqrt 2, so each overlap is m g / (sqrt 2 k)
TEST(MeshWalls, ASphereInAConcaveGrooveRestsOnBothFaces) {
  const double h = 0.01;
  const Vec3 a{-h, -h, h}, b{0, -h, 0}, c{0, h, 0}, d{-h, h, h}, e{h, -h, h}, f{h, h, h};
  Spec s = base(1e-6);
  s.walls.push_back(mesh_wall({{a, b, c}, {a, c, d}, {b, e, f}, {b, f, c}}));
  ParticleSpec p;
  p.radius = kR, p.mass = kM;
  p.position = {0.0, 0.0, kR * std::sqrt(2.0)};  // touching both faces
  s.particles.push_back(p);
  Compiled cc = compile(s);
  ASSERT_TRUE(cc.ok()) << cc.problems[0].where << ": " << cc.problems[0].what;
  while (cc.state.time < 0.02) step(cc.model, cc.state);
  const auto forces = contact_forces(cc.model, cc.state);
  ASSERT_EQ(forces.size(), 2u);
  for (const auto& fc : forces) {
    std::printf("groove face: P = %.9e N (statics %.9e)\n", fc.normal, kM * 9.81 / std::sqrt(2.0));
    EXPECT_NEAR(fc.normal, kM * 9.81 / std::sqrt(2.0), 1e-9 * kM * 9.81);
  }
  EXPECT_NEAR(cc.state.particles.x[0].z, std::sqrt(2.0) * (kR - kM * 9.81 / (std::sqrt(2.0) * stiffness())), 1e-15);
}

TEST(MeshWalls, BadMeshesAreRefusedAtTheirTriangle) {
  const auto problems = [](std::vector<std::array<Vec3, 3>> t, bool closed = false) {
    Spec s = base(1e-6);
    WallSpec w = mesh_wall(std::move(t));
    w.closed = closed;
    s.walls.push_back(w);
    s.particles.push_back({kR, kM, "grain", {0, 0, 0.5}, {}, {}, std::nullopt});
    const Compiled c = compile(s);
    std::string all;
    for (const auto& p : c.problems) all += p.where + ": " + p.what + "\n";
    return all;
  };
  auto t = flat(0.01, 2);
  EXPECT_EQ(problems(t), "");
  auto degenerate = t;
  degenerate[3][2] = degenerate[3][1];
  EXPECT_NE(problems(degenerate).find("walls[0].mesh: triangle 3 (the mesh) is degenerate"), std::string::npos)
      << problems(degenerate);
  auto flipped = t;
  std::swap(flipped[5][1], flipped[5][2]);
  EXPECT_NE(problems(flipped).find("is oriented against triangle"), std::string::npos) << problems(flipped);
  auto cracked = t;
  cracked.back()[0].z += 1e-9;  // a vertex off by a nanometre: not joined
  EXPECT_NE(problems(cracked).find("a gap or crack"), std::string::npos) << problems(cracked);
  auto fan = t;
  fan.push_back({t[0][1], t[0][2], Vec3{0, 0, 0.01}});  // a third triangle on an inner edge
  EXPECT_NE(problems(fan).find("other triangles"), std::string::npos) << problems(fan);
  EXPECT_NE(problems(t, true).find("has an open edge"), std::string::npos);
}

}  // namespace
}  // namespace fracdem

// Lees-Edwards images (docs/model.md, "Lees-Edwards shear"): the separation is the nearest of all
// the sliding images, found by brute force over them; the relative velocity is that image's; a
// particle wrapped through a gradient face keeps every separation and relative velocity; the
// neighbour list finds exactly the brute-force pairs at any offset, with particles a little beyond
// the faces; and a list with skin holds every touching pair while the images slide, until the
// criterion (skin less the slide) rebuilds it.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "neighbor/list.hpp"

namespace fracdem::neighbor {
namespace {

Model sheared(int dim, double rate, int flow = 0, int gradient = 1) {
  Model m;
  m.dim = dim;
  m.domain.bounded = true;
  m.domain.lower = {-1.0, 0.5, -2.0};
  m.domain.upper = {7.0, 6.5, 4.0};  // 8 along x, 6 along y, 6 along z
  m.domain.periodic = {true, true, dim == 3};
  m.domain.shear = {.flow = flow, .gradient = gradient, .rate = rate};
  return m;
}

// the image of b nearest a, over every image (gradient shifts -2..2, flow and third axis -3..3),
// and its velocity less a's
std::pair<Vec3, Vec3> nearest_image(const Box& box, const Vec3& xa, const Vec3& xb, const Vec3& dv) {
  double best = std::numeric_limits<double>::infinity();
  std::pair<Vec3, Vec3> out;
  const int f = box.flow, g = box.gradient, third = 3 - f - g;
  for (int ng = -2; ng <= 2; ++ng)
    for (int nf = -3; nf <= 3; ++nf)
      for (int nt = -3; nt <= 3; ++nt) {
        if (!box.periodic[third] && nt != 0) continue;
        Vec3 p = xb, v = dv;
        p[g] += ng * box.len[g];
        p[f] += ng * box.offset + nf * box.len[f];
        v[f] += ng * box.speed;
        if (box.periodic[third]) p[third] += nt * box.len[third];
        const Vec3 d = p - xa;
        if (dot(d, d) < best) best = dot(d, d), out = {d, v};
      }
  return out;
}

Vec3 inside(std::mt19937_64& rng, const Box& box, int dim, double beyond) {
  Vec3 p;
  for (int k = 0; k < dim; ++k) {
    std::uniform_real_distribution<double> u(box.lower[k] - beyond, box.lower[k] + box.len[k] + beyond);
    p[k] = u(rng);
  }
  return p;
}

TEST(LeesEdwards, SeparationIsTheNearestSlidingImage) {
  std::mt19937_64 rng(5);
  for (int dim : {2, 3})
    for (const auto& [f, g] : {std::pair{0, 1}, std::pair{1, 0}, std::pair{2, 1}}) {
      if (f >= dim || g >= dim) continue;
      const Box base = Box::of(sheared(dim, 0.37, f, g));
      int through = 0;
      for (double t : {0.0, 1.0, 7.3, 20.0, 123.456}) {
        const Box box = base.at(t);
        ASSERT_GE(box.offset, 0.0);
        ASSERT_LT(box.offset, box.len[f]);
        for (int n = 0; n < 400; ++n) {
          // within the box, or a step beyond it (the engine's positions between wraps)
          // b near a (its image in the box, or a step beyond it)
          const Vec3 a = inside(rng, box, dim, 0.1);
          std::uniform_real_distribution<double> near(-1.8, 1.8);
          Vec3 b = a;
          for (int k = 0; k < dim; ++k) b[k] += near(rng);
          b = box.wrap(b);
          if (n % 3 == 0) b[g] += 0.05;  // (beyond the face a step)
          const Vec3 dv{0.3, -0.2, 0.1};
          const auto [d, v] = nearest_image(box, a, b, dv);
          const Vec3 s = box.separation(a, b);
          // a pair nearer than a third of the shortest length has one nearest image
          if (norm(d) > 1.9) continue;
          EXPECT_NEAR(norm(s - d), 0.0, 1e-12) << "t " << t << " flow " << f << " gradient " << g;
          EXPECT_NEAR(norm(box.relative_velocity(a, b, dv) - v), 0.0, 1e-14);
          through += box.image_of(a, b) != 0;
        }
      }
      EXPECT_GT(through, 100);  // pairs through the gradient faces were tried
    }
}

TEST(LeesEdwards, WrappingThroughAGradientFaceKeepsEveryPairsSeparationAndRelativeVelocity) {
  std::mt19937_64 rng(6);
  const Box box = Box::of(sheared(3, 2.5)).at(3.7);
  for (int n = 0; n < 500; ++n) {
    Vec3 a = inside(rng, box, 3, 0.0), b = inside(rng, box, 3, 0.0);
    b.y = box.lower[1] + box.len[1] + 0.05 * (n % 7);  // b a step beyond the upper face
    const Vec3 va{0.1, 0.2, 0.3}, vb{-1.0, 0.5, 0.25};
    const Vec3 d0 = box.separation(a, b), u0 = box.relative_velocity(a, b, vb - va);
    Vec3 bw = b, vbw = vb;
    const double gained = wrap_particle(box, bw, vbw, 2.0);
    EXPECT_GE(bw.y, box.lower[1]);
    EXPECT_LT(bw.y, box.lower[1] + box.len[1]);
    EXPECT_GE(bw.x, box.lower[0]);
    EXPECT_LT(bw.x, box.lower[0] + box.len[0]);
    EXPECT_NEAR(norm(box.separation(a, bw) - d0), 0.0, 1e-12);
    EXPECT_NEAR(norm(box.relative_velocity(a, bw, vbw - va) - u0), 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(vbw.x, vb.x - box.speed);  // through the upper face: the image below's velocity
    EXPECT_NEAR(gained, 0.5 * 2.0 * (dot(vbw, vbw) - dot(vb, vb)), 1e-12);
  }
}

std::vector<std::pair<int, int>> brute(const Box& box, const std::vector<Vec3>& x, const std::vector<double>& r,
                                       double reach) {
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < static_cast<int>(x.size()); ++i)
    for (int j = i + 1; j < static_cast<int>(x.size()); ++j) {
      const Vec3 d = box.separation(x[i], x[j]);
      const double s = r[i] + r[j] + reach;
      if (dot(d, d) < s * s) out.emplace_back(i, j);
    }
  return out;
}

std::vector<std::pair<int, int>> listed(const List& list) {
  std::vector<std::pair<int, int>> out;
  for (std::size_t i = 0; i < list.rows(); ++i)
    for (auto s = list.row_upper(i); s < list.row_end(i); ++s) out.emplace_back(static_cast<int>(i), list.partner[s]);
  return out;
}

TEST(LeesEdwards, ListMatchesBruteForceAtEveryOffset) {
  std::mt19937_64 rng(7);
  int cases = 0;
  for (int dim : {2, 3})
    for (int n : {40, 600})
      for (double t : {0.0, 0.9, 2.2, 3.1, 10.0}) {
        // small radii: many cells; large: three cells or one along the gradient
        for (double rmax : {0.2, 0.9}) {
          const Box box = Box::of(sheared(dim, 0.41)).at(t);
          std::vector<Vec3> x;
          std::vector<double> r;
          std::uniform_real_distribution<double> radius(0.3 * rmax, rmax);
          for (int i = 0; i < n; ++i) x.push_back(inside(rng, box, dim, 0.05)), r.push_back(radius(rng));
          for (int threads : {1, 2}) {
            List list;
            list.build(box, x, r, 0.1, threads);
            EXPECT_EQ(listed(list), brute(box, x, r, 0.1)) << "dim " << dim << " n " << n << " t " << t;
            ++cases;
          }
        }
      }
  EXPECT_EQ(cases, 2 * 2 * 5 * 2 * 2);
}

TEST(LeesEdwards, ListWithSkinHoldsEveryTouchingPairWhileTheImagesSlide) {
  std::mt19937_64 rng(8);
  const Box base = Box::of(sheared(3, 0.5));
  std::vector<Vec3> x;
  std::vector<double> r(1500, 0.25);
  for (int i = 0; i < 1500; ++i) x.push_back(inside(rng, base, 3, 0.0));
  const double skin = 0.3, dt = 0.02;  // the images slide 3 x 0.02 = 0.06 a move
  List list;
  list.build(base, x, r, skin, 1);
  std::normal_distribution<double> jiggle(0.0, 0.005);
  int missing = 0;
  for (int move = 1; move <= 80; ++move) {
    const Box box = base.at(move * dt);
    for (auto& p : x)
      for (int k = 0; k < 3; ++k) p[k] += jiggle(rng);
    bool stale = false;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const Vec3 d = box.separation(list.x_ref[i], x[i]);
      stale = stale || !(dot(d, d) <= list.stale2(box));
    }
    if (stale) list.build(box, x, r, skin, 1);
    for (const auto& [i, j] : brute(box, x, r, 0.0)) missing += list.slot(i, j) < 0;
  }
  EXPECT_EQ(missing, 0);
  EXPECT_GT(list.builds, 10);  // the slide forced rebuilds
  EXPECT_LT(list.builds, 60);  // not every move
}

}  // namespace
}  // namespace fracdem::neighbor

#pragma once
// Where a wall's surface is nearest to a point, in the wall's own frame (where the scenario placed
// it): the gap from the surface to the point, signed where the wall is one-sided (negative: behind
// it), and the unit normal from the surface towards the point (docs/model.md, "Walls"). A sphere of
// radius r touches the wall where r - gap > 0, with one contact per wall: a plane, a plate, a
// cylinder or a cone meets a sphere at one point.
#include <algorithm>
#include <cmath>

#include "fracdem/walls.hpp"

namespace fracdem::walls {

struct Surface {
  double gap = 0.0;  // m
  Vec3 normal;       // unit, from the surface towards the point
};

/// A unit vector normal to unit a (any one).
inline Vec3 normal_to(const Vec3& a) {
  const Vec3 t = std::abs(a.x) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
  const Vec3 c = cross(a, t);
  return c * (1.0 / norm(c));
}

/// The nearest point q of a two-sided plate to x: its gap |x - q| and the normal.
inline Surface from_point(const Vec3& x, const Vec3& q, const Vec3& face_normal) {
  const Vec3 d = x - q;
  const double g = norm(d);
  if (g > 0.0) return {g, d * (1.0 / g)};
  return {0.0, face_normal};
}

inline Surface plane(const Wall& w, const Vec3& x) { return {dot(x - w.point, w.normal), w.normal}; }

inline Surface rectangle(const Wall& w, const Vec3& x) {
  const Vec3 d = x - w.point;
  const double a = std::clamp(dot(d, w.u), -w.half[0], w.half[0]);
  const double b = std::clamp(dot(d, w.v), -w.half[1], w.half[1]);
  return from_point(x, w.point + w.u * a + w.v * b, dot(d, w.normal) < 0.0 ? -w.normal : w.normal);
}

inline Surface disc(const Wall& w, const Vec3& x) {
  const Vec3 d = x - w.point;
  const double h = dot(d, w.normal);
  Vec3 p = d - w.normal * h;  // in the disc's plane
  const double r = norm(p);
  if (r > w.radius) p = p * (w.radius / r);
  if (r < w.inner_radius)
    p = r > 0.0 ? p * (w.inner_radius / r) : normal_to(w.normal) * w.inner_radius;  // the hole's rim
  return from_point(x, w.point + p, h < 0.0 ? -w.normal : w.normal);
}

/// A cylinder or cone: the segment (s0, r0)-(s1, r1) of the meridian half-plane turned about the
/// axis. Along the segment the gap is signed (the side the particles are on positive); beyond its
/// ends it is the distance to the rim, from either side.
inline Surface revolved(const Wall& w, const Vec3& x) {
  const Vec3 d = x - w.point;
  const double s = dot(d, w.axis);
  Vec3 radial = d - w.axis * s;
  const double rho = norm(radial);
  radial = rho > 0.0 ? radial * (1.0 / rho) : normal_to(w.axis);
  // the segment's direction and its normal towards the particles' side, in (s, rho)
  const double ls = w.s1 - w.s0, lr = w.r1 - w.r0, len = std::sqrt(ls * ls + lr * lr);
  const double ts = ls / len, tr = lr / len;
  const double sign = w.side == WallSide::Inner ? -1.0 : 1.0;
  const double ns = -tr * sign, nr = ts * sign;  // (rho grows outwards: inner's normal points to the axis)
  const double ps = s - w.s0, pr = rho - w.r0;
  const double along = ps * ts + pr * tr;
  double gs, gr;  // from the nearest point of the segment to x, in (s, rho)
  if (!w.bounded || (along >= 0.0 && along <= len)) {
    const double g = ps * ns + pr * nr;
    return {g, w.axis * ns + radial * nr};
  }
  if (along < 0.0)
    gs = ps, gr = pr;
  else
    gs = s - w.s1, gr = rho - w.r1;
  const double g = std::sqrt(gs * gs + gr * gr);
  if (!(g > 0.0)) return {0.0, w.axis * ns + radial * nr};
  return {g, (w.axis * gs + radial * gr) * (1.0 / g)};
}

/// A mesh facet's (walls/mesh.cpp).
Surface mesh_nearest(const Wall& w, const Vec3& x);

[[gnu::always_inline]] inline Surface nearest(const Wall& w, const Vec3& x) {
  switch (w.kind) {
    case WallKind::Mesh:
      return mesh_nearest(w, x);
    case WallKind::Plane:
      return plane(w, x);
    case WallKind::Rectangle:
      return rectangle(w, x);
    case WallKind::Disc:
      return disc(w, x);
    case WallKind::Cylinder:
    case WallKind::Cone:
      return revolved(w, x);
  }
  return plane(w, x);
}

}  // namespace fracdem::walls

#pragma once
// The simulation box as the pair loops see it: minimum-image separations and wrapping on the
// periodic axes of the model's domain.
#include <cmath>

#include "fracdem/model.hpp"

namespace fracdem::neighbor {

struct Box {
  int dim = 3;
  bool periodic[3] = {false, false, false};
  bool any_periodic = false;
  double lower[3] = {0, 0, 0}, len[3] = {0, 0, 0};

  static Box of(const Model& m) {
    Box b;
    b.dim = m.dim;
    for (int k = 0; k < m.dim; ++k) {
      b.periodic[k] = m.domain.periodic[k];
      b.lower[k] = m.domain.lower[k];
      b.len[k] = m.domain.upper[k] - m.domain.lower[k];
      b.any_periodic = b.any_periodic || b.periodic[k];
    }
    return b;
  }

  /// xb - xa on the periodic axes' minimum image, for positions within half a box length of the box
  /// (the engine keeps them in it, wrapping every step). Written per component: this is in every
  /// pair loop.
  Vec3 separation(const Vec3& xa, const Vec3& xb) const {
    Vec3 d = xb - xa;
    if (!any_periodic) return d;
    if (periodic[0]) d.x = image(d.x, len[0]);
    if (periodic[1]) d.y = image(d.y, len[1]);
    if (periodic[2]) d.z = image(d.z, len[2]);
    return d;
  }
  // Positions stay within one step of the box (they are wrapped every step), so |d| < 3l/2 and one
  // shift by l is all it takes: two compares that almost always agree with the last pair's, no
  // long-latency rounding on the pair loop's critical path.
  static double image(double d, double l) {
    const double h = 0.5 * l;
    if (d > h) [[unlikely]]
      return d - l;
    if (d < -h) [[unlikely]]
      return d + l;
    return d;
  }

  /// x with its periodic coordinates in [lower, lower + len).
  Vec3 wrap(Vec3 x) const {
    if (!any_periodic) return x;
    if (periodic[0]) x.x = into(x.x, lower[0], len[0]);
    if (periodic[1]) x.y = into(x.y, lower[1], len[1]);
    if (periodic[2]) x.z = into(x.z, lower[2], len[2]);
    return x;
  }
  static double into(double x, double lo, double l) {
    if (x >= lo && x < lo + l) return x;
    if (x < lo && x >= lo - l)
      x += l;
    else if (x >= lo + l && x < lo + 2.0 * l)
      x -= l;
    else
      x -= l * std::floor((x - lo) / l);
    if (x >= lo + l || x < lo) x = lo;  // rounding of the shift
    return x;
  }
};

inline Vec3 separation(const Model& m, const Vec3& xa, const Vec3& xb) { return Box::of(m).separation(xa, xb); }
inline Vec3 wrap(const Model& m, const Vec3& x) { return Box::of(m).wrap(x); }

}  // namespace fracdem::neighbor

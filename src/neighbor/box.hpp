#pragma once
// The simulation box as the pair loops see it: minimum-image separations and wrapping on the
// periodic axes of the model's domain, and Lees-Edwards shear (docs/model.md, "Lees-Edwards
// shear"): the image one box length up the gradient axis is displaced along the flow axis by
// `offset` and moves at `speed`, so a separation or a relative velocity through that image carries
// them, and a particle wrapped through the gradient faces takes them on.
#include <cmath>

#include "fracdem/model.hpp"

namespace fracdem::neighbor {

struct Box {
  int dim = 3;
  bool periodic[3] = {false, false, false};
  bool any_periodic = false;
  double lower[3] = {0, 0, 0}, len[3] = {0, 0, 0};
  int flow = -1, gradient = -1;  // Lees-Edwards axes; -1: no shear
  double speed = 0.0;            // the upper image's velocity along flow, rate * len[gradient], m/s
  double offset = 0.0;           // its displacement along flow at `time`, in [0, len[flow])
  double time = 0.0;

  /// The model's box at time 0 (no shear offset); at(t) for another time.
  static Box of(const Model& m) {
    Box b;
    b.dim = m.dim;
    for (int k = 0; k < m.dim; ++k) {
      b.periodic[k] = m.domain.periodic[k];
      b.lower[k] = m.domain.lower[k];
      b.len[k] = m.domain.upper[k] - m.domain.lower[k];
      b.any_periodic = b.any_periodic || b.periodic[k];
    }
    if (m.domain.shear.on()) {
      b.flow = m.domain.shear.flow, b.gradient = m.domain.shear.gradient;
      b.speed = m.domain.shear.rate * b.len[b.gradient];
    }
    return b;
  }
  bool sheared() const { return flow >= 0; }
  /// The box at time t: the shear offset speed t folded into one box length.
  Box at(double t) const {
    if (!sheared()) return *this;
    Box b = *this;
    b.time = t;
    b.offset = speed * t - len[flow] * std::floor(speed * t / len[flow]);
    if (!(b.offset >= 0.0 && b.offset < len[flow])) b.offset = 0.0;  // (rounding at a whole length)
    return b;
  }
  /// How far the images through the gradient faces have slid since time t0 (the list's build), m.
  double slid_since(double t0) const { return sheared() ? std::abs(speed * (time - t0)) : 0.0; }

  /// xb - xa on the periodic axes' minimum image, for positions within half a box length of the box
  /// (the engine keeps them in it, wrapping every step). Written per component: this is in every
  /// pair loop.
  Vec3 separation(const Vec3& xa, const Vec3& xb) const {
    Vec3 d = xb - xa;
    if (!any_periodic) return d;
    if (sheared()) [[unlikely]]
      return sheared_separation(d);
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

  /// Which image of b the separation from a takes across the gradient faces: +1 the one above
  /// (displaced by +offset, moving at +speed), -1 the one below, 0 b itself.
  int image_of(const Vec3& xa, const Vec3& xb) const {
    if (!sheared()) return 0;
    const double d = xb[gradient] - xa[gradient], h = 0.5 * len[gradient];
    return d > h ? -1 : (d < -h ? 1 : 0);
  }
  /// vb - va as seen across the separation from a to b: b's image's velocity less a's.
  Vec3 relative_velocity(const Vec3& xa, const Vec3& xb, Vec3 dv) const {
    if (sheared()) [[unlikely]]
      dv[flow] += image_of(xa, xb) * speed;
    return dv;
  }

  /// x with its periodic coordinates in [lower, lower + len). Under shear a particle wrapped
  /// through a gradient face is displaced along flow as its image is (v, when given, boosted):
  /// wrap(x, v) for a particle, wrap(x) for a point alone.
  Vec3 wrap(Vec3 x, Vec3* v = nullptr) const {
    if (!any_periodic) return x;
    if (sheared()) [[unlikely]] {
      const double g = into(x[gradient], lower[gradient], len[gradient]);
      const double n = std::round((x[gradient] - g) / len[gradient]);  // faces crossed upwards
      x[gradient] = g;
      if (n != 0.0) {
        x[flow] -= n * offset;
        if (v) (*v)[flow] -= n * speed;
      }
    }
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

 private:
  // the minimum image under shear: through the gradient faces first (which displaces the flow
  // coordinate), then the flow axis, whose displacement may now be up to two lengths
  Vec3 sheared_separation(Vec3 d) const {
    const double lg = len[gradient], lf = len[flow];
    if (d[gradient] > 0.5 * lg)
      d[gradient] -= lg, d[flow] -= offset;
    else if (d[gradient] < -0.5 * lg)
      d[gradient] += lg, d[flow] += offset;
    d[flow] -= lf * std::round(d[flow] / lf);
    for (int k = 0; k < 3; ++k)
      if (periodic[k] && k != flow && k != gradient) d[k] = image(d[k], len[k]);
    return d;
  }
};

/// Wrap particle x, v into the box; returns the kinetic energy a Lees-Edwards boost gave it (J).
inline double wrap_particle(const Box& box, Vec3& x, Vec3& v, double mass) {
  if (!box.sheared()) [[likely]] {
    x = box.wrap(x);
    return 0.0;
  }
  const Vec3 before = v;
  x = box.wrap(x, &v);
  return 0.5 * mass * (dot(v, v) - dot(before, before));
}

inline Vec3 separation(const Model& m, const Vec3& xa, const Vec3& xb) { return Box::of(m).separation(xa, xb); }
inline Vec3 wrap(const Model& m, const Vec3& x) { return Box::of(m).wrap(x); }

}  // namespace fracdem::neighbor

#pragma once
// Friction and rolling resistance of one contact (laws/friction.hpp: Tangential, Rolling),
// beside whichever normal law gives P. The springs start at the located begin, live in the
// contact's state (committed), are carried into the current tangent plane as the contact turns
// (their length kept, as LAMMPS does), and grow by the slip over the part of the step the
// contact acts. Torque arms reach the contact point: R - delta/2 for a pair, R - delta on a wall.
#include <algorithm>
#include <cmath>

#include "contact/geometry.hpp"
#include "contact/scratch.hpp"
#include "fracdem/contacts.hpp"
#include "fracdem/model.hpp"
#include "laws/friction.hpp"
#include "laws/list.hpp"

namespace fracdem::contact {

/// x carried into the plane normal to e, its length kept.
inline Vec3 into_plane(const Vec3& x, const Vec3& e) {
  const double x2 = dot(x, x);
  if (!(x2 > 0.0)) return Vec3{};
  Vec3 p = x - e * dot(x, e);
  const double p2 = dot(p, p);
  return p2 > 0.0 ? p * std::sqrt(x2 / p2) : Vec3{};
}

/// The two partners of a contact as friction sees them: contact-point arms, the velocity of the
/// partner relative to i (a wall's own velocity for a wall), angular velocities, R_eff.
struct Partners {
  double ai, aj;  // m (aj = 0 for a wall)
  Vec3 vrel;      // v_j - v_i, m/s
  Vec3 wi, wj;    // rad/s (wj: a wall's own)
  double r_eff;   // m
};

inline Partners pair_partners(double ri, double rj, double overlap, const Vec3& vrel, const Vec3& wi, const Vec3& wj) {
  return {ri - 0.5 * overlap, rj - 0.5 * overlap, vrel, wi, wj, effective_radius(ri, rj)};
}
/// (a wall's arm is zero: its surface velocity at the contact point is c.vw already; its angular
/// velocity is what rolling resistance is relative to)
inline Partners wall_partners(const WallContact& c, double ri, const Vec3& vi, const Vec3& wi) {
  return {ri - c.g.overlap, 0.0, c.vw - vi, wi, c.omega, ri};
}

/// The velocity of the partner's contact point relative to i's.
inline Vec3 contact_velocity(const Partners& p, const Vec3& e) { return p.vrel - cross(p.wi * p.ai + p.wj * p.aj, e); }

/// Slip velocity of the partner's contact point relative to i's, in the tangent plane, and the
/// relative rolling velocity w_i - w_j in that plane.

inline void slip(const Partners& p, const Vec3& e, Vec3& vt, Vec3& wr) {
  const Vec3 vc = contact_velocity(p, e);
  vt = vc - e * dot(vc, e);
  wr = p.wi - p.wj;
  wr -= e * dot(wr, e);
}

/// Contact k's friction state: its half for a parity (the committed one at Contacts::parity).
inline const double* friction_half(const Model& m, const Contacts& ct, std::size_t k, int parity) {
  return ct.state(k) + m.friction_offset + laws::friction::kHalves + m.friction_half * parity;
}
inline double* friction_half(const Model& m, Contacts& ct, std::size_t k, int parity) {
  return ct.state(k) + m.friction_offset + laws::friction::kHalves + m.friction_half * parity;
}
inline Vec3 at3(const double* s) { return {s[0], s[1], s[2]}; }
inline void put3(double* s, const Vec3& v) { s[0] = v.x, s[1] = v.y, s[2] = v.z; }

/// Contact k, touching at the step's end in geometry g with normal force P, acting for the last h
/// of the step: its tangential force, torques and rolling torque into t, its springs into `out`
/// (the state's half for the step in progress; null: a trial, RK4's stages). The springs grow by
/// the slip times h, or by `grown` (the slip and the rolling angle the integrator gave them, RK4);
/// `rates` receives the slip and rolling velocities, and the power friction takes from the
/// particles now (rates[2].x). Returns the work the tangential force and the rolling torque took
/// from the particles over h (trapezoidal).
inline double tangent_state(const Model& m, const Contacts& ct, std::size_t k, const Geometry& g, double P,
                            const Partners& p, double h, detail::Tangent& t, double* out, const Vec3* grown = nullptr,
                            Vec3* rates = nullptr) {
  const Interaction& in = m.interactions[ct.rec[k].law];
  t = detail::Tangent{};
  const double* s0 = friction_half(m, ct, k, ct.parity);
  if (!in.has_friction()) {
    if (out) std::fill_n(out, m.friction_half, 0.0);
    return 0.0;
  }
  const double* base = ct.state(k) + m.friction_offset;
  double kt = base[laws::friction::kKt], kr = base[laws::friction::kKr];
  if (laws::traits(in.kind).stiffening) {  // Mindlin: k_t grows with the contact radius, sqrt(R delta)
    const double root = std::sqrt(std::max(g.overlap, 0.0));
    kt *= root, kr *= root;
  }
  Vec3 vt, wr;
  slip(p, g.e, vt, wr);
  if (rates) rates[0] = vt, rates[1] = wr;
  const Vec3& e = g.e;
  Vec3 xi, theta, M;
  double work = 0.0;
  if (in.friction > 0.0) {
    xi = into_plane(at3(s0 + laws::friction::kXi), e) + (grown ? grown[0] : vt * h);
    double gt = in.tangential_damping;
    if (laws::traits(in.kind).per_pair) [[unlikely]]  // Mindlin's damping: c_t delta^(1/4)
      gt = laws::HertzMindlin::tangential_damping(in, ct.coefficients(k)[1]) *
           std::sqrt(std::sqrt(std::max(g.overlap, 0.0)));
    t.F = laws::Tangential{in.friction, kt, gt}.force(xi, vt, P);
    work -= 0.5 * h * dot(at3(s0 + laws::friction::kFt) + t.F, vt);
  }
  if (in.rolling_friction > 0.0) {
    theta = into_plane(at3(s0 + laws::friction::kTheta), e) + (grown ? grown[1] : wr * h);
    M = laws::Rolling{in.rolling_friction, kr, p.r_eff}.torque(theta, P);
    work -= 0.5 * h * dot(at3(s0 + laws::friction::kMr) + M, wr);
  }
  const Vec3 G = cross(e, t.F);  // the torque of F about the contact point's arm, per metre
  t.Ti = M - G * p.ai;
  t.Tj = -M - G * p.aj;
  if (rates) rates[2].x = -(dot(t.F, vt) + dot(M, wr));
  if (out) {
    put3(out + laws::friction::kXi, xi), put3(out + laws::friction::kFt, t.F);
    if (m.friction_half == laws::friction::kRollingHalf)
      put3(out + laws::friction::kTheta, theta), put3(out + laws::friction::kMr, M);
  }
  return work;
}

/// The part off the normal that a vector-overlap contact k was committed with (zero for another).
inline Vec3 committed_off_normal(const Model& m, const Contacts& ct, std::size_t k) {
  if (m.interactions[ct.rec[k].law].overlap != Overlap::Vector) return Vec3{};
  const double* s = ct.state(k) + m.vector_offset;
  const Vec3 F = at3(s), e = at3(s + 3);
  return F - e * ct.force(k);
}

/// The part of a vector-overlap contact's force F (on the partner) off its normal, F - P e (the
/// paper's eq. 5 once the normal has turned), acts at the contact point as a tangential force does.
/// Its torques, added to t:
inline void off_normal_torques(const Vec3& F, double P, const Geometry& g, const Partners& p, detail::Tangent& t) {
  const Vec3 G = cross(g.e, F - g.e * P);
  t.Ti -= G * p.ai;
  t.Tj -= G * p.aj;
}
/// The power it takes from the particles at the contact point's velocity of p.
inline double off_normal_power(const Vec3& F, double P, const Geometry& g, const Partners& p) {
  return -dot(F - g.e * P, contact_velocity(p, g.e));
}
/// The work it takes over h, trapezoidal beside the committed part off the normal o0 (each
/// normal to the normal of its own moment), at p's velocities. (Always in line: a call left in the
/// fused pass's loop, even on its rare path, made the loop spill: the gas 0.93x.)
[[gnu::always_inline]] inline double off_normal_work(const Vec3& F, double P, const Vec3& o0, const Geometry& g,
                                                     const Partners& p, double h) {
  return -0.5 * h * dot(o0 + F - g.e * P, contact_velocity(p, g.e));
}

/// Contact k acts on no more (released, or never touching this step): no friction, springs at zero.
inline void tangent_none(const Model& m, detail::Tangent& t, double* out) {
  t = detail::Tangent{};
  std::fill_n(out, m.friction_half, 0.0);
}

/// The work over the step of a contact that was touching at its start and is released inside it
/// (its tangential force falls to zero): half the start's power over the step.
inline double tangent_release_work(const Model& m, const Contacts& ct, std::size_t k, const Geometry& g,
                                   const Partners& p, double dt) {
  if (!m.interactions[ct.rec[k].law].has_friction()) return 0.0;
  const double* s0 = friction_half(m, ct, k, ct.parity);
  Vec3 vt, wr;
  slip(p, g.e, vt, wr);
  const double rolling = m.friction_half == laws::friction::kRollingHalf ? dot(at3(s0 + laws::friction::kMr), wr) : 0.0;
  return -0.5 * dt * (dot(at3(s0 + laws::friction::kFt), vt) + rolling);
}

/// Contact k's friction state at its creation: the pair's kt and kr, springs at zero.
inline void tangent_begin(const Model& m, Contacts& ct, std::size_t k, double m_eff, double r_eff) {
  const Interaction& in = m.interactions[ct.rec[k].law];
  double* s = ct.state(k) + m.friction_offset;
  const auto kk = in.friction_stiffness(m_eff, r_eff);
  s[laws::friction::kKt] = kk[0], s[laws::friction::kKr] = kk[1];
}

}  // namespace fracdem::contact

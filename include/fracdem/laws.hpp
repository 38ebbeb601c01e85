#pragma once
// Contact laws as small value types (docs/architecture.md): what a contact pair's normal force is made
// of, with coefficients already resolved for that pair. Physics only: no validation, no I/O.
// P is the repulsive magnitude along the normal (negative = attraction); delta the overlap, m;
// rate its time derivative, m/s. Each law declares the per-contact state it needs (kStateSize
// doubles, kept by the contact table, Contacts::law_state): the laws hold none themselves.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "fracdem/vec.hpp"

namespace fracdem::laws {

enum class Kind : std::uint8_t { Fractional, SpringDashpot, Hertz, WaltonBraun };

/// The law's name, as the scenario spells it.
constexpr const char* name(Kind k) {
  switch (k) {
    case Kind::Fractional:
      return "fractional";
    case Kind::SpringDashpot:
      return "spring-dashpot";
    case Kind::Hertz:
      return "hertz";
    case Kind::WaltonBraun:
      return "walton-braun";
  }
  return "?";
}

/// The parameters of a law beyond the ones every law takes (`law`, `no_tension` and friction's):
/// a scenario may give a law these and no others, and an interaction that changes the law does not
/// inherit the default law's others.
enum Param : unsigned {
  kAlpha = 1u << 0,
  kStiffness = 1u << 1,
  kDamping = 1u << 2,
  kUnloadingStiffness = 1u << 3,
  kContactTime = 1u << 4,
  kRestitution = 1u << 5,
  kHistory = 1u << 6,
  kHistoryTolerance = 1u << 7,
};
constexpr unsigned params(Kind k) {
  switch (k) {
    case Kind::Fractional:
      return kAlpha | kStiffness | kDamping | kContactTime | kRestitution | kHistory | kHistoryTolerance;
    case Kind::SpringDashpot:
      return kStiffness | kDamping | kContactTime | kRestitution;
    case Kind::Hertz:
      return kStiffness | kDamping;
    case Kind::WaltonBraun:
      return kStiffness | kUnloadingStiffness | kContactTime | kRestitution;
  }
  return 0;
}

/// Fractional law (eq. 5): P = K D^a delta, K = c^a k^(1-a). The Caputo derivative comes from
/// the contact's history (fractional/caputo.hpp).
struct Fractional {
  static constexpr int kStateSize = 0;  // its memory is a History (Contacts::histories)
  double K;                             // c^a k^(1-a), N s^a / m
  double force(double caputo_derivative) const { return K * caputo_derivative; }
};

/// Linear spring-dashpot, the normal part of Cundall & Strack: P = k delta + c rate.
struct SpringDashpot {
  static constexpr int kStateSize = 0;
  double k;  // N/m
  double c;  // N s/m
  double force(double delta, double rate) const { return k * delta + c * rate; }
};

/// Hertz with Kuwabara-Kono damping: P = k delta^(3/2) + c delta^(1/2) rate.
struct Hertz {
  static constexpr int kStateSize = 0;
  double k;  // N/m^(3/2)
  double c;  // N s/m^(3/2)
  double force(double delta, double rate) const {
    const double s = std::sqrt(delta);
    return s * (k * delta + c * rate);
  }
};

/// Walton & Braun's hysteretic spring: loading along k1 delta, unloading along
/// k2 (delta - delta0) from the largest overlap reached, never attractive.
/// `peak` is its per-contact state: the largest overlap of the current load cycle.
struct WaltonBraun {
  static constexpr int kStateSize = 1;  // the largest committed overlap of the load cycle
  double k1;                            // N/m, loading
  double k2;                            // N/m, unloading (k2 >= k1; restitution sqrt(k1/k2))
  /// Force at overlap delta given the peak so far (peak >= delta on unloading).
  double force(double delta, double peak) const {
    const double unload = k2 * (delta - peak * (1.0 - k1 / k2));
    return delta >= peak ? k1 * delta : (unload > 0.0 ? unload : 0.0);
  }
  // the peak itself is max(peak, delta): reloading follows the unloading line back up to it
};

/// Tangential friction beside any normal law (Cundall & Strack): a linear spring on the
/// tangential displacement xi of the contact point (kept by the engine in the current tangent
/// plane), a dashpot on the slip velocity, and Coulomb's limit |F| <= mu max(P, 0) (an attractive
/// P holds nothing). F is the force on the contact's partner; vt the partner's slip velocity
/// relative to particle i at the contact point.
struct Tangential {
  double mu;  // Coulomb coefficient
  double kt;  // N/m, at this overlap (Hertz: the Mindlin no-slip stiffness)
  double gt;  // N s/m
  /// The force from spring xi; where it slips, xi becomes the spring that gives the limit force.
  Vec3 force(Vec3& xi, const Vec3& vt, double P) const {
    Vec3 F = xi * (-kt) - vt * gt;
    const double limit = mu * std::max(P, 0.0), f2 = dot(F, F);
    if (f2 > limit * limit) {
      F *= limit / std::sqrt(f2);
      xi = (F + vt * gt) * (-1.0 / kt);
    }
    return F;
  }
};

/// Rolling resistance, elastic-plastic (LIGGGHTS's epsd2, MercuryDPM): a spring on the relative
/// rolling angle theta (the integral of w_i - w_j in the tangent plane), limited to
/// mu_r R_eff max(P, 0). The torque is the one on particle i (the partner takes minus it).
struct Rolling {
  double mu_r;   // rolling friction coefficient
  double kr;     // N m / rad, 2.25 k_n mu_r^2 R_eff^2 (k_n the normal stiffness)
  double r_eff;  // m
  Vec3 torque(Vec3& theta, double P) const {
    Vec3 M = theta * (-kr);
    const double limit = mu_r * r_eff * std::max(P, 0.0), m2 = dot(M, M);
    if (m2 > limit * limit) {
      M *= limit / std::sqrt(m2);
      theta = M * (-1.0 / kr);
    }
    return M;
  }
};

/// Per-contact state friction adds (after the law's own): the pair's kt and kr, then two halves
/// (the last committed step's at [parity], the step in progress's at [1 - parity], as the contact
/// record's overlap and force), each the tangential spring xi (3) and force (3, for the work), and
/// where some law has rolling resistance the rolling angle theta (3) and torque (3): a half is
/// kFrictionHalf or kRollingHalf doubles (Model::friction_half).
constexpr int kFrictionHalf = 6, kRollingHalf = 12;
constexpr int friction_state_size(int half) { return 2 + 2 * half; }
enum FrictionSlot : int { kKt = 0, kKr = 1, kHalves = 2, kXi = 0, kFt = 3, kTheta = 6, kMr = 9 };

/// The most per-contact state any law may declare, with friction, in doubles (the contact table
/// moves states of this size without allocating).
constexpr int kMaxStateSize = 32;

/// The per-contact state a law of kind k needs, in doubles.
constexpr int state_size(Kind k) {
  switch (k) {
    case Kind::Fractional:
      return Fractional::kStateSize;
    case Kind::SpringDashpot:
      return SpringDashpot::kStateSize;
    case Kind::Hertz:
      return Hertz::kStateSize;
    case Kind::WaltonBraun:
      return WaltonBraun::kStateSize;
  }
  return 0;
}

}  // namespace fracdem::laws

// Law coefficients from what the user gave, and the contact times they imply (docs/model.md, "k and c from a contact
// time and a restitution").
#include <cmath>
#include <numbers>

#include "fracdem/model.hpp"
#include "model/calibrate.hpp"

namespace fracdem {
namespace {
constexpr double kPi = std::numbers::pi;

// Pournin & Liebling (the paper's ref. [12]): a linear spring-dashpot with contact time tc and
// restitution e for effective mass m
double stiffness_from(double m, double tc, double e) {
  const double le = std::log(e);
  return m * (kPi * kPi + le * le) / (tc * tc);
}
double damping_from(double m, double tc, double e) { return -2.0 * m * std::log(e) / tc; }
}  // namespace

LawSpec LawSpec::merged_over(const LawSpec& base) const {
  LawSpec r = base;
  const auto take = [](auto& dst, const auto& src) {
    if (src) dst = src;
  };
  take(r.kind, kind);
  take(r.alpha, alpha);
  take(r.stiffness, stiffness);
  take(r.damping, damping);
  take(r.unloading_stiffness, unloading_stiffness);
  take(r.contact_time, contact_time);
  take(r.restitution, restitution);
  take(r.history, history);
  take(r.history_tolerance, history_tolerance);
  take(r.no_tension, no_tension);
  take(r.friction, friction);
  take(r.tangential_stiffness, tangential_stiffness);
  take(r.tangential_damping, tangential_damping);
  take(r.rolling_friction, rolling_friction);
  // another law does not inherit the default law's parameters that it does not take
  if (kind && base.kind && *kind != *base.kind) r = r.only_params_of(*kind);
  // giving (k, c) in an override replaces an inherited (t_c, e), and the other way round
  if (stiffness || damping) {
    if (!contact_time) r.contact_time.reset();
    if (!restitution) r.restitution.reset();
  }
  if (contact_time || restitution) {
    if (!stiffness) r.stiffness.reset();
    if (!damping) r.damping.reset();
  }
  return r;
}

LawSpec LawSpec::only_params_of(laws::Kind k) const {
  LawSpec r = *this;
  const unsigned takes = laws::params(k);
  const auto keep = [&](auto& field, unsigned param) {
    if (!(takes & param)) field.reset();
  };
  keep(r.alpha, laws::kAlpha), keep(r.stiffness, laws::kStiffness), keep(r.damping, laws::kDamping);
  keep(r.unloading_stiffness, laws::kUnloadingStiffness), keep(r.contact_time, laws::kContactTime);
  keep(r.restitution, laws::kRestitution), keep(r.history, laws::kHistory);
  keep(r.history_tolerance, laws::kHistoryTolerance);
  return r;
}

void Interaction::resolve() {
  // calibrated (docs/model.md, "Asking for a restitution and a contact time"): K = m_eff (tau0(a) / t_c)^(2-a)
  if (calibrated) unit_K_ = calibrate_fractional(restitution, contact_time, 1.0).K;
  resolved_ = formula(by_contact_time ? 1.0 : 0.0);
}

std::array<double, 2> Interaction::coefficients(double m_eff) const {
  // from (t_c, e) every coefficient is proportional to m_eff: formula(1) scaled
  if (by_contact_time) return {m_eff * resolved_[0], m_eff * resolved_[1]};
  return resolved_;
}

std::array<double, 2> Interaction::formula(double m_eff) const {
  double k = stiffness, c = damping;
  if (by_contact_time) {
    k = stiffness_from(m_eff, contact_time, restitution);
    c = damping_from(m_eff, contact_time, restitution);
  }
  switch (kind) {
    case laws::Kind::Fractional:
      if (calibrated) return {m_eff * unit_K_, 0.0};
      return {std::pow(c, alpha) * std::pow(k, 1.0 - alpha), 0.0};  // eq. 5
    case laws::Kind::SpringDashpot:
      return {k, c};
    case laws::Kind::Hertz:
      return {stiffness, damping};
    case laws::Kind::WaltonBraun: {
      if (!by_contact_time) return {stiffness, unloading_stiffness};
      // loading and unloading quarter periods add up to tc; restitution sqrt(k1/k2)
      const double w1 = kPi * (1.0 + restitution) / (2.0 * contact_time);
      const double k1 = m_eff * w1 * w1;
      return {k1, k1 / (restitution * restitution)};
    }
  }
  return {0.0, 0.0};
}

double Interaction::implied_contact_time(double m_eff, double speed) const {
  const auto co = formula(m_eff);
  switch (kind) {
    case laws::Kind::Fractional: {
      // pi (m/K)^(1/(2-a)) is the exact duration at a = 0; for a > 0 contacts last longer
      // (docs/model.md, "The exact solution": tau0(a) >= pi), so this is the shortest time scale of the law
      return kPi * std::pow(m_eff / co[0], 1.0 / (2.0 - alpha));
    }
    case laws::Kind::SpringDashpot: {
      const double w0 = std::sqrt(co[0] / m_eff), zeta = co[1] / (2.0 * std::sqrt(co[0] * m_eff));
      return zeta < 1.0 ? kPi / (w0 * std::sqrt(1.0 - zeta * zeta)) : kPi / w0;
    }
    case laws::Kind::Hertz:
      // elastic Hertz: 2 (delta_max / v) int_0^1 (1 - x^(5/2))^(-1/2) dx = 2.9432 (m/k)^(2/5) v^(-1/5)
      return 2.9432 * std::pow(m_eff / co[0], 0.4) * std::pow(speed, -0.2);
    case laws::Kind::WaltonBraun:
      return 0.5 * kPi * (std::sqrt(m_eff / co[0]) + std::sqrt(m_eff / co[1]));
  }
  return 0.0;
}

double Interaction::normal_stiffness(double m_eff) const {
  switch (kind) {
    case laws::Kind::Fractional:
      return by_contact_time ? stiffness_from(m_eff, contact_time, restitution) : stiffness;
    case laws::Kind::SpringDashpot:
    case laws::Kind::WaltonBraun:
      return coefficients(m_eff)[0];
    case laws::Kind::Hertz:
      return 1.5 * stiffness;  // dP/d(delta) = 3/2 k sqrt(delta)
  }
  return 0.0;
}

std::array<double, 2> Interaction::friction_stiffness(double m_eff, double r_eff) const {
  const double kn = normal_stiffness(m_eff);
  // Mindlin: k_t / k_n = 4 G* / E* = 2 (1 - nu) / (2 - nu), nu = 0.3
  const double ratio = kind == laws::Kind::Hertz ? 2.0 * 0.7 / 1.7 : 2.0 / 7.0;
  const double kt = tangential_stiffness > 0.0 ? tangential_stiffness : ratio * kn;
  return {kt, 2.25 * kn * rolling_friction * rolling_friction * r_eff * r_eff};
}

Vec3 Wall::offset(double t) const { return direction * (amplitude * std::sin(omega * t + phase)); }
Vec3 Wall::velocity(double t) const { return direction * (amplitude * omega * std::cos(omega * t + phase)); }

Vec3 BodyForce::at(double t) const { return constant + amplitude * std::sin(omega * t + phase); }

}  // namespace fracdem

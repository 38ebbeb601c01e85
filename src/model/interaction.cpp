// Law specs merged and reduced to a law's own keys, and an Interaction's coefficients and time
// scales, each from its law (laws/list.hpp).
#include <cmath>
#include <numbers>

#include "fracdem/model.hpp"
#include "laws/list.hpp"

namespace fracdem {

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
  take(r.overlap, overlap);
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
  namespace key = laws::key;
  LawSpec r = *this;
  const unsigned takes = laws::keys(k);
  const auto keep = [&](auto& field, unsigned param) {
    if (!(takes & param)) field.reset();
  };
  keep(r.alpha, key::kAlpha), keep(r.stiffness, key::kStiffness), keep(r.damping, key::kDamping);
  keep(r.unloading_stiffness, key::kUnloadingStiffness), keep(r.contact_time, key::kContactTime);
  keep(r.restitution, key::kRestitution), keep(r.history, key::kHistory);
  keep(r.history_tolerance, key::kHistoryTolerance), keep(r.overlap, key::kOverlap);
  return r;
}

void Interaction::resolve() {
  resolved_ = laws::visit(kind, [&]<class L>() { return L::coefficients(*this, by_contact_time ? 1.0 : 0.0); });
  per_pair_ = laws::traits(kind).per_pair;
}

std::array<double, 2> Interaction::coefficients(double m_eff, double r_eff) const {
  if (per_pair_) [[unlikely]]
    return laws::visit(kind, [&]<class L>() -> std::array<double, 2> {
      if constexpr (requires { L::pair_coefficients(*this, m_eff, r_eff); })
        return L::pair_coefficients(*this, m_eff, r_eff);
      else
        return resolved_;
    });
  // from (t_c, e) every coefficient is proportional to m_eff: those for m_eff = 1, scaled
  if (by_contact_time) return {m_eff * resolved_[0], m_eff * resolved_[1]};
  return resolved_;
}

double Interaction::implied_contact_time(double m_eff, double speed, double r_eff) const {
  return laws::visit(kind, [&]<class L>() {
    if constexpr (requires { L::implied_contact_time(*this, m_eff, speed, r_eff); })
      return L::implied_contact_time(*this, m_eff, speed, r_eff);
    else
      return L::implied_contact_time(*this, m_eff, speed);
  });
}

double Interaction::normal_stiffness(double m_eff, double r_eff) const {
  return laws::visit(kind, [&]<class L>() {
    if constexpr (requires { L::normal_stiffness(*this, m_eff, r_eff); })
      return L::normal_stiffness(*this, m_eff, r_eff);
    else if constexpr (requires { L::normal_stiffness(*this, m_eff); })
      return L::normal_stiffness(*this, m_eff);
    else
      return coefficients(m_eff)[0];
  });
}

std::array<double, 2> Interaction::friction_stiffness(double m_eff, double r_eff) const {
  const double kn = normal_stiffness(m_eff, r_eff);
  const double ratio = laws::visit(kind, [&]<class L>() {
    if constexpr (requires { L::tangential_ratio(*this); })
      return L::tangential_ratio(*this);
    else
      return laws::traits(kind).tangential_ratio;
  });
  const double kt = tangential_stiffness > 0.0 ? tangential_stiffness : ratio * kn;
  return {kt, 2.25 * kn * rolling_friction * rolling_friction * r_eff * r_eff};
}

double rayleigh_time(double radius, double density, double young, double poisson) {
  const double shear = young / (2.0 * (1.0 + poisson));
  return std::numbers::pi * radius * std::sqrt(density / shear) / (0.1631 * poisson + 0.8766);
}

Vec3 BodyForce::at(double t) const { return constant + amplitude * std::sin(omega * t + phase); }

}  // namespace fracdem

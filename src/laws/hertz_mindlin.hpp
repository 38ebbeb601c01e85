#pragma once
// Hertz-Mindlin from material properties, as LIGGGHTS documents it (pair style gran
// model hertz with tangential history; docs/model.md, "Hertz-Mindlin from materials"): per pair
// the effective Young's and shear moduli E*, G* (from each material's E and nu), the effective
// radius R* and mass m*; P = k delta^(3/2) + c delta^(1/4) delta' with k = 4/3 E* sqrt(R*) and
// c = -2 sqrt(5/6) beta sqrt(2 E* sqrt(R*) m*), beta = ln e / sqrt(ln^2 e + pi^2) (the damping of
// Tsuji et al. 1992, sqrt(S_n m*), S_n = 2 E* sqrt(R* delta)); friction's no-slip spring is
// Mindlin's k_t = 8 G* sqrt(R* delta) with its own damping -2 sqrt(5/6) beta sqrt(k_t m*).
#include "laws/law.hpp"

namespace fracdem::laws {

struct HertzMindlin {
  double k;  // N/m^(3/2)
  double c;  // N s/m^(5/4)

  static constexpr Kind kKind = Kind::HertzMindlin;
  static constexpr const char* kName = "hertz-mindlin";
  static constexpr unsigned kKeys = key::kRestitution;
  static constexpr int kStateSize = 0;
  static constexpr bool kMemory = false, kPeak = false;
  static constexpr bool kStiffening = true, kSpeedDependent = true;
  /// Its coefficients follow from each pair's materials, radii and masses.
  static constexpr bool kPerPair = true;

  static HertzMindlin of(const double* coef) { return {coef[0], coef[1]}; }
  double force(const ForceInput& in) const {
    const double delta = std::max(in.overlap, 0.0), s = std::sqrt(delta);
    return k * delta * s + c * std::sqrt(s) * in.rate;
  }

  /// beta of the damping, from the restitution.
  static double beta(double e) {
    const double le = std::log(e);
    return le / std::sqrt(le * le + std::numbers::pi * std::numbers::pi);
  }
  static Coefficients coefficients(const Interaction&, double) { return {0.0, 0.0}; }  // (per pair: below)
  static Coefficients pair_coefficients(const Interaction& in, double m_eff, double r_eff) {
    const double k = 4.0 / 3.0 * in.young_eff * std::sqrt(r_eff);
    return {k, -2.0 * std::sqrt(5.0 / 6.0) * beta(in.restitution) * std::sqrt(1.5 * k * m_eff)};
  }
  static bool damped(const Coefficients& co) { return co[1] > 0.0; }
  /// The elastic Hertz contact at impact speed v: 3.2181 (m*/k)^(2/5) v^(-1/5) (laws/hertz.hpp).
  static double implied_contact_time(const Interaction& in, double m_eff, double speed, double r_eff) {
    static const double kScale =
        0.8 * std::tgamma(0.4) * std::sqrt(std::numbers::pi) / std::tgamma(0.9) * std::pow(1.25, 0.4);
    return kScale * std::pow(m_eff / pair_coefficients(in, m_eff, r_eff)[0], 0.4) * std::pow(speed, -0.2);
  }
  static double implied_contact_time(const Interaction& in, double m_eff, double speed) {
    return implied_contact_time(in, m_eff, speed, 1.0);
  }
  static double normal_stiffness(const Interaction& in, double m_eff, double r_eff) {
    return 1.5 * pair_coefficients(in, m_eff, r_eff)[0];
  }
  /// Mindlin's k_t / k_n (k_n the slope 3/2 k): 8 G* / (2 E*).
  static double tangential_ratio(const Interaction& in) { return 4.0 * in.shear_eff / in.young_eff; }
  /// Mindlin's tangential damping per delta^(1/4), from the normal one c: c sqrt(4 G* / E*).
  static double tangential_damping(const Interaction& in, double c) {
    return c * 2.0 * std::sqrt(in.shear_eff / in.young_eff);
  }
  static std::optional<BinaryContact> binary_contact(const Interaction&, double, double) { return std::nullopt; }
  static void check(core::Checker& ck, const std::string& where, const LawSpec& ls, Interaction& in, bool) {
    if (ls.restitution) {
      in.restitution = *ls.restitution;
      if (!(in.restitution > 0.0 && in.restitution <= 1.0))
        ck.bad(where + ".restitution", fmt::format("restitution must be in (0, 1], got {}", in.restitution));
    } else {
      in.restitution = 0.0;  // from the materials (model/materials.cpp)
    }
    if (ls.tangential_stiffness || ls.tangential_damping)
      ck.bad(where + (ls.tangential_stiffness ? ".tangential_stiffness" : ".tangential_damping"),
             "hertz-mindlin's tangential spring and damping are Mindlin's, from the materials' young and poisson "
             "and the restitution: remove tangential_stiffness and tangential_damping");
  }
  static std::string describe(const Interaction& in) {
    return fmt::format(" (E* {:.4g} Pa, G* {:.4g} Pa, e {:.4g})", in.young_eff, in.shear_eff, in.restitution);
  }
};

}  // namespace fracdem::laws

#pragma once
// The fractional law (the paper's eq. 5): P = K D^a delta, K = c^a k^(1-a), the Caputo derivative over the
// contact's whole history (fractional/caputo.hpp, kept by the contact table).
#include <limits>
#include <memory>

#include "fractional/calibrate.hpp"
#include "fractional/caputo.hpp"
#include "laws/law.hpp"

namespace fracdem::laws {

struct Fractional {
  double K;  // c^a k^(1-a), N s^a / m

  static constexpr Kind kKind = Kind::Fractional;
  static constexpr const char* kName = "fractional";
  static constexpr unsigned kKeys = key::kAlpha | key::kStiffness | key::kDamping | key::kContactTime |
                                    key::kRestitution | key::kHistory | key::kHistoryTolerance | key::kOverlap;
  static constexpr int kStateSize = 0;   // its memory is a History or a pool slot, not law state
  static constexpr bool kMemory = true;  // the force needs the Caputo derivative
  static constexpr bool kPeak = false;

  static Fractional of(const double* coef) { return {coef[0]}; }
  double force(const ForceInput& in) const { return K * in.caputo; }

  /// {K, 0} for a pair of effective mass m_eff.
  static Coefficients coefficients(const Interaction& in, double m_eff) {
    // calibrated (docs/model.md, "Calibration"): K = m_eff (tau0(a) / t_c)^(2-a)
    if (in.calibrated) return {m_eff * in.calibrated_K, 0.0};
    const auto [k, c] = spring_and_dashpot(in, m_eff);
    return {std::pow(c, in.alpha) * std::pow(k, 1.0 - in.alpha), 0.0};  // the paper's eq. 5
  }
  /// pi (m/K)^(1/(2-a)) is the exact duration at a = 0; for a > 0 contacts last longer
  /// (docs/model.md, "The exact solution": tau0(a) >= pi), so this is the shortest time scale of the law.
  static double implied_contact_time(const Interaction& in, double m_eff, double) {
    return std::numbers::pi * std::pow(m_eff / coefficients(in, m_eff)[0], 1.0 / (2.0 - in.alpha));
  }
  /// The friction defaults scale with the k of (k, c), given or from (t_c, e).
  static double normal_stiffness(const Interaction& in, double m_eff) {
    return in.by_contact_time ? stiffness_from(m_eff, in.contact_time, in.restitution) : in.stiffness;
  }
  static std::optional<BinaryContact> binary_contact(const Interaction& in, double m_eff, double) {
    if (in.no_tension) return std::nullopt;  // it ends where its force vanishes: no closed form
    BinaryContact b;
    if (const auto tau = fractional::scaled_contact_time(in.alpha)) {
      b.restitution = fractional::fractional_restitution(in.alpha);
      b.contact_time = *tau * std::pow(in.coefficients(m_eff)[0] / m_eff, -1.0 / (2.0 - in.alpha));
    }
    return b;
  }
  /// How the interaction's a and K came about (`fracdem check`).
  static std::string describe(const Interaction& in) {
    return fmt::format(" (alpha {:.4f}{})", in.alpha,
                       in.calibrated        ? ", calibrated to the given restitution and contact time"
                       : in.by_contact_time ? ", K from the spring-dashpot's k and c for the given values"
                                            : "");
  }

  /// (k, c) or (t_c, e); a, or its calibration from (t_c, e); the history's tolerance.
  static void check(core::Checker& ck, const std::string& where, const LawSpec& ls, Interaction& in, bool hard) {
    if (check_given(ck, where, ls, in)) check_damping(ck, where, ls, in);
    in.alpha = ls.alpha.value_or(std::numeric_limits<double>::quiet_NaN());
    const bool timed = in.by_contact_time && ls.contact_time && ls.restitution && in.contact_time > 0.0 &&
                       std::isfinite(in.contact_time) && in.restitution > 0.0 && in.restitution <= 1.0;
    if (!ls.alpha && timed && hard && in.restitution < fractional::kMinCalibratedRestitution) {
      in.alpha = 0.0;  // (hard spheres take the restitution as it is: no calibration, nor its range)
    } else if (!ls.alpha && timed) {
      // the restitution picks a (it depends on a alone), the contact time K
      if (in.restitution < fractional::kMinCalibratedRestitution) {
        ck.bad(where + ".restitution", fractional::calibration_range_message(in.restitution));
      } else {
        const auto p = fractional::calibrate_fractional(in.restitution, in.contact_time, 1.0);
        in.calibrated = true;
        in.alpha = p.alpha, in.calibrated_K = p.K;
      }
    } else if (!ls.alpha) {
      ck.bad(where + ".alpha", in.by_contact_time ? "the fractional law needs alpha in [0, 1] (or contact_time and "
                                                    "restitution alone, from which alpha and K are calibrated)"
                                                  : "the fractional law needs alpha in [0, 1]");
    } else if (!(in.alpha >= 0.0 && in.alpha <= 1.0)) {
      ck.bad(where + ".alpha", fmt::format("alpha must be in [0, 1], got {}", in.alpha));
    } else if (in.alpha > 0.0 &&
               (in.by_contact_time ? ls.restitution && *ls.restitution == 1.0 : ls.damping && *ls.damping == 0.0)) {
      ck.bad(where,
             "with alpha > 0 the damping must be positive: K = c^alpha k^(1-alpha) would be 0"
             " (a restitution of 1 gives c = 0)");
    }
    in.overlap = ls.overlap.value_or(Overlap::Normal);
    const double tol = ls.history_tolerance.value_or(fractional::kDefaultHistoryTolerance);
    if (!(tol >= 1e-13 && tol <= 1e-3))
      ck.bad(where + ".history_tolerance", fmt::format("history_tolerance must be in [1e-13, 1e-3], got {}", tol));
  }

  /// The interaction's Caputo operator (its kernel depends on a and the step).
  static void prepare(Interaction& in, const LawSpec& ls, double dt) {
    const fractional::FastOptions fo{.step = dt,
                                     .tolerance = ls.history_tolerance.value_or(fractional::kDefaultHistoryTolerance)};
    in.caputo = std::make_shared<const fractional::Caputo>(in.alpha, ls.history.value_or(fractional::Scheme::Fast), fo);
  }
};

}  // namespace fracdem::laws

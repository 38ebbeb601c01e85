#include "fractional/calibrate.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "fmt/format.h"
#include "fractional/mittag_leffler.hpp"

namespace fracdem::fractional {
namespace {

// x E_{2-a,2}(-x^(2-a)), the overlap at scaled time x for v0 = lambda = 1
double scaled_overlap(double a, double x) { return x * mittag_leffler(2.0 - a, 2.0, -std::pow(x, 2.0 - a)); }

}  // namespace

std::optional<double> scaled_contact_time(double alpha) {
  if (!(alpha >= 0.0 && alpha <= 1.0)) throw std::invalid_argument("alpha must be in [0, 1]");
  // scan past the peak (at x ~ pi/2) for the sign change, then bisect; the ML evaluation is
  // accurate up to x = 100, far beyond where a zero can appear
  const double step = 0.01;
  double lo = 1.0;
  while (lo < 60.0 && scaled_overlap(alpha, lo + step) > 0.0) lo += step;
  if (lo >= 60.0) return std::nullopt;
  double hi = lo + step;
  for (int i = 0; i < 100 && hi - lo > 4e-16 * hi; ++i)
    (scaled_overlap(alpha, 0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

double fractional_restitution(double alpha) {
  const auto tau = scaled_contact_time(alpha);
  if (!tau) return 0.0;
  return -mittag_leffler(2.0 - alpha, 1.0, -std::pow(*tau, 2.0 - alpha));
}

std::string calibration_range_message(double restitution) {
  return fmt::format(
      "a calibrated fractional law reaches restitutions from {} to 1 (alpha from 0.4009 down to 0; at lower "
      "restitutions contacts come close to never ending), got {}: give a restitution in that range, or alpha "
      "and the law's parameters yourself",
      kMinCalibratedRestitution, restitution);
}

FractionalParameters calibrate_fractional(double e, double tc, double m_eff) {
  if (!(e >= kMinCalibratedRestitution && e <= 1.0)) throw std::invalid_argument(calibration_range_message(e));
  if (!(tc > 0.0 && std::isfinite(tc))) throw std::invalid_argument("the contact time must be positive");
  if (!(m_eff > 0.0 && std::isfinite(m_eff))) throw std::invalid_argument("the mass must be positive");
  // e(a) falls from 1 at a = 0 to 0 where the zero disappears: bisect on a
  double lo = 0.0, hi = 0.5;
  if (e < 1.0) {
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (fractional_restitution(mid) > e ? lo : hi) = mid;
    }
  } else {
    hi = 0.0;
  }
  const double a = e < 1.0 ? 0.5 * (lo + hi) : 0.0;
  const auto zero = scaled_contact_time(a);
  if (!zero) throw std::invalid_argument(calibration_range_message(e));  // (not within the range)
  const double tau = *zero;
  FractionalParameters p;
  p.alpha = a;
  p.K = m_eff * std::pow(tau / tc, 2.0 - a);
  // one (k, c) realising K: k of the spring-dashpot with the same (t_c, e), then c from K
  const double pi = std::numbers::pi, le = std::log(e);
  p.stiffness = m_eff * (pi * pi + le * le) / (tc * tc);
  p.damping = a > 0.0 ? std::exp((std::log(p.K) - (1.0 - a) * std::log(p.stiffness)) / a) : 0.0;
  if (a == 0.0) p.stiffness = p.K;
  p.restitution = fractional_restitution(a);
  p.contact_time = tau * std::pow(p.K / m_eff, -1.0 / (2.0 - a));
  return p;
}

FractionalParameters predict_fractional(double alpha, double k, double c, double m_eff) {
  if (!(alpha >= 0.0 && alpha <= 1.0)) throw std::invalid_argument("alpha must be in [0, 1]");
  if (!(k > 0.0) || !(c >= 0.0) || (alpha > 0.0 && !(c > 0.0)))
    throw std::invalid_argument("the stiffness must be positive, and the damping too when alpha > 0");
  if (!(m_eff > 0.0)) throw std::invalid_argument("the mass must be positive");
  FractionalParameters p;
  p.alpha = alpha, p.stiffness = k, p.damping = c;
  p.K = std::pow(c, alpha) * std::pow(k, 1.0 - alpha);
  const auto tau = scaled_contact_time(alpha);
  p.restitution = tau ? -mittag_leffler(2.0 - alpha, 1.0, -std::pow(*tau, 2.0 - alpha)) : 0.0;
  if (tau) p.contact_time = *tau * std::pow(p.K / m_eff, -1.0 / (2.0 - alpha));
  return p;
}

std::string unrepresentable(const FractionalParameters& p) {
  const auto finite = [](double v) { return std::isfinite(v); };
  if (finite(p.alpha) && finite(p.K) && finite(p.stiffness) && finite(p.damping) && p.K > 0.0 && p.stiffness > 0.0 &&
      (!p.contact_time || finite(*p.contact_time)))
    return {};
  return fmt::format(
      "these values are beyond what double precision represents (K = {:g}, stiffness = {:g}, "
      "damping = {:g}): give a contact time and masses of ordinary scales",
      p.K, p.stiffness, p.damping);
}

std::string calibration_problem(const CalibrationRequest& r, const CalibrationNames& n) {
  const bool forward = r.restitution || r.contact_time, reverse = r.alpha || r.stiffness || r.damping;
  if (forward == reverse)
    return fmt::format("give either {} and {}, or {}, {} and {}", n.restitution, n.contact_time, n.alpha, n.stiffness,
                       n.damping);
  if (forward && !(r.restitution && r.contact_time))
    return fmt::format("{} and {} go together", n.restitution, n.contact_time);
  if (reverse && !(r.alpha && r.stiffness && r.damping))
    return fmt::format("{}, {} and {} go together", n.alpha, n.stiffness, n.damping);
  if (!(r.mass > 0.0) || (r.mass2 && !(*r.mass2 > 0.0))) return "masses must be positive (kg)";
  return {};
}

FractionalParameters calibrate(const CalibrationRequest& r, const CalibrationNames& n) {
  if (const std::string why = calibration_problem(r, n); !why.empty()) throw std::invalid_argument(why);
  const double m_eff = r.effective_mass();
  const FractionalParameters p = r.restitution ? calibrate_fractional(*r.restitution, *r.contact_time, m_eff)
                                               : predict_fractional(*r.alpha, *r.stiffness, *r.damping, m_eff);
  if (const std::string why = unrepresentable(p); !why.empty()) throw std::invalid_argument(why);
  return p;
}

}  // namespace fracdem::fractional

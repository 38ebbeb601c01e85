#pragma once
// Calibration of the fractional law through its exact binary-contact solution (docs/model.md, "The exact solution"):
// with lambda = K / m_eff, K = c^a k^(1-a), a contact lasts tau0(a) lambda^(-1/(2-a)) and returns
// e(a) = -E_{2-a,1}(-tau0^(2-a)), where tau0(a) is the first positive zero of
// x E_{2-a,2}(-x^(2-a)). The restitution depends on a alone; past a ~ 0.4 there is no zero and the
// contact never ends (permanent cohesion).
#include <optional>
#include <string>

namespace fracdem::fractional {

/// tau0(a), or nullopt when the overlap never returns to zero.
std::optional<double> scaled_contact_time(double alpha);
/// e(a); 0 when the contact never ends.
double fractional_restitution(double alpha);

struct FractionalParameters {
  double alpha = 0.0;
  double K = 0.0;                      // c^a k^(1-a)
  double stiffness = 0.0;              // one (k, c) pair realising K: k is the spring-dashpot stiffness
  double damping = 0.0;                // for (t_c, e), c then follows from K (0 at alpha = 0)
  double restitution = 0.0;            // 0 when the contact never ends
  std::optional<double> contact_time;  // s; nullopt when it never ends
};

/// The smallest restitution a calibration reaches. e(a) falls to 0 at a_c = 0.40088..., where the
/// overlap's first zero becomes a double root and the contact stops ending; below e ~ 1e-4 the
/// bisection on a meets that root within double precision and cannot tell a contact that ends
/// from one that does not. At 1e-3 the restitution the calibrated law gives is the target to 3e-11.
inline constexpr double kMinCalibratedRestitution = 1e-3;
/// What to say of a restitution outside [kMinCalibratedRestitution, 1].
std::string calibration_range_message(double restitution);

/// a and K giving restitution e in [kMinCalibratedRestitution, 1] and contact time tc > 0 for
/// effective mass m_eff. Throws std::invalid_argument outside those ranges.
FractionalParameters calibrate_fractional(double restitution, double contact_time, double m_eff);
/// The restitution and contact time that (a, k, c) give for m_eff.
FractionalParameters predict_fractional(double alpha, double stiffness, double damping, double m_eff);
/// What to say of parameters beyond what double precision represents (a contact time or masses far
/// from ordinary scales), or empty when they are finite and usable.
std::string unrepresentable(const FractionalParameters& p);

/// A calibration asked for (the CLI's calibrate command, the Python module's calibrate): the
/// forward values (restitution, contact time) or the reverse (alpha, stiffness, damping), for a
/// particle of `mass` on a wall or, with `mass2`, a pair.
struct CalibrationRequest {
  std::optional<double> restitution, contact_time, alpha, stiffness, damping, mass2;
  double mass = 0.0;
  double effective_mass() const { return mass2 ? mass * *mass2 / (mass + *mass2) : mass; }
};
/// How the caller names each value, for the messages ("--contact-time", "contact_time").
struct CalibrationNames {
  const char *restitution, *contact_time, *alpha, *stiffness, *damping;
};
/// What is wrong with a request (a value missing or too many, a mass not positive), or empty.
std::string calibration_problem(const CalibrationRequest& r, const CalibrationNames& n);
/// The parameters a request asks for. Throws std::invalid_argument saying what is wrong
/// (calibration_problem, the ranges of calibrate_fractional and predict_fractional, unrepresentable).
FractionalParameters calibrate(const CalibrationRequest& r, const CalibrationNames& n);

}  // namespace fracdem::fractional

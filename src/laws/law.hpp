#pragma once
// What every contact law has (one file a law beside this one; laws/list.hpp lists them). A law is a
// small value type: the coefficients of one contact pair, and its force from what the engine
// knows of the contact. Its static members are the rest of what the law is: its name as the
// scenario spells it, the keys it takes, the per-contact state it needs, its coefficients from
// (k, c) or (t_c, e) and a pair's effective mass, its checks, and its exact binary contact.
// Physics and checks only: no I/O, no engine state.
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "core/checker.hpp"
#include "fracdem/model.hpp"

namespace fracdem::laws {

/// A law's two coefficients for one pair (Interaction::coefficients), as the contact record keeps them.
using Coefficients = std::array<double, 2>;

/// What the engine knows of a contact when it asks for its force: the overlap (m) and its rate
/// (m/s) in the trial geometry; for a law with kPeak, the largest overlap of the load cycle; for a
/// law with kMemory, the Caputo derivative of the overlap over the contact's history.
struct ForceInput {
  double overlap = 0.0, rate = 0.0;
  double peak = 0.0;
  double caputo = 0.0;
};

/// The scenario's law keys beyond the ones every law takes (`law`, `no_tension` and friction's):
/// a law's kKeys says which it takes. LawSpec holds them as the scenario names them; what each
/// means is the law's own (`stiffness` is the fractional law's and the spring-dashpot's k, Hertz's
/// coefficient of delta^1.5, Walton-Braun's loading k1).
namespace key {
inline constexpr unsigned kAlpha = 1u << 0, kStiffness = 1u << 1, kDamping = 1u << 2, kUnloadingStiffness = 1u << 3,
                          kContactTime = 1u << 4, kRestitution = 1u << 5, kHistory = 1u << 6,
                          kHistoryTolerance = 1u << 7, kOverlap = 1u << 8;
}

/// What one binary contact under an interaction gives, from the law's exact solution.
struct BinaryContact {
  double restitution = 0.0;            // 0 when it never ends
  std::optional<double> contact_time;  // s; nullopt when it never ends
};

// Pournin & Liebling (the paper's ref. [12]): a linear spring-dashpot with contact time tc and
// restitution e for effective mass m (docs/model.md, "k and c from a contact time and a restitution")
inline double stiffness_from(double m, double tc, double e) {
  const double le = std::log(e);
  return m * (std::numbers::pi * std::numbers::pi + le * le) / (tc * tc);
}
inline double damping_from(double m, double tc, double e) { return -2.0 * m * std::log(e) / tc; }

/// The law's k and c as given, or from (t_c, e) for effective mass m_eff.
inline Coefficients spring_and_dashpot(const Interaction& in, double m_eff) {
  if (!in.by_contact_time) return {in.stiffness, in.damping};
  return {stiffness_from(m_eff, in.contact_time, in.restitution), damping_from(m_eff, in.contact_time, in.restitution)};
}

/// (k, c) or (t_c, e), whichever the user gave (the keys `ls` holds are the law's own): fills
/// `in` and names what is missing or out of range. Returns whether the coefficients were given
/// directly; the law then checks its second one (check_damping, or its own). `no_stiffness` is what
/// to say when the stiffness is missing.
bool check_given(core::Checker& ck, const std::string& where, const LawSpec& ls, Interaction& in,
                 const char* no_stiffness = "no stiffness given (or give contact_time and restitution instead)");
/// The damping given directly: present, zero or positive.
void check_damping(core::Checker& ck, const std::string& where, const LawSpec& ls, const Interaction& in,
                   const char* no_damping = "no damping given (or give contact_time and restitution instead)");

}  // namespace fracdem::laws

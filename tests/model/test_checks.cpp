// What compile() refuses of a Spec's numbers and keys (model/check_law.cpp, model/check_step.cpp):
// the rule for law keys, values whose derived quantities double precision cannot hold, the
// calibration's range, and the step against every spring's time scale and every particle's speed.
// Each case names the field the user wrote.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fmt/format.h"
#include "fracdem/simulation.hpp"
#include "fractional/calibrate.hpp"
#include "laws/list.hpp"

namespace fracdem {
namespace {
using namespace fractional;

// two grains in 2-D above a floor, spring-dashpot from (t_c, e), a step of t_c / 100
Spec pair(laws::Kind kind = laws::Kind::SpringDashpot) {
  Spec s;
  s.dimension = 2;
  s.step = 1e-6;
  s.contact.kind = kind;
  s.contact.contact_time = 1e-4;
  s.contact.restitution = 0.9;
  s.walls.push_back({"floor", {0, 0, 0}, {0, 1, 0}, std::nullopt});
  s.particles.push_back({1e-3, 1e-5, "grain", {0.0, 0.002, 0}, {0.0, -0.1, 0}, {}, std::nullopt});
  s.particles.push_back({1e-3, 1e-5, "grain", {0.0, 0.005, 0}, {0.0, -0.2, 0}, {}, std::nullopt});
  return s;
}

bool has(const std::vector<Problem>& list, const std::string& where, const std::string& words) {
  for (const auto& p : list)
    if (p.where == where && p.what.find(words) != std::string::npos) return true;
  return false;
}

std::string all(const std::vector<Problem>& list) {
  std::string out;
  for (const auto& p : list) out += "\n  " + p.where + ": " + p.what;
  return out;
}

void expect_refused(const Spec& s, const std::string& where, const std::string& words) {
  const Compiled c = compile(s);
  EXPECT_TRUE(has(c.problems, where, words)) << "want " << where << ": ..." << words << "...; got" << all(c.problems);
}

// Each law's keys, written out by hand from docs/scenario.md: the law accepts exactly these (with
// valid values) and refuses each of the others with the same message.
TEST(Checks, EachLawTakesItsOwnKeysAndNoOthers) {
  struct Case {
    laws::Kind kind;
    std::vector<std::string> takes;
  };
  const std::vector<Case> cases{
      {laws::Kind::Fractional,
       {"alpha", "stiffness", "damping", "contact_time", "restitution", "history", "history_tolerance", "overlap"}},
      {laws::Kind::SpringDashpot, {"stiffness", "damping", "contact_time", "restitution"}},
      {laws::Kind::Hertz, {"stiffness", "damping"}},
      {laws::Kind::WaltonBraun, {"stiffness", "unloading_stiffness", "contact_time", "restitution"}}};
  const std::vector<std::string> keys{"alpha",        "stiffness",   "damping", "unloading_stiffness",
                                      "contact_time", "restitution", "history", "history_tolerance",
                                      "overlap"};
  for (const auto& c : cases)
    for (const auto& key : keys) {
      Spec s = pair(c.kind);
      LawSpec& l = s.contact;
      l.contact_time.reset(), l.restitution.reset();
      // a valid law of this kind, by (k, c) (Hertz: N/m^1.5)
      l.stiffness = c.kind == laws::Kind::Hertz ? 3e6 : 4e3;
      if (c.kind == laws::Kind::WaltonBraun)
        l.unloading_stiffness = 5e3;
      else
        l.damping = 0.01;
      if (c.kind == laws::Kind::Fractional) l.alpha = 0.2;
      ASSERT_TRUE(compile(s).ok()) << laws::name(c.kind) << all(compile(s).problems);
      // the key added (where the law has it already, the case is the base one)
      if (key == "alpha") l.alpha = 0.3;
      if (key == "stiffness") l.stiffness = l.stiffness.value_or(4e3);
      if (key == "damping") l.damping = 0.02;
      if (key == "unloading_stiffness") l.unloading_stiffness = 6e3;
      if (key == "contact_time" || key == "restitution") {
        l.stiffness.reset(), l.damping.reset(), l.unloading_stiffness.reset();
        l.contact_time = 1e-4, l.restitution = 0.9;
      }
      if (key == "history") l.history = fractional::Scheme::DirectL1;
      if (key == "history_tolerance") l.history_tolerance = 1e-8;
      if (key == "overlap") l.overlap = Overlap::Vector;
      const bool takes = std::find(c.takes.begin(), c.takes.end(), key) != c.takes.end();
      const Compiled out = compile(s);
      const std::string refusal = key + " is not a parameter of the " + laws::name(c.kind) + " law";
      if (takes)
        EXPECT_TRUE(out.ok()) << laws::name(c.kind) << " " << key << all(out.problems);
      else
        EXPECT_TRUE(has(out.problems, "contact." + key, refusal))
            << laws::name(c.kind) << " " << key << all(out.problems);
    }
}

TEST(Checks, AnInteractionThatChangesTheLawInheritsOnlyItsKeys) {
  // the default's damping is spring-dashpot's: a walton-braun override does not take it, and does
  // not inherit it either (no problem at the interaction for a key it did not write)
  Spec s = pair();
  s.contact.contact_time.reset(), s.contact.restitution.reset();
  s.contact.stiffness = 4e3, s.contact.damping = 0.01;
  InteractionSpec is;
  is.between = {"grain", "floor"};
  is.law.kind = laws::Kind::WaltonBraun;
  is.law.stiffness = 4e3, is.law.unloading_stiffness = 5e3;
  s.interactions.push_back(is);
  EXPECT_TRUE(compile(s).ok()) << all(compile(s).problems);
  s.interactions[0].law.damping = 0.3;  // written there: refused there
  expect_refused(s, "interactions[0].damping", "damping is not a parameter of the walton-braun law");
}

TEST(Checks, KeysTheRunCannotUseAreRefused) {
  Spec s = pair();
  s.dimension = 1;
  for (auto& p : s.particles) p.position = {p.position.y, 0, 0}, p.velocity = {p.velocity.y, 0, 0};
  s.walls[0].normal = {1, 0, 0};
  ASSERT_TRUE(compile(s).ok()) << all(compile(s).problems);
  s.contact.friction = 0.5;
  expect_refused(s, "contact.friction", "in 1-D nothing slides or rolls");
  s.contact.friction = 0.0;  // "off" is allowed
  EXPECT_TRUE(compile(s).ok());
  s.contact.rolling_friction = 0.1;
  expect_refused(s, "contact.rolling_friction", "in 1-D nothing slides or rolls");
  // the event-driven integrator's collisions take restitution and contact_time only
  s = pair(laws::Kind::Fractional);
  s.integrator = IntegratorKind::EventDriven;
  s.contact.alpha = 0.2;
  expect_refused(s, "contact.alpha", "the event-driven integrator's collisions take restitution and contact_time");
  s.contact.alpha.reset();
  s.contact.history = fractional::Scheme::Fast;
  expect_refused(s, "contact.history", "the event-driven integrator's collisions take restitution and contact_time");
  s.contact.history.reset();
  s.contact.overlap = Overlap::Vector;
  expect_refused(s, "contact.overlap", "the event-driven integrator's collisions take restitution and contact_time");
  s.contact.overlap.reset();
  EXPECT_TRUE(compile(s).ok()) << all(compile(s).problems);
}

TEST(Checks, DerivedQuantitiesBeyondDoublePrecisionNameTheKey) {
  Spec s = pair();
  s.contact.friction = 0.5, s.contact.rolling_friction = 1e300;  // k_r = 2.25 k mu_r^2 R^2 overflows
  expect_refused(s, "contact.rolling_friction", "beyond what double precision holds");
  s = pair();
  s.particles[0].mass = 1e-320;  // a subnormal mass: 1 / m is infinite
  expect_refused(s, "particles[0].mass", "beyond what double precision computes with");
  // masses from a density: infinite, and zero
  s = pair();
  s.materials = {{"grain", 1175.0}};
  for (auto& p : s.particles) p.mass.reset();
  ASSERT_TRUE(compile(s).ok()) << all(compile(s).problems);
  s.particles[1].radius = 1e200, s.particles[1].position = {0, 3e200, 0};
  expect_refused(s, "particles[1].radius", "gives a mass of inf kg");
  s.particles[1].radius = 1e-110, s.particles[1].position = {0, 0.005, 0};
  expect_refused(s, "particles[1].radius", "gives a mass of 0 kg");
  // a radius whose billionth (the default event tolerance) underflows: named at the radius
  s = pair();
  s.particles[0].radius = 5e-324;
  const Compiled c = compile(s);
  EXPECT_TRUE(has(c.problems, "particles[0].radius", "too small for double precision")) << all(c.problems);
  EXPECT_FALSE(has(c.problems, "event_tolerance", "")) << "names a key the user did not write";
  // a kinetic energy that overflows
  s = pair();
  s.particles[0].mass = 1e10, s.particles[0].velocity = {0, -1e150, 0};
  expect_refused(s, "particles[0].velocity", "kinetic energy beyond double precision");
}

TEST(Checks, CalibrationRefusesRestitutionsOutOfReach) {
  // e(a) reaches 0 at a_c: calibrations below 1e-3 are refused, with the range
  for (const double e : {1e-5, 5e-324, 9.99e-4}) {
    Spec s = pair(laws::Kind::Fractional);
    s.contact.restitution = e;
    expect_refused(s, "contact.restitution", "reaches restitutions from 0.001 to 1");
    EXPECT_THROW(calibrate_fractional(e, 1e-4, 1e-5), std::invalid_argument);
  }
  // the lower end works, and meets its target
  const FractionalParameters p = calibrate_fractional(kMinCalibratedRestitution, 1e-4, 1e-5);
  // (its restitution from the exact solution at the calibrated a, not the target copied)
  EXPECT_NEAR(fractional_restitution(p.alpha), 1e-3, 1e-9);
  Spec s = pair(laws::Kind::Fractional);
  s.contact.restitution = 1e-3;
  s.step = 1e-7;  // (the calibrated K is stiffer than the spring-dashpot's at this e)
  EXPECT_TRUE(compile(s).ok()) << all(compile(s).problems);
}

TEST(Checks, TheStepIsJudgedAgainstTheRollingAndTangentialSprings) {
  // equal spheres: the rolling spring's half period pi sqrt(I_eff / k_r) is t_0 sqrt(I_eff / (m_eff 2.25
  // mu_r^2 R_eff^2)) = t_0 sqrt(0.2 m r^2 / (m/2 2.25 mu_r^2 r^2/4)) = t_0 0.843 / mu_r (I = 2/5 m r^2
  // in 3-D), t_0 = pi sqrt(m_eff / k_n) the normal spring's undamped half period
  Spec s = pair();
  s.dimension = 3;
  s.step = 2e-6;  // t_n / 50
  s.walls.clear();
  s.contact.friction = 0.5, s.contact.rolling_friction = 0.2;  // t_r = 4.2 t_n: fine
  EXPECT_TRUE(compile(s).ok()) << all(compile(s).problems);
  EXPECT_TRUE(compile(s).warnings.empty()) << all(compile(s).warnings);
  const double mu_r = 20.0;  // t_r = 0.0421 t_0 = 4.2 us: the step is half of it
  s.contact.rolling_friction = mu_r;
  // t_0 = pi sqrt(m_eff / k_n), k_n = m_eff (pi^2 + ln^2 e) / t_c^2 (the spring-dashpot from t_c, e)
  const double t_0 = std::numbers::pi * 1e-4 / std::sqrt(std::pow(std::numbers::pi, 2) + std::pow(std::log(0.9), 2));
  const double t_r = t_0 * std::sqrt(0.2 * 8.0 / 2.25) / mu_r;
  const Compiled c = compile(s);
  ASSERT_TRUE(has(c.problems, "time.step", "above a tenth of the rolling spring's time")) << all(c.problems);
  for (const auto& p : c.problems) {
    if (p.what.find("rolling") == std::string::npos) continue;
    EXPECT_NE(p.what.find(fmt::format("({:.4g} s", t_r)), std::string::npos) << p.what << " (want " << t_r << " s)";
  }
  // a tangential spring 100 times the default's: its time is a tenth of the normal one's
  s.contact.rolling_friction = 0.0;
  const double m_eff = 0.5e-5, kn = m_eff * (std::pow(std::numbers::pi, 2) + std::pow(std::log(0.9), 2)) / 1e-8;
  s.contact.tangential_stiffness = 100.0 * (2.0 / 7.0) * kn;
  expect_refused(s, "time.step", "above a tenth of the tangential spring's time");
}

TEST(Checks, TheFastestParticleMustNotCrossItsRadiusInAStep) {
  Spec s = pair();
  s.particles[1].velocity = {0, -2000.0, 0};  // 2 mm per step: more than its radius
  expect_refused(s, "time.step", "particle 1 moves 0.002 m in one step (2000 m/s for 1e-06 s), more than the radius");
  s.particles[1].velocity = {0, -150.0, 0};  // 0.15 mm: more than half the skin (0.2 r_max)
  expect_refused(s, "time.step", "more than half the neighbour skin");
  s.skin = 1e-3;  // with a larger skin: a warning, beyond a tenth of the radius
  const Compiled c = compile(s);
  EXPECT_TRUE(c.ok()) << all(c.problems);
  EXPECT_TRUE(has(c.warnings, "time.step", "more than a tenth of the radius")) << all(c.warnings);
}

TEST(Checks, OnePassReportsTheGeometryAndTheStep) {
  Spec s = pair();
  s.particles[1].position = {0.0, 0.0025, 0};  // overlapping particle 0
  s.step = 1e-4;                               // and a step as long as the contact
  const Compiled c = compile(s);
  EXPECT_TRUE(has(c.problems, "particles[1].position", "overlap")) << all(c.problems);
  EXPECT_TRUE(has(c.problems, "time.step", "above a tenth")) << all(c.problems);
  // and a law's problem beside the geometry's
  s.step = 1e-6;
  s.contact.restitution = 1.5;
  const Compiled d = compile(s);
  EXPECT_TRUE(has(d.problems, "particles[1].position", "overlap")) << all(d.problems);
  EXPECT_TRUE(has(d.problems, "contact.restitution", "restitution must be in (0, 1]")) << all(d.problems);
}

}  // namespace
}  // namespace fracdem

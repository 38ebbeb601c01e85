// Materials for Hertz-Mindlin: their moduli checked, and a pair's effective moduli (docs/model.md,
// "Hertz-Mindlin from materials").
#include "model/checker.hpp"

namespace fracdem::model {

void check_material(Checker& ck, const MaterialSpec& ms) {
  const std::string where = "materials." + ms.name;
  if (ms.young && !(*ms.young > 0.0 && std::isfinite(*ms.young)))
    ck.bad(where + ".young", fmt::format("Young's modulus must be positive (Pa), got {}", *ms.young));
  if (ms.poisson && !(*ms.poisson > -1.0 && *ms.poisson < 0.5))
    ck.bad(where + ".poisson", fmt::format("Poisson's ratio must be in (-1, 0.5), got {}", *ms.poisson));
  if (ms.restitution && !(*ms.restitution > 0.0 && *ms.restitution <= 1.0))
    ck.bad(where + ".restitution", fmt::format("restitution must be in (0, 1], got {}", *ms.restitution));
  if (ms.friction && !(*ms.friction >= 0.0 && std::isfinite(*ms.friction)))
    ck.bad(where + ".friction", fmt::format("friction must be zero or positive, got {}", *ms.friction));
}

namespace {

// the mean of what the two materials give (one of them: its own)
std::optional<double> mean(const std::optional<double>& a, const std::optional<double>& b) {
  if (a && b) return 0.5 * (*a + *b);
  return a ? a : b;
}

}  // namespace

void material_pair(Checker& ck, const MaterialSpec& a, const MaterialSpec& b, const LawSpec& own, Interaction& in) {
  const auto moduli = [&](const MaterialSpec& s) {
    if (!s.young || !s.poisson)
      ck.bad("materials." + s.name,
             fmt::format("the hertz-mindlin law takes its stiffness from the materials: give material '{}' young "
                         "(Pa) and poisson",
                         s.name));
  };
  moduli(a);
  if (b.name != a.name) moduli(b);
  const double Ea = a.young.value_or(1.0), na = a.poisson.value_or(0.0);
  const double Eb = b.young.value_or(1.0), nb = b.poisson.value_or(0.0);
  in.young_eff = 1.0 / ((1.0 - na * na) / Ea + (1.0 - nb * nb) / Eb);
  in.shear_eff = 1.0 / (2.0 * (2.0 - na) * (1.0 + na) / Ea + 2.0 * (2.0 - nb) * (1.0 + nb) / Eb);
  if (!own.restitution) {
    if (const auto e = mean(a.restitution, b.restitution))
      in.restitution = *e;
    else
      ck.bad("materials." + a.name,
             fmt::format("the hertz-mindlin law's {}-{} contacts have no restitution: give the materials' "
                         "restitution, or the law's",
                         a.name, b.name));
  }
  if (!own.friction)
    if (const auto mu = mean(a.friction, b.friction)) in.friction = *mu;
}

}  // namespace fracdem::model

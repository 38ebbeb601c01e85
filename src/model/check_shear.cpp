// domain.shear: Lees-Edwards shear (docs/model.md, "Lees-Edwards shear").
#include <cmath>

#include "fmt/core.h"
#include "model/checker.hpp"

namespace fracdem::model {

void check_shear(Checker& ck, Model& m, const ShearSpec& s) {
  const char* names = "xyz";
  const std::string where = "domain.shear";
  bool ok = true;
  const auto bad = [&](const std::string& at, const std::string& what) { ck.bad(at, what), ok = false; };
  if (m.dim < 2) return bad(where, "Lees-Edwards shear needs two axes (dimension 2 or 3)");
  if (!std::isfinite(s.rate)) bad(where + ".rate", fmt::format("the shear rate (1/s) must be finite, got {}", s.rate));
  for (const auto& [key, axis] : {std::pair{"flow", s.flow}, std::pair{"gradient", s.gradient}}) {
    if (axis >= m.dim)
      bad(where + "." + key, fmt::format("axis {} is beyond dimension {}", names[axis], m.dim));
    else if (!m.domain.periodic[axis])
      bad(where + "." + key,
          fmt::format("the {} axis {} must be periodic (domain.periodic) for Lees-Edwards shear", key, names[axis]));
  }
  if (s.flow == s.gradient)
    bad(where + ".gradient", fmt::format("the gradient axis must differ from the flow axis {}", names[s.flow]));
  if (m.integrator == IntegratorKind::EventDriven)
    bad(where, "the event-driven integrator does not run Lees-Edwards shear; use integrator verlet or rk4");
  if (!ok) return;
  m.domain.shear = {.flow = s.flow, .gradient = s.gradient, .rate = s.rate};
  // the images slide by speed dt a step; the neighbour list's skin must cover it with room to spare
  const double slide = std::abs(s.rate) * (m.domain.upper[s.gradient] - m.domain.lower[s.gradient]) * m.dt;
  if (m.skin > 0.0 && !(slide < 0.25 * m.skin))
    ck.bad(where + ".rate",
           fmt::format("the images through the {} faces slide {:.3g} m a step, more than a quarter of the skin "
                       "({:.3g} m): a smaller step or rate, or a larger neighbor.skin",
                       names[s.gradient], slide, m.skin));
}

void shear_profile(const Model& m, const ShearSpec& s, Particles& ps) {
  if (!m.domain.shear.on() || !s.profile) return;
  const int f = m.domain.shear.flow, g = m.domain.shear.gradient;
  const double middle = 0.5 * (m.domain.lower[g] + m.domain.upper[g]);
  for (std::size_t i = 0; i < ps.size(); ++i) ps.v[i][f] += m.domain.shear.rate * (ps.x[i][g] - middle);
}

}  // namespace fracdem::model

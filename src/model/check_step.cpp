// What the numbers of a scenario imply, checked before anything runs (model/checker.hpp): the
// laws' coefficients for the masses present, the step against every contact spring's time scale,
// the distance the fastest particle moves in a step, and the event-driven integrator's limits.
#include <algorithm>
#include <limits>
#include <numbers>

#include "laws/list.hpp"
#include "model/checker.hpp"

namespace fracdem::model {
namespace {

// A contact between the lightest (and smallest) particles of two materials, or of one material
// and a wall (infinitely heavy and flat).
struct Pair {
  std::int32_t law;
  std::int32_t a, b;           // the materials (b = -1 for a wall)
  double m_eff, r_eff, i_eff;  // kg, m, kg m^2
  double tangential_mass;      // the contact point's effective mass for sliding, kg
  std::string label;           // "grain-grain contacts", "grain on wall 'floor'"
};

std::string law_path(const Model& m, std::int32_t law) {
  const std::int32_t o = m.interactions[law].origin;
  return o == 0 ? "contact" : fmt::format("interactions[{}]", o - 1);
}

// every pair of materials present (at the start or poured in) and every material-wall pair
template <class F>
void each_pair(const Model& m, const Present& present, F&& f) {
  const std::vector<double>&lightest = present.lightest, &smallest = present.smallest, &inertia = present.least_inertia;
  const std::size_t nm = m.material_names.size(), nw = m.walls.size();
  for (std::size_t a = 0; a < nm; ++a) {
    if (!std::isfinite(lightest[a])) continue;
    const double ma = lightest[a], ra = smallest[a], ia = inertia[a];
    for (std::size_t b = a; b < nm; ++b) {
      if (!std::isfinite(lightest[b]) || (a == b && present.count[a] < 2)) continue;
      const double mb = lightest[b], rb = smallest[b], ib = inertia[b];
      f(Pair{m.pair_law[a * nm + b], static_cast<std::int32_t>(a), static_cast<std::int32_t>(b), ma * mb / (ma + mb),
             ra * rb / (ra + rb), ia * ib / (ia + ib), 1.0 / (1.0 / ma + 1.0 / mb + ra * ra / ia + rb * rb / ib),
             fmt::format("{}-{} contacts", m.material_names[a], m.material_names[b])});
    }
    for (std::size_t w = 0; w < nw; ++w)
      f(Pair{m.wall_law[a * nw + w], static_cast<std::int32_t>(a), -1, ma, ra, ia, 1.0 / (1.0 / ma + ra * ra / ia),
             fmt::format("{} on wall '{}'", m.material_names[a], m.walls[w].name)});
  }
}

// Hertz-Mindlin's step against the Rayleigh time of its smallest particles (the time a surface
// wave takes across a particle): above 30% of it the contacts' load cannot spread through the
// packing as it would; 20% or less is the usual choice.
void check_rayleigh(Checker& ck, const Model& m, const Present& present) {
  for (std::size_t a = 0; a < m.material_names.size(); ++a) {
    const MaterialSpec& ms = m.material_props[a];
    const bool used = std::any_of(m.interactions.begin(), m.interactions.end(), [&](const Interaction& in) {
      return laws::traits(in.kind).per_pair && in.young_eff > 0.0;
    });
    if (!used || !ms.young || !ms.poisson || !std::isfinite(present.smallest[a])) continue;
    const double r = present.smallest[a];
    const double rho = m.material_density[a] > 0.0 ? m.material_density[a]
                                                   : present.lightest[a] / (4.0 / 3.0 * std::numbers::pi * r * r * r);
    const double tr = rayleigh_time(r, rho, *ms.young, *ms.poisson);
    if (m.dt > 0.3 * tr)
      ck.bad("time.step", fmt::format("the step {:.4g} s is above 30% of the Rayleigh time {:.4g} s of material "
                                      "'{}' (radius {:.4g} m): a step of at most {:.2g} s is needed, {:.2g} s or "
                                      "less is recommended",
                                      m.dt, tr, m.material_names[a], r, round_down(0.3 * tr), round_down(0.2 * tr)));
    else if (m.dt > 0.2 * tr)
      ck.warn("time.step", fmt::format("the step {:.4g} s is above 20% of the Rayleigh time {:.4g} s of material "
                                       "'{}'",
                                       m.dt, tr, m.material_names[a]));
  }
}

// the key that sets a law's coefficients
std::string coefficient_key(const Interaction& in) { return in.by_contact_time ? "contact_time" : "stiffness"; }

// How far the fastest particles move in one step (said at the step, which the integrator gives
// its meaning): more than their radius, they could pass through a particle without touching it;
// more than half the neighbour list's skin, contacts could be missed (the run would stop at its
// first step); more than a tenth of the radius, a contact's begin is located in a step that covers
// much of its approach.
void check_travel(Checker& ck, const Model& m, const Particles& ps) {
  struct Mover {
    std::string who;
    bool plural;
    double radius, speed;
  };
  std::vector<Mover> movers;
  for (std::size_t i = 0; i < ps.size(); ++i)
    movers.push_back({fmt::format("particle {}", i), false, ps.radius[i], norm(ps.v[i])});
  for (std::size_t k = 0; k < m.inserters.size(); ++k)
    movers.push_back(
        {fmt::format("insert[{}]'s particles", k), true, m.inserters[k].radius_min, norm(m.inserters[k].velocity)});
  constexpr std::size_t kNamed = 10;
  std::size_t refused = 0, warned = 0;
  for (const Mover& v : movers) {
    const double travel = v.speed * m.dt, half_skin = 0.5 * m.skin, limit = std::min(v.radius, half_skin);
    if (travel > limit) {
      if (++refused <= kNamed)
        ck.bad("time.step",
               fmt::format("{} {} {:.4g} m in one step ({:.4g} m/s for {:.4g} s), more than {}; a step of at "
                           "most {:.2g} s{}",
                           v.who, v.plural ? "move" : "moves", travel, v.speed, m.dt,
                           travel > v.radius
                               ? fmt::format("the radius ({:.4g} m): {} could pass through a particle "
                                             "without touching it",
                                             v.radius, v.plural ? "they" : "it")
                               : fmt::format("half the neighbour skin ({:.4g} m): contacts could be missed", half_skin),
                           round_down(limit / v.speed), travel <= v.radius ? ", or a larger neighbor.skin" : ""));
    } else if (travel > 0.1 * v.radius && ++warned <= kNamed) {
      ck.warn("time.step",
              fmt::format("{} {} {:.4g} m in one step, more than a tenth of the radius {:.4g} m: contacts "
                          "begin late in their approach ({:.2g} s or less is recommended)",
                          v.who, v.plural ? "move" : "moves", travel, v.radius, round_down(0.1 * v.radius / v.speed)));
    }
  }
  if (refused > kNamed)
    ck.bad("time.step",
           fmt::format("{} more particles move too far in one step ({} in all)", refused - kNamed, refused));
  if (warned > kNamed)
    ck.warn("time.step",
            fmt::format("{} more particles move more than a tenth of their radius in one step", warned - kNamed));
}

}  // namespace

double round_down(double v) {
  if (!(v > 0.0) || !std::isfinite(v)) return v;
  const double unit = std::pow(10.0, std::floor(std::log10(v)) - 1.0);
  return std::floor(v / unit * (1.0 + 1e-12)) * unit;
}

void check_mass(Checker& ck, const MassPaths& at, const std::string& who, double radius, double mass,
                double from_density, const Vec3& velocity, const Vec3& gravity) {
  if (!(radius > 0.0 && std::isfinite(radius))) return;  // (said already)
  if (!usable(mass)) {
    if (from_density > 0.0)
      ck.bad(at.radius, fmt::format("{}: a radius of {} m at the density {} kg/m^3 gives a mass of {:.4g} kg, beyond "
                                    "what double precision computes with (kg and m of ordinary scales, or a mass "
                                    "given)",
                                    who, radius, from_density, mass));
    else
      ck.bad(at.mass, fmt::format("{}: a mass of {} kg is beyond what double precision computes with (its inverse is "
                                  "{:.4g}); give the mass in kg at an ordinary scale",
                                  who, mass, 1.0 / mass));
    return;
  }
  const double kinetic = 0.5 * mass * dot(velocity, velocity), weight = mass * norm(gravity);
  if (!std::isfinite(kinetic))
    ck.bad(at.velocity,
           fmt::format("{}: a speed of {:.4g} m/s at {:.4g} kg is a kinetic energy beyond double precision", who,
                       norm(velocity), mass));
  if (!std::isfinite(weight))
    ck.bad(at.mass, fmt::format("{}: its weight ({:.4g} kg under gravity) is beyond double precision", who, mass));
}

void check_coefficients(Checker& ck, const Model& m, const Present& present) {
  each_pair(m, present, [&](const Pair& p) {
    const Interaction& in = m.interactions[p.law];
    const std::string where = law_path(m, p.law);
    const auto co = in.coefficients(p.m_eff, p.r_eff);
    if (!laws::usable(in.kind, co))
      ck.bad(where + "." + coefficient_key(in),
             fmt::format("for {} (m_eff {:.4g} kg) the {} law's coefficients come to {:.4g} and {:.4g}, beyond what "
                         "double precision holds: give parameters and masses of ordinary scales",
                         p.label, p.m_eff, laws::name(in.kind), co[0], co[1]));
    if (!in.has_friction()) return;
    const auto fs = in.friction_stiffness(p.m_eff, p.r_eff);
    if (in.friction > 0.0 && !usable(fs[0]))
      ck.bad(where + (in.tangential_stiffness > 0.0 ? ".tangential_stiffness" : ".friction"),
             fmt::format("for {} the tangential stiffness comes to {:.4g}, beyond what double precision holds", p.label,
                         fs[0]));
    if (in.rolling_friction > 0.0 && !usable(fs[1]))
      ck.bad(where + ".rolling_friction",
             fmt::format("for {} rolling_friction {} gives a rolling stiffness of {:.4g} N m/rad (2.25 k mu_r^2 "
                         "R_eff^2, R_eff = {:.4g} m), beyond what double precision holds",
                         p.label, in.rolling_friction, fs[1], p.r_eff));
  });
}

void check_step(Checker& ck, const Model& m, const Particles& ps, const Present& present) {
  // the impact speed Hertz's contact time depends on: twice the fastest particle, plus a fall
  // across the domain
  double vmax = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) vmax = std::max(vmax, norm(ps.v[i]));
  for (const auto& in : m.inserters) vmax = std::max(vmax, norm(in.velocity));
  const double extent = m.domain.bounded ? norm(m.domain.length()) : 0.0;
  const double speed = std::max(2.0 * vmax + std::sqrt(2.0 * norm(m.gravity) * extent), 1e-3);
  // hard spheres collide in no time: their step is only how often frames are written and partner
  // lists renewed
  if (m.integrator != IntegratorKind::EventDriven) {
    each_pair(m, present, [&](const Pair& p) {
      const Interaction& in = m.interactions[p.law];
      const std::string where = law_path(m, p.law);
      // the normal spring's time, and the tangential and rolling springs' half periods: with the
      // default tangential stiffness the sliding one is the normal one's (2/7 k on 2/7 m_eff)
      const double tn = in.implied_contact_time(p.m_eff, speed, p.r_eff);
      struct Scale {
        double t;
        std::string what, key;
      };
      std::vector<Scale> scales{{tn, "shortest contact time", where + "." + coefficient_key(in)}};
      if (in.has_friction() && std::isfinite(tn) && tn > 0.0) {
        // a linear spring k on an inertia M swings for pi sqrt(M / k): the sliding spring on the
        // contact point's effective mass, the rolling one on the pair's rotational inertia. Hertz's
        // springs grow as sqrt(delta), as its normal one does: their times are the normal one's
        // scaled by the stiffness and inertia ratios
        const double kn = in.normal_stiffness(p.m_eff, p.r_eff);
        const auto fs = in.friction_stiffness(p.m_eff, p.r_eff);
        const bool hertz = laws::traits(in.kind).stiffening;
        const auto swing = [&](double inertia, double k) {
          return hertz ? tn * std::sqrt(inertia / p.m_eff * kn / k) : std::numbers::pi * std::sqrt(inertia / k);
        };
        if (in.friction > 0.0)
          scales.push_back({swing(p.tangential_mass, fs[0]), "tangential spring's time",
                            where + (in.tangential_stiffness > 0.0 ? ".tangential_stiffness" : ".friction")});
        if (in.rolling_friction > 0.0)
          scales.push_back({swing(p.i_eff, fs[1]), "rolling spring's time", where + ".rolling_friction"});
      }
      for (const Scale& s : scales) {
        if (!(s.t > 0.0 && std::isfinite(s.t))) {
          ck.bad(s.key, fmt::format("the {} law's {} for {} comes to {:.4g} s: give parameters and masses of "
                                    "ordinary scales",
                                    where, s.what, p.label, s.t));
        } else if (m.dt > s.t / 10.0) {
          ck.bad("time.step",
                 fmt::format("the step {:.4g} s is above a tenth of the {} the {} law implies ({:.4g} s "
                             "for {}): a step of at most {:.2g} s is needed, {:.2g} s or less is "
                             "recommended",
                             m.dt, s.what, where, s.t, p.label, round_down(s.t / 10.0), round_down(s.t / 50.0)));
        } else if (m.dt > s.t / 50.0 && &s == &scales.front()) {
          // (the accuracy of a contact is its normal spring's: the tangential and rolling springs,
          // which slip at their limits, are held to the stability bound alone)
          ck.warn("time.step", fmt::format("the step {:.4g} s is above a fiftieth of the {} {:.4g} s ({}); accuracy "
                                           "suffers ({:.2g} s or less is recommended)",
                                           m.dt, s.what, s.t, p.label, round_down(s.t / 50.0)));
        }
      }
    });
    check_rayleigh(ck, m, present);
    check_travel(ck, m, ps);
  }
}

// what of the model hard spheres keep: each interaction's restitution, and its contact time as
// the TC rule's
void check_hard_spheres(Checker& ck, const Spec& spec, const Model& m, Particles& ps) {
  bool friction = false;
  for (std::size_t k = 0; k < m.interactions.size(); ++k) {
    const Interaction& in = m.interactions[k];
    friction = friction || in.has_friction();
    const std::string where = k == 0 ? "contact" : fmt::format("interactions[{}]", k - 1);
    if (!in.by_contact_time)
      ck.bad(where,
             "the event-driven integrator takes each interaction's restitution (the collisions') and "
             "contact_time (the TC rule's: a collision within it of the particle's last one is elastic): give "
             "both, not stiffness and damping");
    if (in.has_friction())
      ck.bad(where, "the event-driven integrator's collisions are frictionless: remove friction and rolling_friction");
  }
  if (m.rotation && !friction)  // (rotation that friction asks for is named with the friction)
    ck.bad("particles", "the event-driven integrator's particles do not rotate: remove angular_velocity and inertia");
  for (std::size_t w = 0; w < m.walls.size(); ++w) {
    const Wall& wl = m.walls[w];
    if (wl.amplitude > 0.0 && wl.omega > 0.0)
      ck.bad(fmt::format("walls[{}].vibration", wl.group),
             "the event-driven integrator's walls stand still: remove vibration");
    else if (wl.moves())
      ck.bad(fmt::format("walls[{}]", wl.group),
             "the event-driven integrator's walls stand still: remove velocity, rotation and servo");
    if (wl.kind != WallKind::Plane)
      ck.bad(fmt::format("walls[{}]", wl.group), "the event-driven integrator's walls are planes (point and normal)");
  }
  if (!spec.body_forces.empty())
    ck.bad("body_forces", "the event-driven integrator takes gravity only: remove body_forces");
  ps.hard = true;
  ps.collided.assign(ps.size(), -std::numeric_limits<double>::infinity());
}

}  // namespace fracdem::model

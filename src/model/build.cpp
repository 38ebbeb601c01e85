// Spec -> Model + initial particles (model/build.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>

#include "core/hash.hpp"
#include "core/nearest.hpp"
#include "fmt/core.h"
#include "fractional/caputo.hpp"
#include "laws/list.hpp"
#include "model/checker.hpp"
#include "neighbor/list.hpp"
#include "walls/mesh.hpp"

namespace fracdem::model {

double sphere_mass(double radius, double density) {
  return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

double solid_inertia(int dim, double mass, double radius) { return (dim == 2 ? 0.5 : 0.4) * mass * radius * radius; }

namespace {

constexpr double kPi = std::numbers::pi;

// where the smallest radius was given (the explicit particles, then the inserters)
std::string smallest_radius_path(const Spec& spec) {
  std::string where = "particles";
  double r = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < spec.particles.size(); ++i)
    if (spec.particles[i].radius > 0.0 && spec.particles[i].radius < r)
      r = spec.particles[i].radius, where = fmt::format("particles[{}].radius", i);
  for (std::size_t k = 0; k < spec.inserts.size(); ++k)
    if (spec.inserts[k].radius_min > 0.0 && spec.inserts[k].radius_min < r)
      r = spec.inserts[k].radius_min, where = fmt::format("insert[{}].particle.radius", k);
  return where;
}

// the largest coordinate the scenario gives (positions, walls, the domain, insert regions), m, and
// where it is given
std::pair<double, std::string> coordinate_scale(const Spec& spec) {
  double far = 0.0;
  std::string where = "particles";
  const auto see = [&](const Vec3& v, const std::string& at) {
    for (int k = 0; k < 3; ++k)
      if (std::isfinite(v[k]) && std::abs(v[k]) > far) far = std::abs(v[k]), where = at;
  };
  for (std::size_t i = 0; i < spec.particles.size(); ++i)
    see(spec.particles[i].position, fmt::format("particles[{}].position", i));
  for (std::size_t w = 0; w < spec.walls.size(); ++w) see(spec.walls[w].point, fmt::format("walls[{}].point", w));
  for (std::size_t k = 0; k < spec.inserts.size(); ++k)
    see(spec.inserts[k].lower, fmt::format("insert[{}].region", k)),
        see(spec.inserts[k].upper, fmt::format("insert[{}].region", k));
  if (spec.domain) see(spec.domain->lower, "domain.lower"), see(spec.domain->upper, "domain.upper");
  return {far, where};
}

// Spec -> Model, stage by stage, each stage checking what it reads, in the order the problems are
// reported.
class Builder {
 public:
  Builder(const Spec& s, Built& b)
      : spec(s), out(b), ck{b.problems, b.warnings}, m(b.model), ps(b.particles), dim(s.dimension) {}

  bool settings();
  void materials();
  void particles();
  void inserts();
  void removes();
  void walls();
  void body_forces();
  void interactions();
  void material_pairs();
  void tolerances();
  void domain();
  bool placement();
  void coefficients_and_step();
  void operators();
  void rotation();
  void digest();
  Checker& checker() { return ck; }

 private:
  std::int32_t material_of(const std::string& name, const std::string& where);
  void add_wall(std::size_t w);
  void add_interaction(std::size_t k);

  const Spec& spec;
  Built& out;
  Checker ck;
  Model& m;
  Particles& ps;
  const int dim;
  std::size_t np = 0, nm = 0, nw = 0;
  std::map<std::string, std::int32_t> mat_index, wall_index;
  std::vector<double> density;
  std::int64_t to_insert = 0;                          // particles the inserters bring, in all
  std::vector<LawSpec> specs;                          // each interaction's law as merged
  std::set<std::pair<std::string, std::string>> seen;  // the interactions' pairs so far
  double rmin = 0.0, rmax = 0.0;
  std::size_t before_geometry = 0, geometry = 0;  // problems before and after the placement checks
};

bool Builder::settings() {
  if (dim < 1 || dim > 3) {
    ck.bad("dimension", fmt::format("dimension must be 1, 2 or 3, got {}", dim));
    return false;
  }
  m.dim = dim;
  if (!(spec.step > 0.0 && std::isfinite(spec.step)))
    ck.bad("time.step", fmt::format("the step must be positive (s), got {}", spec.step));
  m.dt = spec.step;
  m.integrator = spec.integrator;
  m.neighbor = spec.neighbor;
  m.start_time = spec.start_time;
  m.sort_every = spec.sort_every;
  check_split(ck, spec, m);
  if (spec.sort_every < 0)
    ck.bad("neighbor.sort_every",
           fmt::format("sort_every must be zero (never) or a positive number of steps, got {}", spec.sort_every));
  ck.check_vec("gravity", spec.gravity, dim, "gravity");
  m.gravity = spec.gravity;
  return true;
}

void Builder::materials() {
  for (std::size_t k = 0; k < spec.materials.size(); ++k) {
    const auto& name = spec.materials[k].name;
    const double rho = spec.materials[k].density;
    check_material(ck, spec.materials[k]);
    const std::string where = fmt::format("materials.{}", name);
    if (mat_index.count(name)) ck.bad(where, fmt::format("material '{}' is defined twice", name));
    if (!(rho > 0.0 && std::isfinite(rho)))
      ck.bad(where + ".density", fmt::format("density must be positive (kg/m^3), got {}", rho));
    mat_index[name] = static_cast<std::int32_t>(m.material_names.size());
    m.material_names.push_back(name);
    m.material_props.push_back(spec.materials[k]);
    density.push_back(rho);
  }
}

std::int32_t Builder::material_of(const std::string& name, const std::string& where) {
  if (auto it = mat_index.find(name); it != mat_index.end()) return it->second;
  if (name == "default" || spec.materials.empty()) {
    // materials are optional: a name seen first on a particle is a material without density
    mat_index[name] = static_cast<std::int32_t>(m.material_names.size());
    m.material_names.push_back(name);
    m.material_props.push_back({name});
    density.push_back(0.0);
    return mat_index[name];
  }
  const std::string near = core::nearest(name, m.material_names);
  ck.bad(where,
         fmt::format("unknown material '{}'{}", name, near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near)));
  return -1;
}

void Builder::particles() {
  np = spec.particles.size();
  ps.reserve(np);
  for (std::size_t i = 0; i < np; ++i) {
    const auto& p = spec.particles[i];
    const std::string where = fmt::format("particles[{}]", i);
    if (!(p.radius > 0.0 && std::isfinite(p.radius)))
      ck.bad(where + ".radius", fmt::format("particle {}: radius must be positive (m), got {}", i, p.radius));
    const std::int32_t mi = material_of(p.material, where + ".material");
    double mass = 0.0;
    if (p.mass) {
      mass = *p.mass;
      if (!(mass > 0.0 && std::isfinite(mass)))
        ck.bad(where + ".mass", fmt::format("particle {}: mass must be positive (kg), got {}", i, mass));
    } else if (mi >= 0 && density[mi] > 0.0) {
      mass = sphere_mass(p.radius, density[mi]);
    } else {
      ck.bad(where + ".mass", fmt::format("particle {}: no mass, and its material '{}' has no density", i, p.material));
    }
    ck.check_vec(where + ".position", p.position, dim, "position");
    ck.check_vec(where + ".velocity", p.velocity, dim, "velocity");
    if (!finite(p.angular_velocity)) ck.bad(where + ".angular_velocity", "angular_velocity must be finite");
    if (dim == 2 && (p.angular_velocity.x != 0.0 || p.angular_velocity.y != 0.0))
      ck.bad(where + ".angular_velocity", "in 2-D a particle spins about z only: give one number (rad/s)");
    if (dim == 1 && !(p.angular_velocity == Vec3{}))
      ck.bad(where + ".angular_velocity", "in 1-D particles do not rotate");
    if (p.inertia && !(*p.inertia > 0.0 && std::isfinite(*p.inertia)))
      ck.bad(where + ".inertia", fmt::format("particle {}: inertia must be positive (kg m^2), got {}", i, *p.inertia));
    if ((p.mass && *p.mass > 0.0 && std::isfinite(*p.mass)) || (!p.mass && mi >= 0 && density[mi] > 0.0))
      check_mass(ck, {where + ".radius", where + ".mass", where + ".velocity"}, fmt::format("particle {}", i), p.radius,
                 mass, p.mass ? 0.0 : density[mi], p.velocity, spec.gravity);
    ps.push_back(p.position, p.velocity, p.radius, mass > 0.0 ? mass : 1.0, std::max(mi, 0),
                 static_cast<std::int64_t>(i));
    ps.mass.back() = mass;
  }
}

void Builder::inserts() {
  for (std::size_t k = 0; k < spec.inserts.size(); ++k) {
    const auto& is = spec.inserts[k];
    const std::string where = fmt::format("insert[{}]", k);
    Inserter in;
    ck.check_vec(where + ".region.lower", is.lower, dim, "lower");
    ck.check_vec(where + ".region.upper", is.upper, dim, "upper");
    in.lower = is.lower, in.upper = is.upper;
    in.material = std::max(material_of(is.material, where + ".particle.material"), 0);
    in.radius_min = is.radius_min, in.radius_max = is.radius_max;
    if (!(is.radius_min > 0.0 && is.radius_max >= is.radius_min && std::isfinite(is.radius_max)))
      ck.bad(where + ".particle.radius",
             fmt::format("radii must be positive, with min <= max; got [{}, {}]", is.radius_min, is.radius_max));
    for (int a = 0; a < dim; ++a)
      if (!(is.upper[a] - is.lower[a] > 2.0 * is.radius_max))
        ck.bad(where + ".region", fmt::format("the region is {:.6g} m wide on axis {}; a particle of radius {} m needs "
                                              "more than {} m (it must lie wholly inside)",
                                              is.upper[a] - is.lower[a], a, is.radius_max, 2.0 * is.radius_max));
    if (is.mass) {
      in.mass = *is.mass;
      if (!(in.mass > 0.0 && std::isfinite(in.mass)))
        ck.bad(where + ".particle.mass", fmt::format("mass must be positive (kg), got {}", in.mass));
    } else if (in.material < static_cast<std::int32_t>(density.size()) && density[in.material] > 0.0) {
      in.density = density[in.material];
    } else {
      ck.bad(where + ".particle.mass", fmt::format("no mass, and the material '{}' has no density", is.material));
    }
    ck.check_vec(where + ".velocity", is.velocity, dim, "velocity");
    in.velocity = is.velocity;
    // the lightest and the heaviest (one radius, or a mass given: one of them)
    const MassPaths at{where + ".particle.radius", where + ".particle.mass", where + ".velocity"};
    const bool one = in.mass > 0.0 || is.radius_min == is.radius_max;
    if ((in.mass > 0.0 && std::isfinite(in.mass)) || in.density > 0.0)
      for (const double r :
           one ? std::vector<double>{is.radius_max} : std::vector<double>{is.radius_min, is.radius_max})
        check_mass(ck, at, fmt::format("{}'s particles", where), r,
                   in.mass > 0.0 ? in.mass : sphere_mass(r, in.density), in.mass > 0.0 ? 0.0 : in.density, is.velocity,
                   spec.gravity);
    if (!(is.rate > 0.0 && std::isfinite(is.rate)))
      ck.bad(where + ".rate", fmt::format("rate must be positive (particles per second), got {}", is.rate));
    if (is.count < 1 || is.count > 1'000'000'000)
      ck.bad(where + ".count", fmt::format("count must be between 1 and 1e9, got {}", is.count));
    if (!std::isfinite(is.start)) ck.bad(where + ".start", "start must be finite (s)");
    if (is.attempts < 1) ck.bad(where + ".attempts", fmt::format("attempts must be at least 1, got {}", is.attempts));
    in.rate = is.rate, in.count = is.count, in.start = is.start, in.seed = is.seed, in.attempts = is.attempts;
    to_insert += std::max<std::int64_t>(is.count, 0);
    m.inserters.push_back(in);
  }
}

void Builder::removes() {
  for (std::size_t k = 0; k < spec.removes.size(); ++k) {
    const auto& rs = spec.removes[k];
    const std::string where = fmt::format("remove[{}]", k);
    ck.check_vec(where + ".point", rs.point, dim, "point");
    ck.check_vec(where + ".normal", rs.normal, dim, "normal");
    const double n = norm(rs.normal);
    if (!(n > 0.0)) ck.bad(where + ".normal", "the normal must be a non-zero vector (particles behind it leave)");
    m.removers.push_back({rs.point, n > 0.0 ? rs.normal * (1.0 / n) : Vec3{}});
  }
  if (m.material_names.empty()) {  // (every material table the same length)
    m.material_names.push_back("default"), density.push_back(0.0);
    m.material_props.push_back({"default"});
  }
  m.material_density = density;
  nm = m.material_names.size();
}

void Builder::walls() {
  for (std::size_t w = 0; w < spec.walls.size(); ++w) add_wall(w);
  nw = m.walls.size();
}

void Builder::add_wall(std::size_t w) {
  const auto& ws = spec.walls[w];
  const std::string where = fmt::format("walls[{}]", w);
  Wall wall;
  wall.name = ws.name.empty() ? fmt::format("wall{}", w) : ws.name;
  if (wall_index.count(wall.name)) ck.bad(where + ".name", fmt::format("wall name '{}' is used twice", wall.name));
  if (mat_index.count(wall.name))
    ck.bad(where + ".name",
           fmt::format("wall name '{}' is also a material name; interactions could not tell them apart", wall.name));
  wall_index[wall.name] = static_cast<std::int32_t>(w);
  const std::string name = wall.name;
  wall = check_wall(ck, ws, where, dim, spec.start_time);
  wall.name = name;
  if (!ws.material.empty()) wall.material = material_of(ws.material, where + ".material");
  wall.group = static_cast<std::int32_t>(w);
  if (wall.kind != WallKind::Mesh || !wall.mesh) {
    m.walls.push_back(wall);
    return;
  }
  for (std::int32_t f = 0; f < wall.mesh->facets(); ++f) {  // a wall per facet
    wall.facet = f;
    m.walls.push_back(wall);
  }
}

void Builder::body_forces() {
  for (std::size_t b = 0; b < spec.body_forces.size(); ++b) {
    const auto& bs = spec.body_forces[b];
    const std::string where = fmt::format("body_forces[{}]", b);
    ck.check_vec(where + ".constant", bs.constant, dim, "constant");
    ck.check_vec(where + ".amplitude", bs.amplitude, dim, "amplitude");
    if (!(bs.frequency >= 0.0 && std::isfinite(bs.frequency)))
      ck.bad(where + ".frequency", fmt::format("frequency must be zero or positive (Hz), got {}", bs.frequency));
    const std::int64_t ids = static_cast<std::int64_t>(np) + to_insert;  // inserted particles take the next ids
    for (auto id : bs.particles)
      if (id < 0 || id >= ids)
        ck.bad(where + ".particles", fmt::format("no particle {} (ids are 0 to {})", id, ids == 0 ? 0 : ids - 1));
    m.body_forces.push_back({bs.constant, bs.amplitude, 2.0 * kPi * bs.frequency, bs.phase, bs.particles});
  }
}

// the default law everywhere, then the overrides
void Builder::interactions() {
  const Interaction base = check_law(ck, spec, "contact", spec.contact, spec.contact);
  m.interactions.push_back(base);
  m.interactions.back().origin = 0;
  m.pair_law.assign(nm * nm, 0);
  m.wall_law.assign(nm * nw, 0);
  specs.push_back(spec.contact);
  for (std::size_t k = 0; k < spec.interactions.size(); ++k) add_interaction(k);
}

void Builder::add_interaction(std::size_t k) {
  const auto& is = spec.interactions[k];
  const std::string where = fmt::format("interactions[{}]", k);
  auto [a, b] = is.between;
  if (a > b) std::swap(a, b);
  if (!seen.insert({a, b}).second) ck.bad(where + ".between", fmt::format("[{}, {}] is given twice", a, b));
  std::vector<std::string> names = m.material_names;
  for (const auto& wl : m.walls) names.push_back(wl.name);
  const auto resolve = [&](const std::string& name, bool& is_wall) -> std::int32_t {
    if (auto it = mat_index.find(name); it != mat_index.end()) return is_wall = false, it->second;
    if (auto it = wall_index.find(name); it != wall_index.end()) return is_wall = true, it->second;
    const std::string near = core::nearest(name, names);
    ck.bad(where + ".between", fmt::format("'{}' is neither a material nor a wall{}", name,
                                           near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near)));
    return -1;
  };
  bool wa = false, wb = false;
  const std::int32_t ia = resolve(is.between[0], wa), ib = resolve(is.between[1], wb);
  if (ia < 0 || ib < 0) return;
  if (wa && wb) {
    ck.bad(where + ".between", "two walls never touch: name a material and a material, or a material and a wall");
    return;
  }
  const LawSpec merged = is.law.merged_over(spec.contact);
  const auto idx = static_cast<std::int32_t>(m.interactions.size());
  m.interactions.push_back(check_law(ck, spec, where, merged, is.law));
  m.interactions.back().origin = static_cast<std::int32_t>(k + 1);
  specs.push_back(merged);
  if (wa || wb) {
    const std::int32_t mat = wa ? ib : ia, wall = wa ? ia : ib;
    for (std::size_t v = 0; v < nw; ++v)  // (a mesh's facets, each a wall)
      if (m.walls[v].group == wall) m.wall_law[mat * nw + v] = idx;
  } else {
    m.pair_law[ia * nm + ib] = m.pair_law[ib * nm + ia] = idx;
  }
}

// hertz-mindlin: an interaction per pair of materials, with the pair's moduli (and its restitution
// and friction from the materials where its law gives none)
void Builder::material_pairs() {
  std::vector<std::int32_t> made(m.interactions.size() * nm * (nm + 1), -1);
  const auto pair = [&](std::int32_t law, std::int32_t a, std::int32_t b) -> std::int32_t {
    const Interaction& in = m.interactions[law];
    if (!laws::traits(in.kind).per_pair) return law;
    if (a > b) std::swap(a, b);
    auto& slot = made[(static_cast<std::size_t>(law) * (nm + 1) + a) * nm + b];
    if (slot >= 0) return slot;
    Interaction p = in;
    const LawSpec own = specs[law];
    material_pair(ck, m.material_props[a], m.material_props[b], own, p);
    slot = static_cast<std::int32_t>(m.interactions.size());
    m.interactions.push_back(p);
    specs.push_back(own);
    return slot;
  };
  for (std::size_t a = 0; a < nm; ++a)
    for (std::size_t b = a; b < nm; ++b) {
      const std::int32_t law = pair(m.pair_law[a * nm + b], static_cast<std::int32_t>(a), static_cast<std::int32_t>(b));
      m.pair_law[a * nm + b] = m.pair_law[b * nm + a] = law;
    }
  for (std::size_t a = 0; a < nm; ++a)
    for (std::size_t w = 0; w < nw; ++w) {
      const std::int32_t other = m.walls[w].material >= 0 ? m.walls[w].material : static_cast<std::int32_t>(a);
      m.wall_law[a * nw + w] = pair(m.wall_law[a * nw + w], static_cast<std::int32_t>(a), other);
    }
}

// the radii's range, the event tolerance and the skin
void Builder::tolerances() {
  rmin = std::numeric_limits<double>::infinity(), rmax = 0.0;
  for (double r : ps.radius)
    if (r > 0.0) rmin = std::min(rmin, r), rmax = std::max(rmax, r);
  for (const auto& in : m.inserters)
    if (in.radius_min > 0.0) rmin = std::min(rmin, in.radius_min), rmax = std::max(rmax, in.radius_max);
  const bool sized = std::isfinite(rmin);
  if (!sized) rmin = 1.0;  // no valid radius: reported already
  m.eps = spec.event_tolerance.value_or(1e-9 * rmin);
  if (spec.event_tolerance && !(m.eps > 0.0 && std::isfinite(m.eps)))
    ck.bad("event_tolerance", fmt::format("the event tolerance must be positive (m), got {}", m.eps));
  else if (spec.event_tolerance && sized && m.eps > 0.01 * rmin)
    ck.bad("event_tolerance", fmt::format("the event tolerance {} m is not small against the smallest radius {} m: "
                                          "contacts would begin and end that far from touching (give at most a "
                                          "hundredth of it; the default is a billionth)",
                                          m.eps, rmin));
  else if (!usable(m.eps))
    ck.bad(smallest_radius_path(spec),
           fmt::format("a radius of {} m is too small for double precision: contacts are located to a billionth of "
                       "the smallest radius ({} m here); radii from 1e-290 m work",
                       rmin, m.eps));
  if (const auto [far, at] = coordinate_scale(spec);
      usable(m.eps) && m.eps < 4.0 * (std::nextafter(far, INFINITY) - far))
    ck.warn(spec.event_tolerance ? "event_tolerance" : at,
            fmt::format("contacts are to be located to {:.3g} m, finer than positions of {:.3g} m resolve ({:.3g} m): "
                        "they will be located to the positions' resolution (positions nearer the origin, or a larger "
                        "event_tolerance)",
                        m.eps, far, std::nextafter(far, INFINITY) - far));
  m.skin = spec.skin.value_or(0.2 * rmax);
  for (auto& wl : m.walls)  // a mesh is searched to a diameter and a skin beyond its triangles
    if (wl.mesh) wl.reach = 2.0 * rmax + m.skin;
  if (spec.skin && !(m.skin > 0.0 && std::isfinite(m.skin)))
    ck.bad("neighbor.skin", fmt::format("the skin must be positive (m; a particle moves at most half of it in one "
                                        "step), got {}",
                                        m.skin));
}

void Builder::domain() {
  if (!spec.domain) return;
  const auto& d = *spec.domain;
  m.domain.bounded = true;
  m.domain.lower = d.lower;
  m.domain.upper = d.upper;
  m.domain.periodic = d.periodic;
  m.domain.outside = d.outside;
  ck.check_vec("domain.lower", d.lower, dim, "lower");
  ck.check_vec("domain.upper", d.upper, dim, "upper");
  const double cutoff = 2.0 * rmax + m.skin;
  for (int k = 0; k < 3; ++k) {
    if (k >= dim) {
      if (d.periodic[k]) ck.bad("domain.periodic", fmt::format("axis {} is beyond dimension {}", k, dim));
      continue;
    }
    if (!(d.upper[k] > d.lower[k]))
      ck.bad("domain.upper", fmt::format("upper must exceed lower on axis {} ({} <= {})", k, d.upper[k], d.lower[k]));
    else if (d.periodic[k] && d.upper[k] - d.lower[k] < 2.0 * cutoff)
      ck.bad("domain.periodic",
             fmt::format("periodic axis {} is {} m long; it must be at least twice the interaction range "
                         "(2 x (largest diameter + skin) = {} m)",
                         k, d.upper[k] - d.lower[k], 2.0 * cutoff));
  }
  if (d.shear) check_shear(ck, m, *d.shear);
}

// where the particles are can be judged while the laws have problems (one pass), not while the
// particles, walls or domain do: whether it was
bool Builder::placement() {
  const auto in_place = [&](const Problem& p) {
    for (const char* root : {"contact", "interactions", "materials", "time", "gravity", "body_forces", "integrator"})
      if (p.where.rfind(root, 0) == 0) return true;
    return p.where.find(".mass") != std::string::npos || p.where.find(".velocity") != std::string::npos;
  };
  if (!std::all_of(out.problems.begin(), out.problems.end(), in_place)) return false;
  before_geometry = out.problems.size();
  // periodic axes: a position outside the box means its image inside
  const neighbor::Box box = neighbor::Box::of(m).at(m.start_time);
  for (std::size_t i = 0; i < ps.size(); ++i) neighbor::wrap_particle(box, ps.x[i], ps.v[i], 1.0);
  if (spec.domain && spec.domain->shear) shear_profile(m, *spec.domain->shear, ps);
  check_placement(ck, m, ps, box);
  // (a scenario with overlaps or particles out of place still has its step judged: one pass)
  geometry = out.problems.size();
  return true;
}

// the laws' coefficients and the step, for the lightest and smallest particles of each material
void Builder::coefficients_and_step() {
  Present present(nm);
  for (std::size_t i = 0; i < np; ++i) {
    const auto& given = spec.particles[i].inertia;
    present.add(ps.material[i], ps.mass[i], ps.radius[i], given ? *given : solid_inertia(dim, ps.mass[i], ps.radius[i]),
                1);
  }
  for (const auto& in : m.inserters) {
    const double mass = in.mass > 0.0 ? in.mass : sphere_mass(in.radius_min, in.density);
    present.add(in.material, mass, in.radius_min, solid_inertia(dim, mass, in.radius_min), in.count);
  }
  if (before_geometry == 0) {                      // (laws and masses without problems)
    for (auto& in : m.interactions) in.resolve();  // the coefficients per unit mass, once
    check_coefficients(ck, m, present);
    if (out.problems.size() == geometry) check_step(ck, m, ps, present);
  }
}

// what the laws need built (the fractional operators), and what the contact state holds
void Builder::operators() {
  for (std::size_t k = 0; k < m.interactions.size(); ++k) laws::prepare(m.interactions[k], specs[k], m.dt);
  for (auto& in : m.interactions) {
    m.contact_state_size = std::max(m.contact_state_size, laws::state_size(in.kind));
    in.components = in.overlap == Overlap::Vector ? dim : 1;
    m.rotation = m.rotation || in.has_friction();
    m.damped =
        m.damped || laws::damped(in.kind, in.coefficients(1.0)) || (in.friction > 0.0 && in.tangential_damping > 0.0);
  }
  // the vector overlap's committed force vector and normal, after the laws' own state
  if (std::ranges::any_of(m.interactions, [](const Interaction& in) { return in.overlap == Overlap::Vector; })) {
    m.vector_offset = m.contact_state_size;
    m.contact_state_size += 6;
  }
}

// rotation: where some contact has friction, or some particle is given a spin
void Builder::rotation() {
  for (const auto& p : spec.particles) m.rotation = m.rotation || !(p.angular_velocity == Vec3{}) || p.inertia;
  if (m.rotation) {
    m.friction_offset = m.contact_state_size;
    bool rolling = false;
    for (const auto& in : m.interactions) rolling = rolling || in.rolling_friction > 0.0;
    m.friction_half = rolling ? laws::friction::kRollingHalf : laws::friction::kFrictionHalf;
    m.contact_state_size += laws::friction::state_size(m.friction_half);
    ps.rotating = true;
    ps.w.resize(np), ps.torque.assign(np, Vec3{}), ps.inv_inertia.resize(np);
    for (std::size_t i = 0; i < np; ++i) {
      const auto& p = spec.particles[i];
      ps.w[i] = p.angular_velocity;
      const double inertia = p.inertia ? *p.inertia : solid_inertia(dim, ps.mass[i], ps.radius[i]);
      ps.inv_inertia[i] = 1.0 / inertia;
      if (!usable(inertia))
        ck.bad(fmt::format("particles[{}].{}", i, p.inertia ? "inertia" : "radius"),
               fmt::format("particle {}: a moment of inertia of {:.4g} kg m^2{} is beyond what double precision "
                           "computes with (the particles rotate: kg and m of ordinary scales)",
                           i, inertia, p.inertia ? "" : fmt::format(" (2/5 m r^2, r = {} m)", ps.radius[i])));
    }
    for (std::size_t k = 0; k < m.inserters.size(); ++k) {
      const Inserter& in = m.inserters[k];
      const double mass = in.mass > 0.0 ? in.mass : sphere_mass(in.radius_min, in.density);
      if (!usable(solid_inertia(dim, mass, in.radius_min)))
        ck.bad(fmt::format("insert[{}].particle.radius", k),
               fmt::format("a moment of inertia of {:.4g} kg m^2 for a radius of {} m is beyond what double precision "
                           "computes with (the particles rotate)",
                           solid_inertia(dim, mass, in.radius_min), in.radius_min));
    }
  }
}

// a checkpoint resumes only with the particles it started from
void Builder::digest() {
  core::ByteWriter w;
  w.vec(ps.x), w.vec(ps.v), w.vec(ps.radius), w.vec(ps.mass), w.vec(ps.material);
  m.particles_digest = w.digest();
}

}  // namespace

Built build(const Spec& spec) {
  Built out;
  Builder b(spec, out);
  if (!b.settings()) return out;
  b.materials();
  b.particles();
  b.inserts();
  b.removes();
  b.walls();
  b.body_forces();
  b.interactions();
  b.material_pairs();
  b.tolerances();
  b.domain();
  servo_areas(b.checker(), out.model);
  if (!b.placement()) return out;
  b.coefficients_and_step();
  if (!out.problems.empty()) return out;
  b.operators();
  b.rotation();
  if (out.model.integrator == IntegratorKind::EventDriven)
    check_hard_spheres(b.checker(), spec, out.model, out.particles);
  b.digest();
  return out;
}

}  // namespace fracdem::model

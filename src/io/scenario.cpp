// The scenario schema (INTERFACE.md; every key in docs/scenario.md). Every problem is collected
// with its file position; an unknown key is an error that names the nearest valid key.
#include "io/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include "core/nearest.hpp"
#include "fmt/format.h"
#include "io/generate.hpp"
#include "io/particles_csv.hpp"

namespace fracdem::io {

std::string format(const Diagnostic& d) {
  if (d.where.line > 0) return fmt::format("{}:{}:{}: {}", d.where.file, d.where.line, d.where.column, d.message);
  return fmt::format("{}: {}", d.where.file, d.message);
}

Location Scenario::locate(const std::string& where) const {
  std::string path = where;
  while (!path.empty()) {
    if (auto it = locations.find(path); it != locations.end()) return it->second;
    // generated particles point at their generate entry
    if (path.rfind("particles[", 0) == 0) {
      const std::size_t i = std::stoul(path.substr(10));
      for (const auto& g : generated)
        if (i >= g.first && i < g.last) return g.where;
    }
    const std::size_t cut = path.find_last_of(".[");
    if (cut == std::string::npos) break;
    path = path.substr(0, cut);
  }
  return {file, 0, 0};
}

namespace {

using Keys = std::vector<std::string>;

const Keys kTopKeys{"name",    "dimension",       "time",     "integrator", "gravity",   "domain",
                    "contact", "interactions",    "walls",    "materials",  "particles", "generate",
                    "output",  "event_tolerance", "neighbor", "body_forces"};
const Keys kLawKeys{"law",
                    "alpha",
                    "contact_time",
                    "restitution",
                    "stiffness",
                    "damping",
                    "unloading_stiffness",
                    "history",
                    "history_tolerance",
                    "no_tension"};

struct Parser {
  std::string file;
  std::vector<Diagnostic> errors;
  Scenario sc;
  int dim = 3;

  Location at(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    if (m.is_null()) return {file, 0, 0};
    return {file, m.line + 1, m.column + 1};
  }
  std::vector<std::string> flagged;
  bool fatal = false;
  void error(const YAML::Node& n, std::string msg, std::string path = {}) {
    errors.push_back({at(n), std::move(msg)});
    if (!path.empty()) flagged.push_back(std::move(path));
  }
  void note(const std::string& path, const YAML::Node& n) { sc.locations[path] = at(n); }

  // a mapping whose keys must all be known
  bool mapping(const YAML::Node& n, const std::string& what, const Keys& allowed) {
    if (!n.IsMap()) {
      error(n, fmt::format("{} must be a mapping of keys ({})", what, fmt::format("{}", fmt::join(allowed, ", "))),
            what);
      return false;
    }
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string k = it->first.as<std::string>();
      if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
      const std::string near = core::nearest(k, allowed);
      error(it->first, near.empty()
                           ? fmt::format("unknown key '{}' in {} (valid keys: {})", k, what, fmt::join(allowed, ", "))
                           : fmt::format("unknown key '{}' in {} (did you mean '{}'?)", k, what, near));
    }
    return true;
  }

  std::optional<double> number(const YAML::Node& n, const std::string& path) {
    note(path, n);
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) {
      error(n,
            fmt::format("{} must be a number, got '{}'", path, n.IsScalar() ? n.Scalar() : std::string("a structure")),
            path);
      return std::nullopt;
    }
    if (!std::isfinite(v)) {
      error(n, fmt::format("{} must be finite", path), path);
      return std::nullopt;
    }
    return v;
  }
  std::optional<double> number(const YAML::Node& map, const char* key, const std::string& path) {
    if (!map[key]) return std::nullopt;
    return number(map[key], path);
  }
  std::optional<std::int64_t> integer(const YAML::Node& n, const std::string& path) {
    note(path, n);
    long long v = 0;
    if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v)) {
      error(
          n,
          fmt::format("{} must be an integer, got '{}'", path, n.IsScalar() ? n.Scalar() : std::string("a structure")),
          path);
      return std::nullopt;
    }
    return v;
  }
  std::optional<std::string> text(const YAML::Node& n, const std::string& path) {
    note(path, n);
    if (!n.IsScalar()) {
      error(n, fmt::format("{} must be a string", path), path);
      return std::nullopt;
    }
    return n.Scalar();
  }
  std::optional<bool> boolean(const YAML::Node& n, const std::string& path) {
    note(path, n);
    bool v = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
      error(n,
            fmt::format("{} must be true or false, got '{}'", path,
                        n.IsScalar() ? n.Scalar() : std::string("a structure")),
            path);
      return std::nullopt;
    }
    return v;
  }
  // a vector with one component per dimension
  std::optional<Vec3> vector(const YAML::Node& n, const std::string& path) {
    note(path, n);
    if (!n.IsSequence()) {
      error(n, fmt::format("{} must be a list of {} number{}", path, dim, dim > 1 ? "s" : ""), path);
      return std::nullopt;
    }
    if (static_cast<int>(n.size()) != dim) {
      error(n,
            fmt::format("{} has {} component{}, the dimension is {} (give {} number{})", path, n.size(),
                        n.size() == 1 ? "" : "s", dim, dim, dim > 1 ? "s" : ""),
            path);
      return std::nullopt;
    }
    Vec3 v;
    for (int k = 0; k < dim; ++k) {
      const auto c = number(n[k], fmt::format("{}[{}]", path, k));
      if (!c) return std::nullopt;
      v[k] = *c;
    }
    note(path, n);
    return v;
  }
  template <class T>
  std::optional<T> choice(const YAML::Node& n, const std::string& path,
                          const std::vector<std::pair<std::string, T>>& options) {
    const auto s = text(n, path);
    if (!s) return std::nullopt;
    Keys names;
    for (const auto& [name, value] : options) {
      if (*s == name) return value;
      names.push_back(name);
    }
    const std::string near = core::nearest(*s, names);
    error(n,
          fmt::format("{} '{}' is not one of {}{}", path, *s, fmt::join(names, ", "),
                      near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near)),
          path);
    return std::nullopt;
  }

  LawSpec law(const YAML::Node& n, const std::string& path, const Keys& allowed) {
    LawSpec ls;
    note(path, n);
    if (!mapping(n, path, allowed)) return ls;
    if (n["law"])
      ls.kind = choice<laws::Kind>(n["law"], path + ".law",
                                   {{"fractional", laws::Kind::Fractional},
                                    {"spring-dashpot", laws::Kind::SpringDashpot},
                                    {"hertz", laws::Kind::Hertz},
                                    {"walton-braun", laws::Kind::WaltonBraun}});
    ls.alpha = number(n, "alpha", path + ".alpha");
    ls.contact_time = number(n, "contact_time", path + ".contact_time");
    ls.restitution = number(n, "restitution", path + ".restitution");
    ls.stiffness = number(n, "stiffness", path + ".stiffness");
    ls.damping = number(n, "damping", path + ".damping");
    ls.unloading_stiffness = number(n, "unloading_stiffness", path + ".unloading_stiffness");
    if (n["history"])
      ls.history = choice<fractional::Scheme>(n["history"], path + ".history",
                                              {{"direct-l1", fractional::Scheme::DirectL1},
                                               {"direct-linear", fractional::Scheme::DirectLinear},
                                               {"fast", fractional::Scheme::Fast}});
    ls.history_tolerance = number(n, "history_tolerance", path + ".history_tolerance");
    if (n["no_tension"]) ls.no_tension = boolean(n["no_tension"], path + ".no_tension");
    return ls;
  }

  void parse(const YAML::Node& root) {
    if (!root.IsMap()) {
      error(root, "a scenario is a mapping of keys (name, dimension, time, contact, particles, ...)");
      return;
    }
    mapping(root, "the scenario", kTopKeys);
    Spec& s = sc.spec;
    if (root["name"]) sc.name = text(root["name"], "name").value_or("");
    if (root["dimension"]) {
      const auto d = integer(root["dimension"], "dimension");
      if (d && (*d < 1 || *d > 3))
        error(root["dimension"], fmt::format("dimension must be 1, 2 or 3, got {}", *d));
      else if (d)
        dim = static_cast<int>(*d);
      if (!d || *d < 1 || *d > 3) fatal = true;
    } else {
      error(root, "no 'dimension' (1, 2 or 3)");
      fatal = true;
    }
    // every vector's length depends on the dimension: nothing more to say without one
    if (fatal) return;
    s.dimension = dim;
    // time
    if (const YAML::Node t = root["time"]) {
      note("time", t);
      if (mapping(t, "time", {"end", "step", "start"})) {
        if (t["step"])
          s.step = number(t["step"], "time.step").value_or(0.0);
        else
          error(t, "time has no 'step' (s)", "time.step");
        if (t["end"])
          sc.end_time = number(t["end"], "time.end").value_or(0.0);
        else
          error(t, "time has no 'end' (s)", "time.end");
        s.start_time = number(t, "start", "time.start").value_or(0.0);
        if (t["end"] && !(sc.end_time > s.start_time))
          error(t["end"], fmt::format("time.end must be after the start ({} s), got {}", s.start_time, sc.end_time));
      }
    } else {
      error(root, "no 'time' ({end: ..., step: ...} in seconds)", "time");
    }
    if (root["integrator"])
      s.integrator = choice<IntegratorKind>(root["integrator"], "integrator",
                                            {{"verlet", IntegratorKind::Verlet}, {"rk4", IntegratorKind::RK4}})
                         .value_or(IntegratorKind::Verlet);
    if (root["gravity"]) s.gravity = vector(root["gravity"], "gravity").value_or(Vec3{});
    if (root["event_tolerance"]) s.event_tolerance = number(root["event_tolerance"], "event_tolerance");
    if (const YAML::Node nb = root["neighbor"]) {
      note("neighbor", nb);
      if (mapping(nb, "neighbor", {"method", "skin"})) {
        if (nb["method"])
          s.neighbor = choice<NeighborKind>(
                           nb["method"], "neighbor.method",
                           {{"verlet-list", NeighborKind::VerletList}, {"linked-cells", NeighborKind::LinkedCells}})
                           .value_or(NeighborKind::VerletList);
        s.skin = number(nb, "skin", "neighbor.skin");
      }
    }
    if (const YAML::Node d = root["domain"]) {
      note("domain", d);
      if (mapping(d, "domain", {"lower", "upper", "periodic"})) {
        DomainSpec ds;
        if (d["lower"])
          ds.lower = vector(d["lower"], "domain.lower").value_or(Vec3{});
        else
          error(d, "domain has no 'lower' corner");
        if (d["upper"])
          ds.upper = vector(d["upper"], "domain.upper").value_or(Vec3{});
        else
          error(d, "domain has no 'upper' corner");
        if (const YAML::Node p = d["periodic"]) {
          note("domain.periodic", p);
          if (!p.IsSequence() || static_cast<int>(p.size()) != dim)
            error(p, fmt::format("domain.periodic must be a list of {} true/false", dim));
          else
            for (int k = 0; k < dim; ++k)
              ds.periodic[k] = boolean(p[k], fmt::format("domain.periodic[{}]", k)).value_or(false);
        }
        s.domain = ds;
      }
    }
    // laws
    if (root["contact"]) {
      s.contact = law(root["contact"], "contact", kLawKeys);
    } else {
      error(root, "no 'contact' law (law: fractional | spring-dashpot | hertz | walton-braun, and its parameters)",
            "contact");
    }
    if (const YAML::Node list = root["interactions"]) {
      note("interactions", list);
      if (!list.IsSequence())
        error(list, "interactions must be a list of {between: [a, b], ...law keys}");
      else
        for (std::size_t k = 0; k < list.size(); ++k) {
          const std::string path = fmt::format("interactions[{}]", k);
          Keys allowed = kLawKeys;
          allowed.push_back("between");
          InteractionSpec is;
          is.law = law(list[k], path, allowed);
          const YAML::Node b = list[k]["between"];
          note(path + ".between", b ? b : list[k]);
          if (!b || !b.IsSequence() || b.size() != 2)
            error(b ? b : list[k],
                  fmt::format("{} needs between: [NAME, NAME] (two materials, or a material and a wall)", path));
          else
            is.between = {text(b[0], path + ".between").value_or(""), text(b[1], path + ".between").value_or("")};
          note(path + ".between", b ? b : list[k]);
          s.interactions.push_back(is);
        }
    }
    // walls
    if (const YAML::Node list = root["walls"]) {
      note("walls", list);
      if (!list.IsSequence())
        error(list, "walls must be a list of {name, point, normal}");
      else
        for (std::size_t k = 0; k < list.size(); ++k) {
          const std::string path = fmt::format("walls[{}]", k);
          const YAML::Node w = list[k];
          note(path, w);
          if (!mapping(w, path, {"name", "point", "normal", "vibration"})) continue;
          WallSpec ws;
          if (w["name"]) ws.name = text(w["name"], path + ".name").value_or("");
          if (w["point"])
            ws.point = vector(w["point"], path + ".point").value_or(Vec3{});
          else
            error(w, fmt::format("{} has no 'point' (a point of the plane)", path));
          if (w["normal"])
            ws.normal = vector(w["normal"], path + ".normal").value_or(Vec3{});
          else
            error(w, fmt::format("{} has no 'normal' (pointing into the domain)", path));
          if (const YAML::Node v = w["vibration"]) {
            note(path + ".vibration", v);
            if (mapping(v, path + ".vibration", {"amplitude", "frequency", "phase", "direction"})) {
              VibrationSpec vs;
              vs.amplitude = number(v, "amplitude", path + ".vibration.amplitude").value_or(0.0);
              vs.frequency = number(v, "frequency", path + ".vibration.frequency").value_or(0.0);
              vs.phase = number(v, "phase", path + ".vibration.phase").value_or(0.0);
              if (v["direction"]) vs.direction = vector(v["direction"], path + ".vibration.direction");
              if (!v["amplitude"] || !v["frequency"])
                error(v, fmt::format("{}.vibration needs amplitude (m) and frequency (Hz)", path));
              ws.vibration = vs;
            }
          }
          s.walls.push_back(ws);
        }
    }
    if (const YAML::Node bf = root["body_forces"]) {
      note("body_forces", bf);
      if (!bf.IsSequence())
        error(bf, "body_forces must be a list of {constant, amplitude, frequency, phase, particles}");
      else
        for (std::size_t k = 0; k < bf.size(); ++k) {
          const std::string path = fmt::format("body_forces[{}]", k);
          const YAML::Node b = bf[k];
          note(path, b);
          if (!mapping(b, path, {"constant", "amplitude", "frequency", "phase", "particles"})) continue;
          BodyForceSpec bs;
          if (b["constant"]) bs.constant = vector(b["constant"], path + ".constant").value_or(Vec3{});
          if (b["amplitude"]) bs.amplitude = vector(b["amplitude"], path + ".amplitude").value_or(Vec3{});
          bs.frequency = number(b, "frequency", path + ".frequency").value_or(0.0);
          bs.phase = number(b, "phase", path + ".phase").value_or(0.0);
          if (const YAML::Node ids = b["particles"]) {
            note(path + ".particles", ids);
            if (!ids.IsSequence())
              error(ids, fmt::format("{}.particles must be a list of particle ids", path));
            else
              for (std::size_t q = 0; q < ids.size(); ++q)
                bs.particles.push_back(static_cast<std::int32_t>(integer(ids[q], path + ".particles").value_or(-1)));
          }
          s.body_forces.push_back(bs);
        }
    }
    // materials: name -> {density}
    if (const YAML::Node mats = root["materials"]) {
      note("materials", mats);
      if (!mats.IsMap())
        error(mats, "materials must map names to {density: kg/m^3}");
      else
        for (auto it = mats.begin(); it != mats.end(); ++it) {
          const std::string name = it->first.as<std::string>(), path = "materials." + name;
          note(path, it->second);
          if (!mapping(it->second, path, {"density"})) continue;
          const auto rho = number(it->second, "density", path + ".density");
          if (!it->second["density"]) error(it->second, fmt::format("{} has no density (kg/m^3)", path), path);
          s.materials.emplace_back(name, rho.value_or(0.0));
        }
    }
    // particles: explicit list, then generators
    if (const YAML::Node list = root["particles"]) {
      note("particles", list);
      if (!list.IsSequence())
        error(list, "particles must be a list of {radius, mass, position, velocity, material}");
      else
        for (std::size_t k = 0; k < list.size(); ++k) {
          const std::string path = fmt::format("particles[{}]", k);
          const YAML::Node p = list[k];
          note(path, p);
          if (!mapping(p, path, {"material", "radius", "mass", "position", "velocity"})) continue;
          ParticleSpec ps;
          if (p["material"]) ps.material = text(p["material"], path + ".material").value_or("default");
          if (p["radius"])
            ps.radius = number(p["radius"], path + ".radius").value_or(0.0);
          else
            error(p, fmt::format("particle {} has no radius (m)", k), path + ".radius");
          ps.mass = number(p, "mass", path + ".mass");
          if (p["position"])
            ps.position = vector(p["position"], path + ".position").value_or(Vec3{});
          else
            error(p, fmt::format("particle {} has no position (m)", k), path + ".position");
          if (p["velocity"]) ps.velocity = vector(p["velocity"], path + ".velocity").value_or(Vec3{});
          s.particles.push_back(ps);
        }
    }
    if (const YAML::Node gens = root["generate"]) {
      note("generate", gens);
      if (!gens.IsSequence())
        error(gens, "generate must be a list of {lattice | random | file, particle, velocity}");
      else
        for (std::size_t k = 0; k < gens.size(); ++k) generate(gens[k], fmt::format("generate[{}]", k));
    }
    // output
    if (const YAML::Node o = root["output"]) {
      note("output", o);
      if (mapping(o, "output", {"directory", "every", "formats", "checkpoint_every"})) {
        if (o["directory"]) sc.output.directory = text(o["directory"], "output.directory").value_or("out");
        sc.output.every = number(o, "every", "output.every").value_or(0.0);
        sc.output.checkpoint_every = number(o, "checkpoint_every", "output.checkpoint_every").value_or(0.0);
        if (o["every"] && !(sc.output.every > 0.0))
          error(o["every"], "output.every must be positive (s between frames)");
        if (o["checkpoint_every"] && !(sc.output.checkpoint_every > 0.0))
          error(o["checkpoint_every"], "output.checkpoint_every must be positive (s)");
        if (const YAML::Node f = o["formats"]) {
          note("output.formats", f);
          sc.output.csv = sc.output.vtk = false;
          if (!f.IsSequence())
            error(f, "output.formats must be a list of csv, vtk");
          else
            for (std::size_t q = 0; q < f.size(); ++q) {
              const auto which = choice<int>(f[q], "output.formats", {{"csv", 0}, {"vtk", 1}});
              if (which == 0) sc.output.csv = true;
              if (which == 1) sc.output.vtk = true;
            }
        }
      }
    }
    if (sc.output.every == 0.0 && sc.end_time > s.start_time) sc.output.every = (sc.end_time - s.start_time) / 100.0;
  }

  // a radius: a number, or {uniform: [min, max]}
  std::function<double(std::mt19937_64&)> radius_of(const YAML::Node& n, const std::string& path) {
    if (n.IsMap()) {
      note(path, n);
      if (!mapping(n, path, {"uniform"}) || !n["uniform"] || !n["uniform"].IsSequence() || n["uniform"].size() != 2) {
        error(n, fmt::format("{} must be a number or {{uniform: [min, max]}}", path));
        return nullptr;
      }
      const double lo = number(n["uniform"][0], path).value_or(0.0), hi = number(n["uniform"][1], path).value_or(0.0);
      if (!(lo > 0.0 && hi >= lo)) {
        error(n, fmt::format("{}: uniform radii need 0 < min <= max, got [{}, {}]", path, lo, hi));
        return nullptr;
      }
      return [lo, hi](std::mt19937_64& rng) { return lo + (hi - lo) * uniform01(rng); };
    }
    const auto r = number(n, path);
    if (!r) return nullptr;
    return [v = *r](std::mt19937_64&) { return v; };
  }

  void generate(const YAML::Node& g, const std::string& path) {
    note(path, g);
    if (!mapping(g, path, {"lattice", "random", "file", "particle", "velocity"})) return;
    const int kinds = (g["lattice"] ? 1 : 0) + (g["random"] ? 1 : 0) + (g["file"] ? 1 : 0);
    if (kinds != 1) {
      error(g, fmt::format("{} needs exactly one of lattice, random or file", path));
      return;
    }
    Spec& s = sc.spec;
    const std::size_t first = s.particles.size();
    if (g["file"]) {
      if (g["particle"] || g["velocity"])
        error(g, fmt::format("{}: a file gives radius, mass and velocity itself", path));
      const auto name = text(g["file"], path + ".file");
      if (!name) return;
      const std::filesystem::path base = std::filesystem::path(file).parent_path();
      const std::string csv = (base / *name).string();
      if (!std::filesystem::exists(csv)) {
        error(g["file"], fmt::format("{}.file: cannot read the particles file '{}' (looked for {})", path, *name, csv),
              path);
        return;
      }
      try {
        for (auto& p : read_particles_csv(csv, dim)) s.particles.push_back(p);
      } catch (const InputError& e) {
        for (const auto& d : e.diagnostics) errors.push_back(d);
        flagged.push_back(path);
      }
      sc.generated.push_back({first, s.particles.size(), at(g)});
      return;
    }
    // a template particle
    ParticleSpec proto;
    std::function<double(std::mt19937_64&)> radius;
    const YAML::Node pt = g["particle"];
    if (!pt) {
      error(g, fmt::format("{} needs particle: {{radius, mass or material with density}}", path));
      return;
    }
    note(path + ".particle", pt);
    if (!mapping(pt, path + ".particle", {"material", "radius", "mass"})) return;
    if (pt["material"]) proto.material = text(pt["material"], path + ".particle.material").value_or("default");
    proto.mass = number(pt, "mass", path + ".particle.mass");
    if (pt["radius"])
      radius = radius_of(pt["radius"], path + ".particle.radius");
    else
      error(pt, fmt::format("{}.particle has no radius", path));
    if (!radius) return;
    // velocities
    std::function<Vec3(std::mt19937_64&)> velocity = [](std::mt19937_64&) { return Vec3{}; };
    std::uint64_t vseed = 1;
    if (const YAML::Node v = g["velocity"]) {
      note(path + ".velocity", v);
      if (!mapping(v, path + ".velocity", {"uniform", "normal", "value", "seed"})) return;
      if (v["seed"]) vseed = static_cast<std::uint64_t>(integer(v["seed"], path + ".velocity.seed").value_or(1));
      const int d = dim;
      const int given = (v["uniform"] ? 1 : 0) + (v["normal"] ? 1 : 0) + (v["value"] ? 1 : 0);
      if (given != 1) {
        error(v,
              fmt::format("{}.velocity needs exactly one of uniform: [min, max], normal: sigma, value: [v...]", path));
        return;
      }
      if (v["uniform"]) {
        const YAML::Node u = v["uniform"];
        if (!u.IsSequence() || u.size() != 2) {
          error(u, fmt::format("{}.velocity.uniform must be [min, max] (m/s, per component)", path));
          return;
        }
        const double lo = number(u[0], path + ".velocity.uniform").value_or(0.0);
        const double hi = number(u[1], path + ".velocity.uniform").value_or(0.0);
        velocity = [lo, hi, d](std::mt19937_64& rng) {
          Vec3 r;
          for (int k = 0; k < d; ++k) r[k] = lo + (hi - lo) * uniform01(rng);
          return r;
        };
      } else if (v["normal"]) {
        const double sigma = number(v["normal"], path + ".velocity.normal").value_or(0.0);
        velocity = [sigma, d](std::mt19937_64& rng) {
          Vec3 r;
          for (int k = 0; k < d; ++k) r[k] = sigma * normal01(rng);
          return r;
        };
      } else {
        const Vec3 value = vector(v["value"], path + ".velocity.value").value_or(Vec3{});
        velocity = [value](std::mt19937_64&) { return value; };
      }
    }
    std::mt19937_64 vrng(vseed);
    std::vector<Vec3> sites;
    std::vector<double> radii;
    if (const YAML::Node lat = g["lattice"]) {
      note(path + ".lattice", lat);
      if (!mapping(lat, path + ".lattice", {"kind", "spacing", "counts", "origin"})) return;
      const LatticeKind kind =
          lat["kind"] ? choice<LatticeKind>(lat["kind"], path + ".lattice.kind",
                                            {{"cubic", LatticeKind::Cubic}, {"hexagonal", LatticeKind::Hexagonal}})
                            .value_or(LatticeKind::Cubic)
                      : LatticeKind::Cubic;
      const auto spacing = number(lat, "spacing", path + ".lattice.spacing");
      if (!spacing || !(*spacing > 0.0)) {
        error(lat, fmt::format("{}.lattice needs a positive spacing (m)", path));
        return;
      }
      std::vector<std::int64_t> counts;
      const YAML::Node c = lat["counts"];
      if (!c || !c.IsSequence() || static_cast<int>(c.size()) != dim) {
        error(c ? c : lat, fmt::format("{}.lattice.counts must be a list of {} positive integers", path, dim));
        return;
      }
      double total = 1.0;
      for (int k = 0; k < dim; ++k) {
        counts.push_back(integer(c[k], path + ".lattice.counts").value_or(0));
        if (counts.back() < 1) {
          error(c[k], fmt::format("{}.lattice.counts[{}] must be at least 1", path, k));
          return;
        }
        total *= static_cast<double>(counts.back());
      }
      if (total > 5e7) {
        error(c, fmt::format("{}.lattice would make {} particles; at most 5e7 per generator", path, total));
        return;
      }
      const Vec3 origin = lat["origin"] ? vector(lat["origin"], path + ".lattice.origin").value_or(Vec3{}) : Vec3{};
      sites = lattice_sites(kind, *spacing, counts, origin, dim);
      std::mt19937_64 rrng(vseed ^ 0x9e3779b97f4a7c15ull);
      for (std::size_t q = 0; q < sites.size(); ++q) radii.push_back(radius(rrng));
    } else {
      const YAML::Node rnd = g["random"];
      note(path + ".random", rnd);
      if (!mapping(rnd, path + ".random", {"region", "count", "seed", "attempts"})) return;
      const YAML::Node region = rnd["region"];
      if (!region || !mapping(region, path + ".random.region", {"lower", "upper"}) || !region["lower"] ||
          !region["upper"]) {
        error(region ? region : rnd, fmt::format("{}.random needs region: {{lower: [...], upper: [...]}}", path));
        return;
      }
      const auto lo = vector(region["lower"], path + ".random.region.lower");
      const auto hi = vector(region["upper"], path + ".random.region.upper");
      const auto count = rnd["count"] ? integer(rnd["count"], path + ".random.count") : std::nullopt;
      if (!count || *count < 1 || *count > 50000000) {
        error(rnd["count"] ? rnd["count"] : rnd, fmt::format("{}.random needs count: a positive integer", path));
        return;
      }
      if (!lo || !hi) return;
      const std::uint64_t seed =
          rnd["seed"] ? static_cast<std::uint64_t>(integer(rnd["seed"], path + ".random.seed").value_or(1)) : 1;
      const int attempts =
          rnd["attempts"] ? static_cast<int>(integer(rnd["attempts"], path + ".random.attempts").value_or(2000)) : 2000;
      std::mt19937_64 rng(seed);
      for (std::int64_t q = 0; q < *count; ++q) radii.push_back(radius(rng));
      for (int k = 0; k < dim; ++k)
        if (!((*hi)[k] > (*lo)[k])) {
          error(region, fmt::format("{}.random.region: upper must exceed lower on axis {}", path, k));
          return;
        }
      std::vector<Vec3> fixed_x;
      std::vector<double> fixed_r;
      for (const auto& p : s.particles) fixed_x.push_back(p.position), fixed_r.push_back(p.radius);
      sites = random_packing(radii, *lo, *hi, dim, rng, fixed_x, fixed_r, attempts);
      if (static_cast<std::int64_t>(sites.size()) < *count) {
        error(rnd,
              fmt::format("{}.random placed only {} of {} particles without overlap in its region (make the region "
                          "larger, the count smaller, or raise attempts)",
                          path, sites.size(), *count));
        return;
      }
    }
    for (std::size_t q = 0; q < sites.size(); ++q) {
      ParticleSpec p = proto;
      p.radius = radii[q];
      p.position = sites[q];
      p.velocity = velocity(vrng);
      s.particles.push_back(p);
    }
    sc.generated.push_back({first, s.particles.size(), at(g)});
  }
};

}  // namespace

Parsed parse_scenario_partial(const std::string& text, const std::string& file) {
  Parser p;
  p.file = file;
  p.sc.file = file;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    Parsed out;
    out.scenario.file = file;
    out.errors.push_back({{file, e.mark.line + 1, e.mark.column + 1}, "YAML syntax: " + e.msg});
    out.fatal = true;
    return out;
  }
  p.parse(root);
  return Parsed{std::move(p.sc), std::move(p.errors), std::move(p.flagged), p.fatal};
}

Parsed load_scenario_partial(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    Parsed out;
    out.scenario.file = path;
    out.errors.push_back({{path, 0, 0}, "cannot read the scenario file (does it exist?)"});
    out.fatal = true;
    return out;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scenario_partial(ss.str(), path);
}

Scenario parse_scenario(const std::string& text, const std::string& file) {
  Parsed p = parse_scenario_partial(text, file);
  if (!p.errors.empty()) throw InputError{p.errors};
  return std::move(p.scenario);
}

Scenario load_scenario(const std::string& path) {
  Parsed p = load_scenario_partial(path);
  if (!p.errors.empty()) throw InputError{p.errors};
  return std::move(p.scenario);
}

}  // namespace fracdem::io

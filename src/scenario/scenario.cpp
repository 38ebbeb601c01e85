// The scenario schema (every key in docs/scenario.md), a stage per part of it. Every problem is collected
// with its file position; an unknown key is an error that names the nearest valid key.
#include "scenario/scenario.hpp"

#include "scenario/parser.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fmt/format.h"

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

namespace detail {

// a year at a million steps a second: the step counters and the output grid stay exact integers
constexpr double kMaxSteps = 1e15;

// the top-level keys, the name and the dimension; false: nothing more can be read
bool Parser::read_dimension(const YAML::Node& root) {
  if (!root.IsMap()) {
    error(root, root.IsNull() ? "the file is empty: a scenario is a mapping of keys (name, dimension, time, contact, "
                                "particles, ...)"
                              : "a scenario is a mapping of keys (name, dimension, time, contact, particles, ...)");
    fatal = true;  // nothing more to check
    return false;
  }
  mapping(root, "the scenario", kTopKeys);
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
  return !fatal;
}

void Parser::read_time(const YAML::Node& root) {
  Spec& s = sc.spec;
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
      else if (t["end"] && s.step > 0.0 && (sc.end_time - s.start_time) / s.step > kMaxSteps)
        error(t["step"],
              fmt::format("time.step {} s takes {:.3g} steps to time.end; a run takes at most {:.0e}", s.step,
                          (sc.end_time - s.start_time) / s.step, kMaxSteps),
              "time.step");
    }
  } else {
    error(root, "no 'time' ({end: ..., step: ...} in seconds)", "time");
  }
}

void Parser::read_integrator(const YAML::Node& root) {
  Spec& s = sc.spec;
  if (root["integrator"]) {
    const auto integrator = choice<IntegratorKind>(root["integrator"], "integrator",
                                                   {{"verlet", IntegratorKind::Verlet},
                                                    {"rk4", IntegratorKind::RK4},
                                                    {"event-driven", IntegratorKind::EventDriven}});
    s.integrator = integrator.value_or(IntegratorKind::Verlet);
    if (!integrator) flagged.push_back("time.step");  // (what the step must be depends on the integrator)
  }
  if (root["gravity"]) s.gravity = vector(root["gravity"], "gravity").value_or(Vec3{});
  if (root["event_tolerance"]) s.event_tolerance = number(root["event_tolerance"], "event_tolerance");
}

void Parser::read_neighbor(const YAML::Node& root) {
  Spec& s = sc.spec;
  if (const YAML::Node nb = root["neighbor"]) {
    note("neighbor", nb);
    if (mapping(nb, "neighbor", {"method", "skin", "sort_every"})) {
      if (nb["method"])
        s.neighbor = choice<NeighborKind>(
                         nb["method"], "neighbor.method",
                         {{"verlet-list", NeighborKind::VerletList}, {"linked-cells", NeighborKind::LinkedCells}})
                         .value_or(NeighborKind::VerletList);
      s.skin = number(nb, "skin", "neighbor.skin");
      if (nb["sort_every"]) s.sort_every = integer(nb["sort_every"], "neighbor.sort_every").value_or(1000);
    }
  }
  // the bricks of a run on several processes: one count per dimension
  if (const YAML::Node d = root["decomposition"]) {
    note("decomposition", d);
    if (!d.IsSequence() || static_cast<int>(d.size()) != dim) {
      error(d, fmt::format("decomposition must be a list of {} whole numbers (the bricks along each axis)", dim),
            "decomposition");
      return;
    }
    std::array<int, 3> counts{1, 1, 1};
    for (int a = 0; a < dim; ++a) {
      const auto c = integer(d[a], fmt::format("decomposition[{}]", a));
      if (!c) return;
      counts[a] = static_cast<int>(std::clamp<std::int64_t>(*c, -1, 1 << 20));
    }
    s.decomposition = counts;
  }
  if (const YAML::Node r = root["rebalance"]) {
    note("rebalance", r);
    if (mapping(r, "rebalance", {"imbalance"})) {
      s.rebalance = number(r, "imbalance", "rebalance.imbalance");
      if (!s.rebalance && !r["imbalance"]) error(r, "rebalance needs imbalance (e.g. {imbalance: 1.2})", "rebalance");
    }
  }
}

void Parser::read_domain(const YAML::Node& root) {
  Spec& s = sc.spec;
  if (const YAML::Node d = root["domain"]) {
    note("domain", d);
    if (mapping(d, "domain", {"lower", "upper", "periodic", "outside", "shear"})) {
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
      if (d["outside"])
        ds.outside =
            choice<Outside>(d["outside"], "domain.outside", {{"stop", Outside::Stop}, {"remove", Outside::Remove}})
                .value_or(Outside::Stop);
      if (const YAML::Node sh = d["shear"]) ds.shear = read_shear(sh);
      s.domain = ds;
    }
  }
}

// domain.shear: {rate, flow, gradient, profile}
ShearSpec Parser::read_shear(const YAML::Node& sh) {
  ShearSpec out;
  note("domain.shear", sh);
  if (!mapping(sh, "domain.shear", {"rate", "flow", "gradient", "profile"})) return out;
  const std::vector<std::pair<std::string, int>> axes = {{"x", 0}, {"y", 1}, {"z", 2}};
  if (sh["rate"])
    out.rate = number(sh, "rate", "domain.shear.rate").value_or(0.0);
  else
    error(sh, "domain.shear has no 'rate' (the shear rate, 1/s)");
  if (sh["flow"]) out.flow = choice<int>(sh["flow"], "domain.shear.flow", axes).value_or(0);
  if (sh["gradient"]) out.gradient = choice<int>(sh["gradient"], "domain.shear.gradient", axes).value_or(1);
  if (sh["profile"]) out.profile = boolean(sh["profile"], "domain.shear.profile").value_or(true);
  return out;
}

// the contact law and the interactions that override it
void Parser::read_laws(const YAML::Node& root) {
  Spec& s = sc.spec;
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
        if (!list[k].IsMap()) {
          error(list[k], fmt::format("{} must be a map: {{between: [a, b], ...law keys}}", path), path);
          note(path, list[k]);
          s.interactions.emplace_back();
          continue;
        }
        Keys allowed = kLawKeys;
        allowed.push_back("between");
        InteractionSpec is;
        is.law = law(list[k], path, allowed);
        const YAML::Node b = list[k]["between"];
        note(path + ".between", b ? b : list[k]);
        // (an entry in error stays in the list, so that the others keep their indices, and is flagged:
        // the Spec's checks have nothing to add about it)
        if (!b || !b.IsSequence() || b.size() != 2)
          error(b ? b : list[k],
                fmt::format("{} needs between: [NAME, NAME] (two materials, or a material and a wall)", path), path);
        else
          is.between = {text(b[0], path + ".between").value_or(""), text(b[1], path + ".between").value_or("")};
        note(path + ".between", b ? b : list[k]);
        s.interactions.push_back(is);
      }
  }
}

void Parser::read_body_forces(const YAML::Node& root) {
  Spec& s = sc.spec;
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
            for (std::size_t q = 0; q < ids.size(); ++q) {
              const auto id = integer(ids[q], path + ".particles");
              if (id && (*id < 0 || *id > std::numeric_limits<std::int32_t>::max() - 1))
                error(ids[q], fmt::format("{}.particles: {} is not a particle id (ids run from 0 to {})", path, *id,
                                          std::numeric_limits<std::int32_t>::max() - 1));
              else if (id)
                bs.particles.push_back(static_cast<std::int32_t>(*id));
            }
        }
        s.body_forces.push_back(bs);
      }
  }
}

// materials: name -> {density}
void Parser::read_materials(const YAML::Node& root) {
  Spec& s = sc.spec;
  if (const YAML::Node mats = root["materials"]) {
    note("materials", mats);
    if (!mats.IsMap())
      error(mats, "materials must map names to {density: kg/m^3} (and young, poisson, restitution, friction)");
    else
      for (auto it = mats.begin(); it != mats.end(); ++it) {
        const std::string name = it->first.as<std::string>(), path = "materials." + name;
        note(path, it->second);
        if (!mapping(it->second, path, {"density", "young", "poisson", "restitution", "friction"})) continue;
        const auto rho = number(it->second, "density", path + ".density");
        if (!it->second["density"]) error(it->second, fmt::format("{} has no density (kg/m^3)", path), path);
        MaterialSpec ms{name, rho.value_or(0.0)};
        ms.young = number(it->second, "young", path + ".young");
        ms.poisson = number(it->second, "poisson", path + ".poisson");
        ms.restitution = number(it->second, "restitution", path + ".restitution");
        ms.friction = number(it->second, "friction", path + ".friction");
        s.materials.push_back(ms);
      }
  }
}

// particles: explicit list, then generators
void Parser::read_particles(const YAML::Node& root) {
  Spec& s = sc.spec;
  if (const YAML::Node list = root["particles"]) {
    note("particles", list);
    if (!list.IsSequence())
      error(list, "particles must be a list of {radius, mass, position, velocity, material}");
    else
      for (std::size_t k = 0; k < list.size(); ++k) {
        const std::string path = fmt::format("particles[{}]", k);
        const YAML::Node p = list[k];
        note(path, p);
        if (!mapping(p, path, {"material", "radius", "mass", "position", "velocity", "angular_velocity", "inertia"}))
          continue;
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
        if (const YAML::Node w = p["angular_velocity"]) {
          // 2-D: one number, the spin about z; 3-D: a vector
          if (dim == 2 && w.IsScalar())
            ps.angular_velocity.z = number(w, path + ".angular_velocity").value_or(0.0);
          else if (dim == 3)
            ps.angular_velocity = vector(w, path + ".angular_velocity").value_or(Vec3{});
          else
            error(w,
                  dim == 2 ? "angular_velocity in 2-D is one number: the spin about z (rad/s)"
                           : "in 1-D particles do not rotate: no angular_velocity",
                  path + ".angular_velocity");
        }
        ps.inertia = number(p, "inertia", path + ".inertia");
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
}

// particles entering and leaving during the run
void Parser::read_population(const YAML::Node& root) {
  Spec& s = sc.spec;
  if (const YAML::Node list = root["insert"]) {
    note("insert", list);
    if (!list.IsSequence())
      error(list, "insert must be a list of {region, particle, velocity, rate, count, start, seed}");
    else
      for (std::size_t k = 0; k < list.size(); ++k) insert(list[k], fmt::format("insert[{}]", k));
  }
  if (const YAML::Node list = root["remove"]) {
    note("remove", list);
    if (!list.IsSequence())
      error(list, "remove must be a list of {point, normal} planes (particles behind one leave the run)");
    else
      for (std::size_t k = 0; k < list.size(); ++k) {
        const std::string path = fmt::format("remove[{}]", k);
        const YAML::Node r = list[k];
        note(path, r);
        if (!mapping(r, path, {"point", "normal"})) continue;
        RemoveSpec rs;
        if (r["point"] && r["normal"]) {
          rs.point = vector(r["point"], path + ".point").value_or(Vec3{});
          rs.normal = vector(r["normal"], path + ".normal").value_or(Vec3{});
        } else {
          error(r, fmt::format("{} needs point and normal (particles behind the plane leave)", path), path);
        }
        s.removes.push_back(rs);
      }
  }
}

// the output directory, formats and intervals (every defaults to a hundredth of the run)
void Parser::read_output(const YAML::Node& root) {
  Spec& s = sc.spec;
  if (const YAML::Node o = root["output"]) {
    note("output", o);
    if (mapping(o, "output", {"directory", "every", "formats", "checkpoint_every"})) {
      if (o["directory"]) {
        sc.output.directory = text(o["directory"], "output.directory").value_or("out");
        if (sc.output.directory.empty()) {
          error(o["directory"], "output.directory is empty: give a directory (out/run1, say)", "output.directory");
          sc.output.directory = "out";
        }
      }
      sc.output.every = number(o, "every", "output.every").value_or(0.0);
      sc.output.checkpoint_every = number(o, "checkpoint_every", "output.checkpoint_every").value_or(0.0);
      if (o["every"] && !(sc.output.every > 0.0)) error(o["every"], "output.every must be positive (s between frames)");
      if (o["checkpoint_every"] && !(sc.output.checkpoint_every > 0.0))
        error(o["checkpoint_every"], "output.checkpoint_every must be positive (s)");
      if (const YAML::Node f = o["formats"]) {
        note("output.formats", f);
        sc.output.csv = sc.output.vtk = false;
        if (!f.IsSequence())
          error(f, "output.formats must be a list of csv, vtk, forces");
        else
          for (std::size_t q = 0; q < f.size(); ++q) {
            const auto which = choice<int>(f[q], "output.formats", {{"csv", 0}, {"vtk", 1}, {"forces", 2}});
            if (which == 0) sc.output.csv = true;
            if (which == 1) sc.output.vtk = true;
            if (which == 2) sc.output.forces = true;
          }
      }
    }
  }
  if (sc.output.every == 0.0 && sc.end_time > s.start_time) sc.output.every = (sc.end_time - s.start_time) / 100.0;
}

void Parser::parse(const YAML::Node& root) {
  // every vector's length depends on the dimension: nothing more to say without one
  if (!read_dimension(root)) return;
  sc.spec.dimension = dim;
  read_time(root);
  read_integrator(root);
  read_neighbor(root);
  read_domain(root);
  read_laws(root);
  read_walls(root);
  read_body_forces(root);
  read_materials(root);
  read_particles(root);
  read_population(root);
  read_output(root);
}

}  // namespace detail

}  // namespace fracdem::io

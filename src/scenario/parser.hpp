#pragma once
// The scenario reader's machinery, shared by scenario.cpp (the schema) and parse_generate.cpp
// (bulk particles): typed reads that record each field's file position and report problems.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/nearest.hpp"
#include "fmt/format.h"
#include "laws/list.hpp"
#include "scenario/scenario.hpp"

namespace fracdem::io::detail {

using Keys = std::vector<std::string>;

const Keys kTopKeys{"name",         "dimension",       "time",      "integrator",  "gravity",      "domain", "contact",
                    "interactions", "walls",           "materials", "particles",   "generate",     "insert", "remove",
                    "output",       "event_tolerance", "neighbor",  "body_forces", "decomposition",
                    "rebalance"};
const Keys kLawKeys{"law",
                    "alpha",
                    "contact_time",
                    "restitution",
                    "stiffness",
                    "damping",
                    "unloading_stiffness",
                    "history",
                    "history_tolerance",
                    "overlap",
                    "no_tension",
                    "friction",
                    "tangential_stiffness",
                    "tangential_damping",
                    "rolling_friction"};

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
    errors.push_back({at(n), std::move(msg), path});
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
    if (n["law"]) ls.kind = choice<laws::Kind>(n["law"], path + ".law", laws::named());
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
    if (n["overlap"])
      ls.overlap =
          choice<Overlap>(n["overlap"], path + ".overlap", {{"normal", Overlap::Normal}, {"vector", Overlap::Vector}});
    if (n["no_tension"]) ls.no_tension = boolean(n["no_tension"], path + ".no_tension");
    ls.friction = number(n, "friction", path + ".friction");
    ls.tangential_stiffness = number(n, "tangential_stiffness", path + ".tangential_stiffness");
    ls.tangential_damping = number(n, "tangential_damping", path + ".tangential_damping");
    ls.rolling_friction = number(n, "rolling_friction", path + ".rolling_friction");
    return ls;
  }

  void parse(const YAML::Node& root);
  // parse's stages, each a part of the schema (docs/scenario.md)
  bool read_dimension(const YAML::Node& root);
  void read_time(const YAML::Node& root);
  void read_integrator(const YAML::Node& root);
  void read_neighbor(const YAML::Node& root);
  void read_domain(const YAML::Node& root);
  ShearSpec read_shear(const YAML::Node& sh);
  void read_laws(const YAML::Node& root);
  void read_walls(const YAML::Node& root);
  void read_wall_shape(const YAML::Node& n, const std::string& path, const std::string& kind, WallSpec& ws);
  void read_wall_motion(const YAML::Node& w, const std::string& path, WallSpec& ws);
  void read_mesh(const YAML::Node& n, const std::string& path, WallSpec& ws);
  void read_body_forces(const YAML::Node& root);
  void read_materials(const YAML::Node& root);
  void read_particles(const YAML::Node& root);
  void read_population(const YAML::Node& root);
  void read_output(const YAML::Node& root);
  // whether `count` more particles fit this machine's memory (else an error at n)
  bool room_for(const YAML::Node& n, double count, const std::string& path);
  // a radius: a number, or {uniform: [min, max]}
  std::function<double(std::mt19937_64&)> radius_of(const YAML::Node& n, const std::string& path);
  void generate(const YAML::Node& g, const std::string& path);
  // generate's stages: a particle file, or a template particle, its velocities and its sites
  using Radius = std::function<double(std::mt19937_64&)>;
  using Velocity = std::function<Vec3(std::mt19937_64&)>;
  void generate_file(const YAML::Node& g, const std::string& path);
  bool generate_template(const YAML::Node& g, const std::string& path, ParticleSpec& proto, Radius& radius);
  bool generate_velocity(const YAML::Node& g, const std::string& path, Velocity& velocity, std::uint64_t& vseed);
  bool generate_lattice(const YAML::Node& lat, const std::string& path, std::uint64_t vseed, const Radius& radius,
                        std::vector<Vec3>& sites, std::vector<double>& radii);
  bool generate_random(const YAML::Node& rnd, const std::string& path, const Radius& radius, std::vector<Vec3>& sites,
                       std::vector<double>& radii);
  void insert(const YAML::Node& g, const std::string& path);
};

}  // namespace fracdem::io::detail

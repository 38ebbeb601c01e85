#pragma once
// What a simulation is made of. A Spec is what the user says (names, optional fields, physical
// units); compile() (simulation.hpp) validates it and builds the static Model and the initial
// State. The Model never changes during a run; stage functions read (const Model&, State&).
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fracdem/laws.hpp"
#include "fracdem/vec.hpp"
#include "fractional/caputo.hpp"

namespace fracdem {

enum class IntegratorKind : std::uint8_t { Verlet, RK4 };
enum class NeighborKind : std::uint8_t { LinkedCells, VerletList };

// ---------------------------------------------------------------------------------------------
// Spec: the user's description
// ---------------------------------------------------------------------------------------------

/// A contact law as the user gives it; every field optional so that an override changes only
/// what it names (merge() fills the rest from the default law).
struct LawSpec {
  std::optional<laws::Kind> kind;
  std::optional<double> alpha;                // fractional order, [0, 1]
  std::optional<double> stiffness;            // k: N/m (Hertz: N/m^1.5; Walton-Braun: loading k1)
  std::optional<double> damping;              // c: N s/m (Hertz: N s/m^1.5)
  std::optional<double> unloading_stiffness;  // Walton-Braun k2, N/m
  std::optional<double> contact_time;         // t_c, s: with restitution, gives k and c from m_eff
  std::optional<double> restitution;          // e in (0, 1]
  std::optional<fractional::Scheme> history;
  std::optional<double> history_tolerance;
  std::optional<bool> no_tension;  // the contact also ends when P reaches zero

  /// Fields set here win; the others come from `base`.
  LawSpec merged_over(const LawSpec& base) const;
};

/// A sinusoidal displacement of a wall: x(t) = A sin(2 pi f t + phase) along `direction`.
struct VibrationSpec {
  double amplitude = 0.0;         // m
  double frequency = 0.0;         // Hz
  double phase = 0.0;             // rad
  std::optional<Vec3> direction;  // unit; default the wall's normal
};

struct WallSpec {
  std::string name;
  Vec3 point;   // a point of the plane at t = 0, m
  Vec3 normal;  // into the domain (normalised by compile)
  std::optional<VibrationSpec> vibration;
};

/// A body force on a set of particles: F(t) = constant + amplitude sin(2 pi f t + phase), N.
struct BodyForceSpec {
  Vec3 constant, amplitude;
  double frequency = 0.0, phase = 0.0;
  std::vector<std::int32_t> particles;  // empty: every particle
};

struct ParticleSpec {
  double radius = 0.0;         // m
  std::optional<double> mass;  // kg; or from the material's density
  std::string material = "default";
  Vec3 position, velocity;  // m, m/s
};

struct InteractionSpec {
  std::array<std::string, 2> between;  // material or wall names
  LawSpec law;
};

struct DomainSpec {
  Vec3 lower, upper;  // m
  std::array<bool, 3> periodic{false, false, false};
};

struct Spec {
  int dimension = 3;
  double step = 0.0;  // s
  IntegratorKind integrator = IntegratorKind::Verlet;
  Vec3 gravity;  // m/s^2
  std::vector<BodyForceSpec> body_forces;
  std::optional<DomainSpec> domain;
  LawSpec contact;  // the default law
  std::vector<InteractionSpec> interactions;
  std::vector<WallSpec> walls;
  std::vector<std::pair<std::string, double>> materials;  // name, density kg/m^3
  std::vector<ParticleSpec> particles;
  std::optional<double> event_tolerance;  // eps, m; default 1e-9 of the smallest radius
  NeighborKind neighbor = NeighborKind::VerletList;
  std::optional<double> skin;  // m; default 0.1 of the largest diameter
  double start_time = 0.0;     // s
};

// ---------------------------------------------------------------------------------------------
// Model: built and validated once
// ---------------------------------------------------------------------------------------------

/// How a material pair (or material-wall pair) interacts: the law's kind and how its
/// coefficients follow from the pair's effective mass.
struct Interaction {
  laws::Kind kind = laws::Kind::Fractional;
  double alpha = 0.0;
  // coefficients given directly (by_contact_time false) or from (t_c, e) and m_eff
  bool by_contact_time = false;
  double stiffness = 0.0, damping = 0.0, unloading_stiffness = 0.0;
  double contact_time = 0.0, restitution = 1.0;
  bool no_tension = false;
  std::shared_ptr<const fractional::Caputo> caputo;  // fractional only

  /// The law's two coefficients for a pair of effective mass m_eff (kg):
  /// fractional {K, -}, spring-dashpot {k, c}, Hertz {k, c}, Walton-Braun {k1, k2}.
  std::array<double, 2> coefficients(double m_eff) const;
  /// The contact time these parameters imply for m_eff, s (the scale a step is judged by);
  /// `speed` is the impact speed, used by Hertz only.
  double implied_contact_time(double m_eff, double speed) const;
};

struct Wall {
  std::string name;
  Vec3 point, normal;                                // normal unit, into the domain
  double amplitude = 0.0, omega = 0.0, phase = 0.0;  // m, rad/s, rad
  Vec3 direction;                                    // of the vibration, unit
  /// Displacement and velocity of the plane at time t.
  Vec3 offset(double t) const;
  Vec3 velocity(double t) const;
};

struct BodyForce {
  Vec3 constant, amplitude;
  double omega = 0.0, phase = 0.0;
  std::vector<std::int32_t> particles;  // empty: all
  Vec3 at(double t) const;
};

struct Domain {
  bool bounded = false;  // whether lower/upper are given
  Vec3 lower, upper;
  std::array<bool, 3> periodic{false, false, false};
  Vec3 length() const { return upper - lower; }
};

struct Model {
  int dim = 3;
  // per particle, np
  std::vector<double> radius;    // m
  std::vector<double> mass;      // kg
  std::vector<double> inv_mass;  // 1/kg
  std::vector<std::int32_t> material;
  std::vector<std::string> material_names;
  std::vector<Wall> walls;
  // law tables: pair_law[a * nm + b], wall_law[a * nw + w] index into interactions
  std::vector<Interaction> interactions;
  std::vector<std::int32_t> pair_law, wall_law;
  Vec3 gravity;
  std::vector<BodyForce> body_forces;
  Domain domain;
  IntegratorKind integrator = IntegratorKind::Verlet;
  double dt = 0.0;   // s
  double eps = 0.0;  // event tolerance on the overlap, m
  NeighborKind neighbor = NeighborKind::VerletList;
  double skin = 0.0;                  // m
  double max_overlap_fraction = 0.5;  // an overlap beyond this fraction of the smaller radius is unstable
  double start_time = 0.0;
  // execution, not physics: results are the same bits for every value (not in the fingerprint)
  int threads = 1;

  std::size_t size() const { return radius.size(); }
  std::int32_t law_between(std::int32_t i, std::int32_t j) const {
    return pair_law[material[i] * material_names.size() + material[j]];
  }
  std::int32_t law_with_wall(std::int32_t i, std::int32_t w) const { return wall_law[material[i] * walls.size() + w]; }
};

}  // namespace fracdem

#pragma once
// What a simulation is made of. A Spec is what the user says (names, optional fields, physical
// units); compile() (simulation.hpp) validates it and builds the static Model and the initial
// State. The Model never changes during a run; stage functions read (const Model&, State&).
// Per-particle data lives in the State (particles.hpp); the Model keeps per-material, per-wall
// and per-interaction tables only.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fracdem/history.hpp"
#include "fracdem/laws.hpp"
#include "fracdem/vec.hpp"
#include "fracdem/walls.hpp"

namespace fracdem {
namespace fractional {
class Caputo;  // the Caputo operator of one fractional interaction (built by compile)
}

// EventDriven: hard spheres with instantaneous collisions of constant restitution (the reference the
// soft laws are compared with; docs/model.md)
enum class IntegratorKind : std::uint8_t { Verlet, RK4, EventDriven };
enum class NeighborKind : std::uint8_t { LinkedCells, VerletList };

/// A problem found in a Spec: `where` names the field ("particles[3].radius", "contact.alpha"),
/// `what` says what is wrong and what would be right.
struct Problem {
  std::string where;
  std::string what;
};

// ---------------------------------------------------------------------------------------------
// Spec: the user's description
// ---------------------------------------------------------------------------------------------

/// A contact law as the user gives it, its keys as the scenario names them (what each means is the
/// law's: `stiffness` is Hertz's coefficient of delta^1.5, Walton-Braun's loading k1); every field
/// optional so that an override changes only what it names (merged_over fills the rest from the
/// default law).
/// What the fractional law's Caputo derivative acts on (docs/model.md, "The fractional law"): the
/// scalar overlap, its force along the current normal (central), or the paper's vector overlap
/// zeta = delta e of eqs. 4-5, component by component (not central where the normal turns).
enum class Overlap : std::uint8_t { Normal = 0, Vector = 1 };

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
  std::optional<Overlap> overlap;  // fractional: normal (the default) or vector
  std::optional<bool> no_tension;  // the contact also ends when P reaches zero
  // friction (beside any normal law): absent or 0 everywhere, particles do not rotate
  std::optional<double> friction;              // Coulomb mu
  std::optional<double> tangential_stiffness;  // kt, N/m (Hertz: N/m^1.5, k_t = kt sqrt(delta))
  std::optional<double> tangential_damping;    // N s/m
  std::optional<double> rolling_friction;      // mu_r: |rolling torque| <= mu_r R_eff P

  /// Fields set here win; the others come from `base`.
  LawSpec merged_over(const LawSpec& base) const;
  /// This law with the parameters `kind` does not take cleared (each law declares the keys it takes).
  LawSpec only_params_of(laws::Kind kind) const;
};

/// A body force on a set of particles: F(t) = constant + amplitude sin(2 pi f t + phase), N.
struct BodyForceSpec {
  Vec3 constant, amplitude;
  double frequency = 0.0, phase = 0.0;
  std::vector<std::int64_t> particles;  // ids; empty: every particle
};

struct ParticleSpec {
  double radius = 0.0;         // m
  std::optional<double> mass;  // kg; or from the material's density
  std::string material = "default";
  Vec3 position, velocity;        // m, m/s
  Vec3 angular_velocity;          // rad/s (2-D: about z only)
  std::optional<double> inertia;  // kg m^2; default a solid sphere's 2/5 m r^2 (2-D: a disc's m r^2 / 2)
};

/// A material: its density, and what Hertz-Mindlin makes of a pair of materials (Young's modulus
/// and Poisson's ratio; the restitution and friction a pair takes where its law gives none: the
/// mean of its two materials').
struct MaterialSpec {
  std::string name;
  double density = 0.0;                             // kg/m^3
  std::optional<double> young{}, poisson{};         // Pa, -
  std::optional<double> restitution{}, friction{};  // -
};

struct InteractionSpec {
  std::array<std::string, 2> between;  // material or wall names
  LawSpec law;
};

/// Particles poured in during the run: the k-th (k = 0 .. count-1) is due at start + k / rate and
/// appears at a random place of the region (wholly inside it) where it overlaps nothing.
struct InsertSpec {
  Vec3 lower, upper;  // the region, m
  std::string material = "default";
  double radius_min = 0.0, radius_max = 0.0;  // m; uniform in [min, max] (equal: one radius)
  std::optional<double> mass;                 // kg; or from the material's density
  Vec3 velocity;                              // m/s
  double rate = 0.0;                          // particles per second
  std::int64_t count = 0;                     // in all
  double start = 0.0;                         // s
  std::uint64_t seed = 1;
  int attempts = 100;  // random places tried per particle and step before it waits a step
};

/// Particles leave the run once their centre is behind this plane (dot(x - point, normal) < 0).
struct RemoveSpec {
  Vec3 point, normal;
};

/// What happens to a particle whose centre leaves a bounded domain on a non-periodic axis.
enum class Outside : std::uint8_t {
  Stop,    // the run stops (LeftDomainError): a wall is missing, or the run went unstable
  Remove,  // the particle leaves the run, as behind a remove plane
};

/// Lees-Edwards shear: the periodic images above the box (along `gradient`) slide along `flow` at
/// rate * (the box's length along gradient), those below the other way, so that the box holds a
/// homogeneous simple shear flow u_flow = rate * (x_gradient - the box's middle) without walls.
struct ShearSpec {
  double rate = 0.0;    // 1/s
  int flow = 0;         // axis index
  int gradient = 1;     // axis index
  bool profile = true;  // the particles start in the flow: its velocity added to the given ones
};

struct DomainSpec {
  Vec3 lower, upper;  // m
  std::array<bool, 3> periodic{false, false, false};
  Outside outside = Outside::Stop;
  std::optional<ShearSpec> shear{};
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
  std::vector<MaterialSpec> materials;
  std::vector<ParticleSpec> particles;  // ids 0, 1, ... in this order
  std::vector<InsertSpec> inserts;
  std::vector<RemoveSpec> removes;
  std::optional<double> event_tolerance;  // eps, m; default 1e-9 of the smallest radius
  NeighborKind neighbor = NeighborKind::VerletList;
  std::optional<double> skin;      // m; default 0.1 of the largest diameter
  std::int64_t sort_every = 1000;  // steps between re-sorts of the particles in memory; 0: never
  double start_time = 0.0;         // s
  // a run on several processes: the bricks along x, y, z (their product the number of processes);
  // none: the grid with the least brick surface
  std::optional<std::array<int, 3>> decomposition;
  // re-cut the bricks (recursive coordinate bisection) when the most loaded process carries more
  // than this times the mean load; none: never
  std::optional<double> rebalance;
};

/// The Rayleigh time of a sphere of radius r (m), density rho (kg/m^3), Young's modulus E (Pa)
/// and Poisson's ratio nu: pi r sqrt(rho / G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu)), s.
double rayleigh_time(double radius, double density, double young, double poisson);

// ---------------------------------------------------------------------------------------------
// Model: built and validated once
// ---------------------------------------------------------------------------------------------

/// How a material pair (or material-wall pair) interacts: the law's kind, its keys as checked (each
/// law reads the ones it takes), and how its coefficients follow from the pair's effective mass.
struct Interaction {
  laws::Kind kind{};  // as the checks found it
  double alpha = 0.0;
  // coefficients given directly (by_contact_time false) or from (t_c, e) and m_eff
  bool by_contact_time = false;
  // fractional from (t_c, e) without alpha: a and K calibrated so that a binary contact has exactly
  // that restitution and duration (else, with alpha given, K = c^a k^(1-a) from the spring-dashpot's
  // k and c for (t_c, e), the paper's convention)
  bool calibrated = false;
  double calibrated_K = 0.0;  // calibrated: K per unit effective mass, N s^a / (m kg)
  double stiffness = 0.0, damping = 0.0, unloading_stiffness = 0.0;
  double contact_time = 0.0, restitution = 1.0;
  bool no_tension = false;
  double friction = 0.0, rolling_friction = 0.0;     // mu, mu_r
  double tangential_stiffness = 0.0;                 // given kt; 0: the default (friction_stiffness)
  double tangential_damping = 0.0;                   // N s/m
  std::shared_ptr<const fractional::Caputo> caputo;  // fractional only
  Overlap overlap = Overlap::Normal;                 // fractional only
  int components = 1;                       // histories per contact: 1, or the dimension for the vector overlap
  double young_eff = 0.0, shear_eff = 0.0;  // hertz-mindlin: the pair's E*, G* (Pa) from its materials
  std::int32_t origin = 0;                  // the scenario's law it is: 0 `contact`, k + 1 `interactions[k]`

  /// The law's two coefficients for a pair of effective mass m_eff (kg) and effective radius r_eff
  /// (m; a wall's pair: the particle's radius): fractional {K, -}, spring-dashpot {k, c}, Hertz
  /// {k, c}, Walton-Braun {k1, k2}, Hertz-Mindlin {k, c} (the only one r_eff changes). Call
  /// resolve() once the fields above are set: coefficients() is then a multiplication (it runs for
  /// every new contact).
  std::array<double, 2> coefficients(double m_eff, double r_eff = 1.0) const;
  void resolve();
  /// Whether coefficients() depends on the pair (from (t_c, e) and m_eff, or on r_eff); where not,
  /// it is fixed_coefficients() for every pair.
  bool coefficients_per_pair() const { return by_contact_time || per_pair_; }
  const double* fixed_coefficients() const { return resolved_.data(); }
  /// The contact time these parameters imply for m_eff, s (the scale a step is judged by);
  /// `speed` is the impact speed, used by the Hertz laws only.
  double implied_contact_time(double m_eff, double speed, double r_eff = 1.0) const;
  /// The pair's tangential and rolling stiffness {kt, kr} (Hertz: their coefficients of
  /// sqrt(delta)): kt as given, or 2/7 of the normal stiffness (Hertz: Mindlin's 8 G* a for
  /// Poisson's ratio 0.3); kr = 2.25 k_n mu_r^2 R_eff^2 (epsd2).
  std::array<double, 2> friction_stiffness(double m_eff, double r_eff) const;
  /// The normal stiffness k_n the friction defaults scale with (Hertz: the coefficient of
  /// sqrt(delta) in dP/d(delta), 3/2 k), N/m (Hertz: N/m^1.5).
  double normal_stiffness(double m_eff, double r_eff = 1.0) const;
  bool has_friction() const { return friction > 0.0 || rolling_friction > 0.0; }

 private:
  std::array<double, 2> resolved_{0.0, 0.0};  // per unit effective mass (from t_c, e), or the coefficients
  bool per_pair_ = false;                     // the law's coefficients follow from r_eff too
};

struct BodyForce {
  Vec3 constant, amplitude;
  double omega = 0.0, phase = 0.0;
  std::vector<std::int64_t> particles;  // ids; empty: all
  Vec3 at(double t) const;
};

struct Inserter {
  Vec3 lower, upper;  // the region, m
  std::int32_t material = 0;
  double radius_min = 0.0, radius_max = 0.0;  // m
  double mass = 0.0;                          // kg; 0: from the density and the radius
  double density = 0.0;                       // kg/m^3
  Vec3 velocity;                              // m/s
  double rate = 0.0, start = 0.0;             // 1/s, s
  std::int64_t count = 0;
  std::uint64_t seed = 1;
  int attempts = 100;
  /// The time particle k is due at, s.
  double due(std::int64_t k) const { return start + static_cast<double>(k) / rate; }
};

struct Remover {
  Vec3 point, normal;  // normal unit
};

/// Lees-Edwards shear of the domain (ShearSpec); rate 0 with flow < 0: none.
struct Shear {
  int flow = -1, gradient = -1;  // axis indices; -1: no shear
  double rate = 0.0;             // 1/s
  bool on() const { return flow >= 0; }
};

struct Domain {
  bool bounded = false;  // whether lower/upper are given
  Vec3 lower, upper;
  std::array<bool, 3> periodic{false, false, false};
  Outside outside = Outside::Stop;
  Shear shear;
  Vec3 length() const { return upper - lower; }
};

struct Model {
  int dim = 3;
  std::vector<std::string> material_names;
  std::vector<double> material_density;      // kg/m^3; 0 where none was given
  std::vector<MaterialSpec> material_props;  // per material, as given (Hertz-Mindlin's moduli)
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
  std::vector<Inserter> inserters;
  std::vector<Remover> removers;
  int contact_state_size = 0;          // doubles of law state per contact: the largest a law declares,
                                       // plus laws::friction_state_size(friction_half) where particles rotate
  bool rotation = false;               // some interaction has friction: particles carry angular velocity
  bool damped = false;                 // some law's force depends on the overlap's rate (a dashpot)
  int friction_offset = 0;             // where the friction state starts in a contact's state
  int vector_offset = -1;              // where a vector-overlap contact keeps its committed force
                                       // vector and normal (3 + 3 doubles) in its state; -1: none has
  int friction_half = 0;               // doubles of one half of it: 6 (the tangential spring and
                                       // force), or 12 where some law has rolling resistance
  std::uint64_t particles_digest = 0;  // of the initial particles (checkpoints belong to one set)
  // execution, not physics: results are the same bits for every value of threads; sort_every
  // changes the order of sums, not the physics (neither is in the fingerprint)
  int threads = 1;
  std::int64_t sort_every = 1000;
  std::optional<std::array<int, 3>> decomposition;  // Spec::decomposition (checked against the dimension)
  double rebalance = 0.0;                           // Spec::rebalance; 0: never

  /// The interaction between materials a and b, and between material a and wall w.
  std::int32_t law_between(std::int32_t a, std::int32_t b) const {
    return pair_law[static_cast<std::size_t>(a) * material_names.size() + static_cast<std::size_t>(b)];
  }
  std::int32_t law_with_wall(std::int32_t a, std::int32_t w) const {
    return wall_law[static_cast<std::size_t>(a) * walls.size() + static_cast<std::size_t>(w)];
  }
};

}  // namespace fracdem

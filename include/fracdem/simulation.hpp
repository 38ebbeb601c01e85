#pragma once
// The engine's entry points. A step reads (const Model&, State&): the signature says what changes.
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fracdem/model.hpp"
#include "fracdem/state.hpp"

namespace fracdem {

struct Compiled {
  Model model;
  State state;                    // the initial state, forces included
  std::vector<Problem> problems;  // errors: nothing may run when there is one
  std::vector<Problem> warnings;  // allowed, but the user should know
  bool ok() const { return problems.empty(); }
};

/// Validate a Spec and build its Model and initial State. Every problem is reported, not just
/// the first; `model` and `state` are meaningful only when ok().
Compiled compile(const Spec& spec);

/// The run became unstable (non-finite values, or an overlap beyond Model::max_overlap_fraction
/// of the smaller radius). The State is left exactly as it was at the start of the failing step.
class UnstableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A particle's centre left a bounded domain on a non-periodic axis (Domain::outside is Stop). The
/// State is at the end of the step in which it left (the step is whole; the particle is outside).
class LeftDomainError : public std::runtime_error {
 public:
  LeftDomainError(const std::string& what, std::int64_t particle) : std::runtime_error(what), id(particle) {}
  std::int64_t id;  // the particle's
};

/// Advance one step of model.dt with the model's integrator, locating every contact begin and
/// end inside the step and appending them to state.events; then remove the particles behind the
/// model's remove planes, insert those its inserters have due, and every Model::sort_every steps
/// re-sort the particles in memory along the cell grid. Throws UnstableError (the State as it was),
/// or LeftDomainError.
void step(const Model& model, State& state);

/// Why a State could not be a run of this Model (a contact joining particles beyond touching, a
/// pair with two contacts), or empty when it could. Checkpoints read back pass through this.
std::string inconsistency(const Model& model, const State& state);

/// A particle to add to a running State.
struct NewParticle {
  Vec3 position, velocity;     // m, m/s
  double radius = 0.0;         // m
  std::optional<double> mass;  // kg; or from the material's density
  std::int32_t material = 0;   // index into Model::material_names
};
/// Add a particle at the State's time; returns its id (the next unused one). Throws
/// std::invalid_argument (naming what is wrong) if it overlaps a particle or a wall, lies outside
/// a bounded domain, or its radius, mass or material are unusable.
std::int64_t insert_particle(const Model& model, State& state, const NewParticle& p);
/// Whether the smallest particle of inserter k (Model::inserters) finds a free place in its region
/// among the State's particles and the walls, in `tries` random places (from the inserter's seed,
/// apart from the draws of the run): false says the region is full, or behind a wall.
bool insertion_room(const Model& model, const State& state, std::size_t k, int tries);
/// Remove particle `id` from the run (its contacts end now). Returns false if it is not in the run.
bool remove_particle(const Model& model, State& state, std::int64_t id);

/// Give particles ids[q] the position (*positions)[q] and/or the velocity (*velocities)[q] (either
/// may be null) at the State's time. Only particles in no contact (touching, or released with
/// their memory held), and only positions where they overlap no particle and no wall, inside a
/// bounded domain: otherwise std::invalid_argument naming the particle, and nothing changes. The
/// kinetic energy the velocities bring counts as carried in (Diagnostics' balance stays closed).
void set_particles(const Model& model, State& state, const std::vector<std::int64_t>& ids,
                   const std::vector<Vec3>* positions, const std::vector<Vec3>* velocities);

struct Diagnostics {
  double time = 0.0;           // s
  double kinetic = 0.0;        // J
  double contact_work = 0.0;   // J, sum of int P d(delta) over every contact so far
  double external_work = 0.0;  // J, gravity, body forces and moving walls
  double energy_error = 0.0;   // kinetic + contact_work - external_work - initial kinetic, J
                               // (kinetic energy carried in and out by inserted and removed particles counted)
  double energy_scale = 0.0;   // J, the sum of the balance's terms' magnitudes: what energy_error is
                               // small against (0 only where nothing ever moved)
  Vec3 momentum;               // kg m/s
  std::int64_t contacts = 0;   // touching now (released contacts excluded)
  std::int64_t clusters = 0;   // groups of two or more particles joined by contacts
  std::int64_t particles = 0;  // in the run now
  // the packing's mean stress where the domain is bounded: (1/V) sum over touching particle pairs
  // of the force on j times the branch vector from i to j, symmetric part, compression positive;
  // xx, yy, zz, yz, xz, xy (Pa; 2-D: N/m; 1-D: N)
  std::array<double, 6> stress{};
  // under Lees-Edwards shear, the kinetic stress: (1/V) sum of m c c, c a particle's velocity less
  // the shear flow's at its place (Pa; 2-D: N/m), in the same order
  std::array<double, 6> kinetic_stress{};
};
Diagnostics diagnostics(const Model& model, const State& state);

/// A touching contact as outputs show it: partners by id (j: a wall as -1 - w), the normal force P
/// (positive repulsive), the tangential force on j (zero without friction), the contact point, and
/// the partners' centres (j's image next to i; for a wall, the contact point), the overlap and when
/// the contact began.
struct ContactForce {
  std::int64_t i = 0, j = 0;
  double normal = 0.0;
  double overlap = 0.0;  // m
  double begin = 0.0;    // the located begin t*, s
  Vec3 tangential, point, xi, xj;
};
/// Every touching contact, ordered by (i, j) ids (a particle's walls first).
std::vector<ContactForce> contact_forces(const Model& model, const State& state);

/// A wall as outputs show it: its reference point (a plane's point, a plate's centre, a cylinder's
/// axis point, a cone's apex) and its velocity, where they are now, and the force and the torque
/// about that point the particles exert on it through their touching contacts.
struct WallLoad {
  Vec3 point, velocity, force, torque;
};
/// Every wall's, in Model::walls order.
std::vector<WallLoad> wall_loads(const Model& model, const State& state);

/// Groups of particles (by id) connected by particle-particle contacts (walls do not join groups),
/// each sorted, groups ordered by their smallest member. Singletons are omitted.
std::vector<std::vector<std::int64_t>> clusters(const Model& model, const State& state);

}  // namespace fracdem

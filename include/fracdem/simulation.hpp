#pragma once
// The engine's entry points. A step reads (const Model&, State&): the signature says what changes.
#include <stdexcept>
#include <string>
#include <vector>

#include "fracdem/model.hpp"
#include "fracdem/state.hpp"

namespace fracdem {

/// A problem found in a Spec: `where` names the field ("particles[3].radius", "contact.alpha"),
/// `what` says what is wrong and what would be right.
struct Problem {
  std::string where;
  std::string what;
};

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
/// of the smaller radius): the state at the start of the failing step is kept.
class UnstableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Advance one step of model.dt with the model's integrator, locating every contact begin and
/// end inside the step and appending them to state.events. Throws UnstableError.
void step(const Model& model, State& state);

struct Diagnostics {
  double time = 0.0;           // s
  double kinetic = 0.0;        // J
  double contact_work = 0.0;   // J, sum of int P d(delta) over every contact so far
  double external_work = 0.0;  // J, gravity, body forces and moving walls
  double energy_error = 0.0;   // kinetic + contact_work - external_work - initial kinetic, J
  Vec3 momentum;               // kg m/s
  std::int64_t contacts = 0;   // touching now (released contacts excluded)
  std::int64_t clusters = 0;   // groups of two or more particles joined by contacts
};
Diagnostics diagnostics(const Model& model, const State& state);

/// Groups of particles connected by particle-particle contacts (walls do not join groups), each
/// sorted, groups ordered by their smallest member. Singletons are omitted.
std::vector<std::vector<std::int32_t>> clusters(const Model& model, const State& state);

}  // namespace fracdem

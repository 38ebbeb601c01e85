#pragma once
// The checks compile() makes of a Spec (model/build.hpp), grouped by what they check (core/checker.hpp
// collects what they find).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "core/checker.hpp"
#include "fmt/format.h"
#include "model/build.hpp"
#include "neighbor/box.hpp"

namespace fracdem::model {

using core::Checker;
using core::finite;
using core::usable;
/// v rounded down to two significant digits (a bound printed for the user to copy stays a bound).
double round_down(double v);

/// The law at `where` ("contact", "interactions[2]"): `merged` is the law with the default's
/// fields filled in, `own` the keys the user wrote there (only those can be refused there).
Interaction check_law(Checker& ck, const Spec& spec, const std::string& where, const LawSpec& merged,
                      const LawSpec& own);

/// A material's Hertz-Mindlin properties, where given: in range.
void check_material(Checker& ck, const MaterialSpec& ms);
/// Hertz-Mindlin's pair of materials a, b under the law `own` (as merged): E*, G*, and the
/// restitution and friction the law leaves to the materials (their mean), into `in`.
void material_pair(Checker& ck, const MaterialSpec& a, const MaterialSpec& b, const LawSpec& own, Interaction& in);

/// Wall `where` ("walls[2]") as the model holds it: its shape and motion checked and normalised
/// (a servo plane's stress area comes later, from the domain: servo_areas).
Wall check_wall(Checker& ck, const WallSpec& ws, const std::string& where, int dim, double start_time);
/// Each servo wall's target and gain as a force: a stress over its area (a plane's: the domain's
/// cross-section).
void servo_areas(Checker& ck, Model& m);

/// domain.shear into m.domain.shear (the domain and the step set first).
void check_shear(Checker& ck, Model& m, const ShearSpec& s);
/// decomposition and rebalance, into m.
void check_split(Checker& ck, const Spec& spec, Model& m);
/// With shear's `profile`: the flow's velocity added to every particle's (positions in the box).
void shear_profile(const Model& m, const ShearSpec& s, Particles& ps);

/// Where a particle's numbers were given, for check_mass's messages.
struct MassPaths {
  std::string radius, mass, velocity;
};
/// A particle's (or an inserter's) mass: given (`from_density` 0) or from a density, usable, and
/// its kinetic energy and weight finite. `who` names it in the message ("particle 3").
void check_mass(Checker& ck, const MassPaths& at, const std::string& who, double radius, double mass,
                double from_density, const Vec3& velocity, const Vec3& gravity);

/// The particles a scenario has, at the start or poured in, per material: the smallest mass,
/// radius and moment of inertia (infinite where there are none), and how many there can be.
struct Present {
  std::vector<double> lightest, smallest, least_inertia;  // kg, m, kg m^2
  std::vector<std::int64_t> count;
  explicit Present(std::size_t materials)
      : lightest(materials, INFINITY),
        smallest(materials, INFINITY),
        least_inertia(materials, INFINITY),
        count(materials, 0) {}
  void add(std::int32_t material, double mass, double radius, double inertia, std::int64_t n) {
    lightest[material] = std::min(lightest[material], mass);
    smallest[material] = std::min(smallest[material], radius);
    least_inertia[material] = std::min(least_inertia[material], inertia);
    count[material] += n;
  }
};

/// Each interaction's coefficients for the masses and radii present: finite and usable (walls
/// count as infinitely heavy and flat).
void check_coefficients(Checker& ck, const Model& m, const Present& present);

/// The step against the shortest time scale of every contact spring (normal, tangential, rolling)
/// for the lightest particles, and against the distance the fastest particle moves in one step.
void check_step(Checker& ck, const Model& m, const Particles& ps, const Present& present);

/// Where the particles are at the start (their positions in the box already): inside a bounded
/// domain, in front of every wall, overlapping no other (beyond the event tolerance); the insert
/// regions inside the domain.
void check_placement(Checker& ck, const Model& m, const Particles& ps, const neighbor::Box& box);

/// The event-driven integrator's hard spheres: what of the model they can keep, and what not.
void check_hard_spheres(Checker& ck, const Spec& spec, const Model& m, Particles& ps);

}  // namespace fracdem::model

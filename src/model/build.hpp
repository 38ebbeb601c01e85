#pragma once
// Spec -> Model and the initial particles, validating everything first
// (errors are values at the boundary). Every problem is collected; nothing is built from a broken
// Spec. simulation/ turns the result into the initial State (forces at the start).
#include <vector>

#include "fracdem/model.hpp"
#include "fracdem/particles.hpp"

namespace fracdem::model {

struct Built {
  Model model;
  Particles particles;  // the Spec's particles, ids 0, 1, ... in order
  std::vector<Problem> problems;
  std::vector<Problem> warnings;
};

Built build(const Spec& spec);

/// The mass of a sphere of radius r and density rho (spheres in every dimension).
double sphere_mass(double radius, double density);
/// The moment of inertia of a solid sphere (2/5 m r^2), or in 2-D of a disc (m r^2 / 2), kg m^2.
double solid_inertia(int dim, double mass, double radius);

}  // namespace fracdem::model

#pragma once
// The particles of a run, structure of arrays: one vector per field, all of the same length,
// index i in [0, size()). Indices change when particles are re-sorted in memory, inserted or
// removed; `id` is the particle's stable name for its whole life (never reused).
#include <cstdint>
#include <limits>
#include <vector>

#include "fracdem/vec.hpp"

namespace fracdem {

struct Particles {
  std::vector<Vec3> x;                 // position, m
  std::vector<Vec3> v;                 // velocity, m/s
  std::vector<Vec3> f;                 // total force at the State's time, N
  std::vector<double> radius;          // m
  std::vector<double> mass;            // kg
  std::vector<double> inv_mass;        // 1/kg
  std::vector<std::int32_t> material;  // index into Model::material_names
  std::vector<std::int64_t> id;        // stable id
  // each particle's share of the energy balance's work since it joined the run, J: of the contacts
  // it is the lower id of (and its walls'), int P d(delta); of external forces and moving walls on
  // it. Kept per particle so that a step adds to them without a sum over all particles (the sums
  // are taken when read: Diagnostics); State::contact_work and external_work hold the rest.
  std::vector<double> contact_work, external_work;
  // rotation, where the model has friction (Model::rotation); otherwise these stay empty
  bool rotating = false;
  std::vector<Vec3> w;              // angular velocity, rad/s (2-D: about z)
  std::vector<Vec3> torque;         // total torque at the State's time, N m
  std::vector<double> inv_inertia;  // 1/(kg m^2)
  // hard spheres (the event-driven integrator): when each last collided, for the TC rule
  // (docs/model.md); otherwise empty
  bool hard = false;
  std::vector<double> collided;  // s; -infinity: not yet

  std::size_t size() const { return x.size(); }
  /// Kinetic energy of particle i, translation and rotation, J.
  double kinetic(std::size_t i) const {
    const double e = 0.5 * mass[i] * dot(v[i], v[i]);
    return rotating && inv_inertia[i] > 0.0 ? e + 0.5 * dot(w[i], w[i]) / inv_inertia[i] : e;
  }
  /// apply(array) for every per-particle array in use (the rotation's and the hard spheres' where
  /// the run has them).
  template <class F>
  void each_array(F&& apply) {
    apply(x), apply(v), apply(f), apply(radius), apply(mass), apply(inv_mass), apply(material), apply(id);
    apply(contact_work), apply(external_work);
    if (rotating) apply(w), apply(torque), apply(inv_inertia);
    if (hard) apply(collided);
  }
  /// Room for n particles in every array (appending up to n then does not reallocate).
  void reserve(std::size_t n) {
    each_array([n](auto& a) { a.reserve(n); });
  }
  /// Append one particle (every field); returns its index.
  std::int32_t push_back(const Vec3& position, const Vec3& velocity, double r, double m, std::int32_t mat,
                         std::int64_t particle_id) {
    x.push_back(position), v.push_back(velocity), f.push_back(Vec3{});
    radius.push_back(r), mass.push_back(m), inv_mass.push_back(1.0 / m);
    material.push_back(mat), id.push_back(particle_id);
    contact_work.push_back(0.0), external_work.push_back(0.0);
    if (rotating) w.push_back(Vec3{}), torque.push_back(Vec3{}), inv_inertia.push_back(0.0);  // set by the caller
    if (hard) collided.push_back(-std::numeric_limits<double>::infinity());
    return static_cast<std::int32_t>(x.size()) - 1;
  }
  /// Apply a permutation: the particle now at index k was at index from[k] (every field).
  /// `scratch` is reused storage.
  template <class T>
  static void permute(std::vector<T>& a, const std::vector<std::int32_t>& from, std::vector<T>& scratch) {
    scratch.resize(from.size());
    for (std::size_t k = 0; k < from.size(); ++k) scratch[k] = a[from[k]];
    a.swap(scratch);
  }
};

}  // namespace fracdem

#include "tables.hpp"

namespace fracdem::python {

namespace {

struct ContactRow {
  std::int64_t i, j;
  double overlap, normal;
  double tangential[3], point[3];
  double begin;
};
struct EventRow {
  std::int8_t kind;
  std::int64_t i, j;
  double time, begin, max_overlap;
};
struct WallRow {
  double point[3], velocity[3], force[3], torque[3];
};

void put(double (&out)[3], const Vec3& a) { out[0] = a[0], out[1] = a[1], out[2] = a[2]; }

py::array_t<double> vec(const double* a, std::size_t n) {
  py::array_t<double> out(static_cast<py::ssize_t>(n));
  std::copy(a, a + n, out.mutable_data());
  return out;
}

}  // namespace

void register_dtypes() {
  PYBIND11_NUMPY_DTYPE(ContactRow, i, j, overlap, normal, tangential, point, begin);
  PYBIND11_NUMPY_DTYPE(EventRow, kind, i, j, time, begin, max_overlap);
  PYBIND11_NUMPY_DTYPE(WallRow, point, velocity, force, torque);
}

py::array contacts_array(const Model& m, const State& st) {
  const std::vector<ContactForce> cf = contact_forces(m, st);
  py::array_t<ContactRow> out(static_cast<py::ssize_t>(cf.size()));
  ContactRow* r = out.mutable_data();
  for (const ContactForce& c : cf) {
    r->i = c.i, r->j = c.j, r->overlap = c.overlap, r->normal = c.normal, r->begin = c.begin;
    put(r->tangential, c.tangential), put(r->point, c.point);
    ++r;
  }
  return out;
}

py::array events_array(const std::vector<ContactEvent>& events) {
  py::array_t<EventRow> out(static_cast<py::ssize_t>(events.size()));
  EventRow* r = out.mutable_data();
  for (const ContactEvent& e : events) {
    r->kind = e.type == ContactEvent::Type::Begin ? 0 : 1;
    r->i = e.i, r->j = e.j, r->time = e.time, r->begin = e.begin;
    r->max_overlap = e.type == ContactEvent::Type::End ? e.max_overlap : 0.0;
    ++r;
  }
  return out;
}

py::dict diagnostics_dict(const Model& m, const State& st) {
  const Diagnostics d = diagnostics(m, st);
  py::dict out;
  out["time"] = d.time, out["kinetic"] = d.kinetic, out["contact_work"] = d.contact_work;
  out["external_work"] = d.external_work, out["energy_error"] = d.energy_error;
  out["energy_scale"] = d.energy_scale;
  out["momentum"] = vec(&d.momentum.x, 3);
  out["contacts"] = d.contacts, out["clusters"] = d.clusters, out["particles"] = d.particles;
  out["stress"] = vec(d.stress.data(), 6), out["kinetic_stress"] = vec(d.kinetic_stress.data(), 6);
  return out;
}

py::list clusters_list(const Model& m, const State& st) {
  py::list out;
  for (const auto& c : clusters(m, st)) {
    py::array_t<std::int64_t> a(static_cast<py::ssize_t>(c.size()));
    std::copy(c.begin(), c.end(), a.mutable_data());
    out.append(a);
  }
  return out;
}

py::array walls_array(const Model& m, const State& st) {
  const std::vector<WallLoad> loads = wall_loads(m, st);
  py::array_t<WallRow> out(static_cast<py::ssize_t>(loads.size()));
  WallRow* r = out.mutable_data();
  for (const WallLoad& w : loads) {
    put(r->point, w.point), put(r->velocity, w.velocity), put(r->force, w.force), put(r->torque, w.torque);
    ++r;
  }
  return out;
}

}  // namespace fracdem::python

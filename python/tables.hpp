#pragma once
// What the Python module hands out as copies: the contacts and the events as numpy structured
// arrays, the diagnostics as a dict, the clusters as arrays of ids, the walls' loads.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <vector>

#include "fracdem/simulation.hpp"

namespace fracdem::python {

namespace py = pybind11;

/// Every touching contact, by (i, j): i, j (a wall as -1 - w), overlap, normal force, tangential
/// force on j, contact point, begin time.
py::array contacts_array(const Model& m, const State& st);
/// Begin and end events: kind (0 begin, 1 end), i, j, time, begin, max_overlap.
py::array events_array(const std::vector<ContactEvent>& events);
py::dict diagnostics_dict(const Model& m, const State& st);
py::list clusters_list(const Model& m, const State& st);
/// Per wall: point, velocity, force, torque.
py::array walls_array(const Model& m, const State& st);
/// Registers the structured arrays' dtypes (once, at import).
void register_dtypes();

}  // namespace fracdem::python

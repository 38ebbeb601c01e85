// fracdem._core: the engine for Python (docs/python.md). The package's pure-Python part (fracdem/)
// wraps it: scenarios from dicts, the exception classes, the docstrings users read.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "fmt/format.h"
#include "fracdem/version.hpp"
#include "fractional/calibrate.hpp"
#include "run/run.hpp"
#include "scenario/scenario.hpp"
#include "simulation.hpp"
#include "tables.hpp"

namespace py = pybind11;
using namespace fracdem;
using fracdem::python::Field;
using fracdem::python::Simulation;

namespace {

// A scenario read and compiled, ready to start any number of simulations.
struct ScenarioHandle {
  io::Loaded loaded;
  std::vector<std::string> warnings;
};

template <class Load>
ScenarioHandle scenario_from(Load&& load) {
  ScenarioHandle h;
  h.loaded = load([&](const io::Diagnostic& d) { h.warnings.push_back(io::format(d)); });
  return h;
}

// the package's exception classes (fracdem/errors.py), raised with the engine's messages
void raise(const char* name, const py::object& args) {
  const py::object cls = py::module_::import("fracdem.errors").attr(name);
  const py::object e = cls(*args);
  PyErr_SetObject(cls.ptr(), e.ptr());
}

void translate(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const io::InputError& e) {
    py::list problems;
    std::string message;
    for (const auto& d : e.diagnostics) {
      problems.append(py::make_tuple(d.where.file, d.where.line, d.where.column, d.key, d.message));
      message += (message.empty() ? "" : "\n") + io::format(d);
    }
    raise("ScenarioError", py::make_tuple(message, problems));
  } catch (const LeftDomainError& e) {
    raise("LeftDomainError", py::make_tuple(e.what(), e.id));
  } catch (const UnstableError& e) {
    raise("UnstableError", py::make_tuple(e.what()));
  }
}

// `fracdem calibrate --json`'s fields
py::dict calibrate(const fractional::CalibrationRequest& r) {
  const fractional::FractionalParameters p =
      fractional::calibrate(r, {"restitution", "contact_time", "alpha", "stiffness", "damping"});
  py::dict out;
  out["alpha"] = p.alpha, out["K"] = p.K, out["stiffness"] = p.stiffness, out["damping"] = p.damping;
  out["restitution"] = p.contact_time ? py::object(py::float_(p.restitution)) : py::none();
  out["contact_time"] = p.contact_time ? py::object(py::float_(*p.contact_time)) : py::none();
  out["ends"] = p.contact_time.has_value();
  return out;
}

std::vector<Vec3> vectors(const py::array_t<double, py::array::c_style | py::array::forcecast>& a, std::size_t n,
                          const char* what) {
  if (a.ndim() != 2 || a.shape(1) < 1 || a.shape(1) > 3 || static_cast<std::size_t>(a.shape(0)) != n)
    throw std::invalid_argument(fmt::format("{} must be an array of shape ({}, 3) (or ({}, 2) in 2-D)", what, n, n));
  const auto c = static_cast<std::size_t>(a.shape(1));
  std::vector<Vec3> out(n);
  const double* p = a.data();
  for (std::size_t q = 0; q < n; ++q)
    for (std::size_t k = 0; k < c; ++k) out[q][static_cast<int>(k)] = p[c * q + k];
  return out;
}

// what a simulation is now: its time, its size, where its files go, how it stands
void bind_state(py::class_<Simulation>& cls) {
  cls.def_property_readonly("finished", [](Simulation& s) { return s.driver().finished(); })
      .def_property_readonly("time", [](Simulation& s) { return s.state().time; })
      .def_property_readonly("steps", [](Simulation& s) { return s.state().step; })
      .def_property_readonly("dt", [](Simulation& s) { return s.model().dt; })
      .def_property_readonly("dim", [](Simulation& s) { return s.model().dim; })
      .def_property_readonly("end_time", [](Simulation& s) { return s.driver().scenario().end_time; })
      .def_property_readonly("size", [](Simulation& s) { return s.state().owned(); })
      .def_property_readonly("next_id", [](Simulation& s) { return s.state().next_id; })
      .def_property_readonly("directory",
                             [](Simulation& s) {
                               return s.driver().writes() ? py::object(py::str(s.driver().result().directory))
                                                          : py::none();
                             })
      .def_property_readonly("materials", [](Simulation& s) { return s.model().material_names; })
      .def_property_readonly("wall_names",
                             [](Simulation& s) {
                               std::vector<std::string> out;
                               for (const Wall& w : s.model().walls) out.push_back(w.name);
                               return out;
                             })
      .def_property_readonly("status", [](Simulation& s) {
        switch (s.driver().result().status) {
          case io::RunStatus::Completed:
            return s.driver().finished() ? "finished" : "running";
          case io::RunStatus::Interrupted:
            return "interrupted";
          case io::RunStatus::Unstable:
            return "unstable";
          case io::RunStatus::LeftDomain:
            return "left_domain";
        }
        return "running";
      });
  ;
}

void bind_simulation(py::module_& m) {
  py::enum_<Field>(m, "Field")
      .value("position", Field::Position)
      .value("velocity", Field::Velocity)
      .value("force", Field::Force)
      .value("spin", Field::Spin)
      .value("radius", Field::Radius)
      .value("mass", Field::Mass)
      .value("id", Field::Id)
      .value("material", Field::Material);
  py::class_<Simulation> cls(m, "Simulation");
  cls.def(py::init([](const ScenarioHandle& sc, bool write, std::optional<std::string> output,
                      std::optional<std::string> resume, int threads, bool keep_events) {
            if (threads < 1) throw std::invalid_argument(fmt::format("threads must be at least 1, got {}", threads));
            return std::make_unique<Simulation>(sc.loaded, write, std::move(output), std::move(resume), threads,
                                                keep_events);
          }),
          py::arg("scenario"), py::arg("write"), py::arg("output"), py::arg("resume"), py::arg("threads"),
          py::arg("keep_events"))
      .def("view", &Simulation::view)
      .def("address", &Simulation::address)
      .def_property_readonly("generation", &Simulation::generation)
      .def("advance", &Simulation::advance, py::arg("n"), py::arg("until"), py::arg("callback"), py::arg("every"))
      .def("events", [](Simulation& s) { return python::events_array(s.take_events()); })
      .def_property_readonly("keeps_events", &Simulation::keeps_events)
      .def("contacts", [](Simulation& s) { return python::contacts_array(s.model(), s.state()); })
      .def("diagnostics", [](Simulation& s) { return python::diagnostics_dict(s.model(), s.state()); })
      .def("clusters", [](Simulation& s) { return python::clusters_list(s.model(), s.state()); })
      .def("walls", [](Simulation& s) { return python::walls_array(s.model(), s.state()); })
      .def("rows",
           [](Simulation& s, const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& ids) {
             py::array_t<std::int64_t> out(ids.size());
             for (py::ssize_t q = 0; q < ids.size(); ++q) out.mutable_data()[q] = s.state().index_of(ids.data()[q]);
             return out;
           })
      .def("set",
           [](Simulation& s, const std::vector<std::int64_t>& ids, const py::object& x, const py::object& v) {
             std::vector<Vec3> xs, vs;
             if (!x.is_none()) xs = vectors(x.cast<py::array_t<double>>(), ids.size(), "positions");
             if (!v.is_none()) vs = vectors(v.cast<py::array_t<double>>(), ids.size(), "velocities");
             s.set(ids, x.is_none() ? nullptr : &xs, v.is_none() ? nullptr : &vs);
           })
      .def("insert",
           [](Simulation& s, const std::array<double, 3>& x, const std::array<double, 3>& v, double radius,
              std::optional<double> mass, int material) {
             NewParticle p;
             p.position = Vec3{x[0], x[1], x[2]}, p.velocity = Vec3{v[0], v[1], v[2]};
             p.radius = radius, p.mass = mass, p.material = material;
             return s.insert(p);
           })
      .def("remove", &Simulation::remove)
      .def("save", &Simulation::save)
      .def("finish", &Simulation::finish);
  bind_state(cls);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "fracdem's engine (use the fracdem package, not this module)";
  m.attr("__version__") = fracdem::kVersion;
  python::register_dtypes();
  py::register_exception_translator(translate);
  py::class_<ScenarioHandle>(m, "Scenario")
      .def_static("from_file",
                  [](const std::string& path) {
                    return scenario_from([&](const auto& w) { return io::load_and_compile(path, w); });
                  })
      .def_static("from_text",
                  [](const std::string& text, const std::string& file) {
                    return scenario_from([&](const auto& w) {
                      return io::compile_parsed(io::parse_scenario_partial(text, file), file, w);
                    });
                  })
      .def_property_readonly("name", [](const ScenarioHandle& h) { return h.loaded.scenario.name; })
      .def_property_readonly("file", [](const ScenarioHandle& h) { return h.loaded.scenario.file; })
      .def_property_readonly("end_time", [](const ScenarioHandle& h) { return h.loaded.scenario.end_time; })
      .def_property_readonly("dt", [](const ScenarioHandle& h) { return h.loaded.compiled.model.dt; })
      .def_property_readonly("dim", [](const ScenarioHandle& h) { return h.loaded.compiled.model.dim; })
      .def_property_readonly("particles",
                             [](const ScenarioHandle& h) { return h.loaded.compiled.state.particles.size(); })
      .def_property_readonly("output_directory",
                             [](const ScenarioHandle& h) { return h.loaded.scenario.output.directory; })
      .def_property_readonly("warnings", [](const ScenarioHandle& h) { return h.warnings; });
  bind_simulation(m);
  m.def(
      "calibrate",
      [](std::optional<double> e, std::optional<double> tc, std::optional<double> alpha, std::optional<double> k,
         std::optional<double> c, double mass, std::optional<double> mass2) {
        return calibrate({e, tc, alpha, k, c, mass2, mass});
      },
      py::arg("restitution"), py::arg("contact_time"), py::arg("alpha"), py::arg("stiffness"), py::arg("damping"),
      py::arg("mass"), py::arg("mass2"));
}

// Python bindings (pybind11) for Debian's /usr/bin/python3: the dam-break
// geometry, the parameters of every component, the solver with every() and
// run_until(), and the particle fields as NumPy views. Library errors arrive
// as Python exceptions with the library's messages: ValueError for bad
// parameters (mps::InvalidArgument), mps.SimulationError for run-time stops;
// Ctrl-C stops a run cleanly after the current step (KeyboardInterrupt).
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mps/mps.hpp"

namespace py = pybind11;

namespace {

using Model = mps::model<2>;
using Params = mps::Parameters<Model>;
using Sim = mps::Solver<Model>;
using Dam = mps::geometry::DamBreak<double>;

// Every described parameter as "slot.key" -> pointer, for dict-like access.
struct Field {
  mps::Spec spec;
  double* number = nullptr;
  int* integer = nullptr;
  bool* flag = nullptr;
};

std::map<std::string, Field> fields(Params& p) {
  std::map<std::string, Field> out;
  p.for_each_part([&](std::string_view slot, std::string_view, auto& part) {
    mps::for_each_field(part, [&](const mps::Spec& s, auto& v) {
      Field f{s};
      using T = std::remove_cvref_t<decltype(v)>;
      if constexpr (std::is_same_v<T, bool>)
        f.flag = &v;
      else if constexpr (std::is_same_v<T, int>)
        f.integer = &v;
      else
        f.number = &v;
      out.emplace(std::string(slot) + "." + std::string(s.key), f);
    });
  });
  return out;
}

struct PyParameters {
  Params p;
  explicit PyParameters(const std::string& scheme) {
    if (scheme != "wc-mps")
      throw mps::InvalidArgument("scheme '" + scheme + "' is not available from Python yet; this module has: wc-mps");
  }
  py::object get(const std::string& key) {
    auto all = fields(p);
    const auto it = all.find(key);
    if (it == all.end()) throw py::key_error("no parameter '" + key + "'; see Parameters.keys()");
    const auto& f = it->second;
    if (f.flag) return py::bool_(*f.flag);
    if (f.integer) return py::int_(*f.integer);
    return py::float_(*f.number);
  }
  void set(const std::string& key, py::object value) {
    auto all = fields(p);
    const auto it = all.find(key);
    if (it == all.end()) throw py::key_error("no parameter '" + key + "'; see Parameters.keys()");
    auto& f = it->second;
    if (f.flag)
      *f.flag = value.cast<bool>();
    else if (f.integer)
      *f.integer = value.cast<int>();
    else
      *f.number = value.cast<double>();
  }
  std::vector<std::string> keys() {
    std::vector<std::string> k;
    for (const auto& [key, f] : fields(p)) k.push_back(key);
    return k;
  }
};

// Owns the solver and the frame series written from Python.
struct PySolver {
  std::unique_ptr<Sim> sim;
  std::map<std::string, std::unique_ptr<mps::io::VtuSeries>> series;

  PySolver(const Dam& dam, PyParameters& prm) {
    Params p = prm.p;
    auto particles = dam.prepare(p);
    sim = std::make_unique<Sim>(std::move(particles), p, dam.moving_walls());
    // Ctrl-C: Python's handler only sets a flag; this runs it after each step
    // and ends the run with KeyboardInterrupt, the state complete.
    sim->every(0, [](const Sim&) {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    });
  }

  template <class T>
  py::array view(py::handle self, const T* data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides) {
    py::array a(py::dtype::of<T>(), std::move(shape), std::move(strides), data, self);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
  }
};

}  // namespace

PYBIND11_MODULE(mps, m) {
  m.doc() = "mps: the Moving Particle Semi-implicit method (WC-MPS), Python bindings of the C++ library";
  m.attr("__version__") = mps::version_string;
  m.attr("schemes") = std::vector<std::string>{"wc-mps"};
  static py::exception<mps::SimulationError> simulation_error(m, "SimulationError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const mps::SimulationError& e) {
      simulation_error(e.what());
    } catch (const mps::InvalidArgument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  py::class_<Dam>(m, "DamBreak", "A 2D dam break in a rectangular tank; lengths in m, speeds in m/s")
      .def(py::init([](double tank_length, double tank_height, double column_length, double column_height,
                       double downstream_depth, double gate_speed) {
             Dam d{.tank_length = tank_length, .tank_height = tank_height, .column_length = column_length,
                   .column_height = column_height, .downstream_depth = downstream_depth, .gate_speed = gate_speed};
             return d;
           }),
           py::kw_only(), py::arg("tank_length"), py::arg("tank_height"), py::arg("column_length"),
           py::arg("column_height"), py::arg("downstream_depth") = 0.0, py::arg("gate_speed") = 0.0)
      .def_readwrite("tank_length", &Dam::tank_length)
      .def_readwrite("tank_height", &Dam::tank_height)
      .def_readwrite("column_length", &Dam::column_length)
      .def_readwrite("column_height", &Dam::column_height)
      .def_readwrite("downstream_depth", &Dam::downstream_depth)
      .def_readwrite("gate_speed", &Dam::gate_speed)
      .def("validate", &Dam::validate, py::arg("spacing"), "raises ValueError for a geometry that cannot be built");

  py::class_<PyParameters>(m, "Parameters",
                           "Every parameter of the model (SI units): p.spacing, or p['slot.key'] for a component's")
      .def(py::init<const std::string&>(), py::arg("scheme") = "wc-mps")
      .def_property(
          "spacing", [](const PyParameters& p) { return p.p.spacing; },
          [](PyParameters& p, double v) { p.p.spacing = v; }, "initial particle spacing l0 [m]")
      .def_property(
          "re_over_l0", [](const PyParameters& p) { return p.p.re_over_l0; },
          [](PyParameters& p, double v) { p.p.re_over_l0 = v; }, "kernel effective radius / l0")
      .def_property(
          "gravity", [](const PyParameters& p) { return std::vector<double>{p.p.gravity[0], p.p.gravity[1]}; },
          [](PyParameters& p, std::vector<double> g) {
            if (g.size() != 2) throw mps::InvalidArgument("gravity needs 2 components [m/s^2]");
            p.p.gravity = mps::Vec<2>(g[0], g[1]);
          },
          "gravity [m/s^2]")
      .def("keys", &PyParameters::keys, "the 'slot.key' names of every parameter")
      .def("__getitem__", &PyParameters::get)
      .def("__setitem__", &PyParameters::set)
      .def("to_dict", [](PyParameters& p) {
        py::dict d;
        for (const auto& k : p.keys()) d[py::str(k)] = p.get(k);
        return d;
      });

  py::class_<PySolver>(m, "Solver", "The WC-MPS solver on a dam break; particle fields are read-only NumPy views")
      .def(py::init<const Dam&, PyParameters&>(), py::arg("dam"), py::arg("parameters"))
      .def_property_readonly("time", [](const PySolver& s) { return s.sim->time(); }, "simulated time [s]")
      .def_property_readonly("steps", [](const PySolver& s) { return s.sim->steps(); })
      .def_property_readonly("dt", [](const PySolver& s) { return s.sim->dt(); }, "last time step [s]")
      .def_property_readonly("n0", [](const PySolver& s) { return s.sim->reference().n0; })
      .def_property_readonly("spacing", [](const PySolver& s) { return s.sim->parameters().spacing; })
      .def_property_readonly("components", [](const PySolver&) {
        py::dict d;
        for (const auto& [slot, name] : Sim::components()) d[py::str(slot)] = name;
        return d;
      })
      .def_property_readonly("warnings", [](const PySolver& s) { return s.sim->warnings(); })
      .def_property_readonly(
          "positions",
          [](py::object self) {
            auto& s = self.cast<PySolver&>();
            const auto& x = s.sim->particles().x;
            return s.view(self, x.data(), {x.cols(), 2}, {2 * 8, 8});
          },
          "positions [m], shape (N, 2); a view valid until the next step")
      .def_property_readonly(
          "velocities",
          [](py::object self) {
            auto& s = self.cast<PySolver&>();
            const auto& u = s.sim->particles().u;
            return s.view(self, u.data(), {u.cols(), 2}, {2 * 8, 8});
          },
          "velocities [m/s], shape (N, 2)")
      .def_property_readonly(
          "pressure",
          [](py::object self) {
            auto& s = self.cast<PySolver&>();
            const auto& p = s.sim->particles().p;
            return s.view(self, p.data(), {p.size()}, {8});
          },
          "pressure [Pa], shape (N,)")
      .def_property_readonly(
          "kind",
          [](py::object self) {
            auto& s = self.cast<PySolver&>();
            const auto& k = s.sim->particles().kind;
            return s.view(self, reinterpret_cast<const std::uint8_t*>(k.data()), {py::ssize_t(k.size())}, {1});
          },
          "0 fluid, 1 wall, 2 dummy; shape (N,)")
      .def_property_readonly(
          "id",
          [](py::object self) {
            auto& s = self.cast<PySolver&>();
            const auto& id = s.sim->particles().id;
            return s.view(self, id.data(), {py::ssize_t(id.size())}, {8});
          },
          "stable particle ids (particles are reordered by cell now and then); shape (N,)")
      .def(
          "every",
          [](py::object self, double interval, py::function f) {
            auto* s = &self.cast<PySolver&>();
            s->sim->every(interval, [s, f](const Sim&) { f(py::cast(s, py::return_value_policy::reference)); });
          },
          py::arg("interval"), py::arg("callback"),
          "calls callback(solver) now and every `interval` s of simulated time (0: every step)")
      .def("step", [](PySolver& s) { s.sim->step(); })
      .def("run_until", [](PySolver& s, double t) { s.sim->run_until(t); }, py::arg("end_time"))
      .def(
          "write_frame",
          [](PySolver& s, const std::string& folder, const std::string& name) {
            auto& series = s.series[folder + "/" + name];
            if (!series) {
              mps::harness::prepare_output(folder);
              series = std::make_unique<mps::io::VtuSeries>(folder, name);
            }
            series->write(s.sim->particles(), s.sim->reference().n0, double(s.sim->time()));
          },
          py::arg("folder"), py::arg("name") = "frames", "appends a VTU frame to FOLDER/NAME.pvd (ParaView)")
      .def("save_checkpoint", [](const PySolver& s, const std::string& path) { s.sim->save_checkpoint(path); })
      .def("restore", [](PySolver& s, const std::string& path) { s.sim->restore(path); });

  m.def(
      "surge_front", [](const PySolver& s) { return mps::probes::surge_front(s.sim->particles(), s.sim->parameters().spacing); },
      py::arg("solver"), "surge front x [m] from the upstream wall (droplets beyond a 2 l0 gap ignored)");
  m.def(
      "water_level",
      [](const PySolver& s, double x0, double x1) {
        return mps::probes::water_level(s.sim->particles(), x0, x1, s.sim->parameters().spacing);
      },
      py::arg("solver"), py::arg("x0"), py::arg("x1"), "free-surface height [m] in the strip x0 <= x < x1");
}

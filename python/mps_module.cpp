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
#include <variant>
#include <vector>

#include "mps/mps.hpp"

namespace py = pybind11;

namespace {

using WcParams = mps::Parameters<mps::model<2>>;
using DeltaParams = mps::Parameters<mps::delta_wc_mps_model<2>>;
using ImplicitParams = mps::Parameters<mps::semi_implicit_model<2>>;
using AnyParams = std::variant<WcParams, DeltaParams, ImplicitParams>;
using Dam = mps::geometry::DamBreak<double>;

// Every described parameter as "slot.key" -> pointer, for dict-like access.
struct Field {
  mps::Spec spec;
  double* number = nullptr;
  int* integer = nullptr;
  bool* flag = nullptr;
};

template <class Params>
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
  AnyParams p;
  std::string scheme;
  explicit PyParameters(const std::string& name) : scheme(name) {
    if (name == "implicit-mps")
      p = ImplicitParams{};
    else if (name == "delta-wc-mps")
      p = DeltaParams{};
    else if (name != "wc-mps")
      throw mps::InvalidArgument("scheme '" + name +
                                 "' is not available; this module has: wc-mps, delta-wc-mps, implicit-mps");
  }
  template <class F>
  decltype(auto) visit(F&& f) {
    return std::visit(std::forward<F>(f), p);
  }
  std::map<std::string, Field> all() {
    return visit([](auto& q) { return fields(q); });
  }
  py::object get(const std::string& key) {
    auto all = this->all();
    const auto it = all.find(key);
    if (it == all.end()) throw py::key_error("no parameter '" + key + "'; see Parameters.keys()");
    const auto& f = it->second;
    if (f.flag) return py::bool_(*f.flag);
    if (f.integer) return py::int_(*f.integer);
    return py::float_(*f.number);
  }
  void set(const std::string& key, py::object value) {
    auto all = this->all();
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
    for (const auto& [key, f] : all()) k.push_back(key);
    return k;
  }
};

// Owns the solver (of the chosen scheme) and the frame series written from Python.
struct PySolver {
  std::variant<std::unique_ptr<mps::Solver<mps::model<2>>>, std::unique_ptr<mps::Solver<mps::delta_wc_mps_model<2>>>,
               std::unique_ptr<mps::Solver<mps::semi_implicit_model<2>>>>
      sim;
  std::map<std::string, std::unique_ptr<mps::io::VtuSeries>> series;

  PySolver(const Dam& dam, PyParameters& prm) {
    prm.visit([&](auto q) {
      using Sim = mps::Solver<typename decltype(q)::model_type>;
      auto particles = dam.prepare(q);
      auto made = std::make_unique<Sim>(std::move(particles), q, dam.moving_walls());
      // Ctrl-C: Python's handler only sets a flag; this runs it after each step
      // and ends the run with KeyboardInterrupt, the state complete.
      made->every(0, [](const Sim&) {
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      });
      sim = std::move(made);
    });
  }
  template <class F>
  decltype(auto) with(F&& f) const {
    return std::visit([&](const auto& s) -> decltype(auto) { return f(*s); }, sim);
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
  m.attr("schemes") = std::vector<std::string>{"wc-mps", "delta-wc-mps", "implicit-mps"};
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
          "spacing", [](PyParameters& p) { return p.visit([](auto& q) { return double(q.spacing); }); },
          [](PyParameters& p, double v) { p.visit([&](auto& q) { q.spacing = v; }); }, "initial particle spacing l0 [m]")
      .def_property(
          "re_over_l0", [](PyParameters& p) { return p.visit([](auto& q) { return double(q.re_over_l0); }); },
          [](PyParameters& p, double v) { p.visit([&](auto& q) { q.re_over_l0 = v; }); }, "kernel effective radius / l0")
      .def_property(
          "gravity",
          [](PyParameters& p) { return p.visit([](auto& q) { return std::vector<double>{q.gravity[0], q.gravity[1]}; }); },
          [](PyParameters& p, std::vector<double> g) {
            if (g.size() != 2) throw mps::InvalidArgument("gravity needs 2 components [m/s^2]");
            p.visit([&](auto& q) { q.gravity = mps::Vec<2>(g[0], g[1]); });
          },
          "gravity [m/s^2]")
      .def_readonly("scheme", &PyParameters::scheme)
      .def("keys", &PyParameters::keys, "the 'slot.key' names of every parameter")
      .def("__getitem__", &PyParameters::get)
      .def("__setitem__", &PyParameters::set)
      .def("to_dict", [](PyParameters& p) {
        py::dict d;
        for (const auto& k : p.keys()) d[py::str(k)] = p.get(k);
        return d;
      });

  py::class_<PySolver>(m, "Solver",
                       "The solver (the parameters' scheme) on a dam break; particle fields are read-only NumPy views")
      .def(py::init<const Dam&, PyParameters&>(), py::arg("dam"), py::arg("parameters"))
      .def_property_readonly("time", [](const PySolver& s) { return s.with([](auto& q) { return double(q.time()); }); },
                             "simulated time [s]")
      .def_property_readonly("steps", [](const PySolver& s) { return s.with([](auto& q) { return q.steps(); }); })
      .def_property_readonly("dt", [](const PySolver& s) { return s.with([](auto& q) { return double(q.dt()); }); },
                             "last time step [s]")
      .def_property_readonly("n0", [](const PySolver& s) { return s.with([](auto& q) { return q.reference().n0; }); })
      .def_property_readonly("spacing",
                             [](const PySolver& s) { return s.with([](auto& q) { return q.parameters().spacing; }); })
      .def_property_readonly("components",
                             [](const PySolver& s) {
                               py::dict d;
                               s.with([&](auto& q) {
                                 for (const auto& [slot, name] : q.components()) d[py::str(slot)] = name;
                                 return 0;
                               });
                               return d;
                             })
      .def_property_readonly("warnings", [](const PySolver& s) { return s.with([](auto& q) { return q.warnings(); }); })
      .def_property_readonly(
          "pressure_solver",
          [](const PySolver& s) {
            py::dict d;
            s.with([&](auto& q) {
              if constexpr (requires { q.state().pressure.mean_iterations(); }) {
                const auto& ps = q.state().pressure;
                d["mean_iterations_per_step"] = ps.mean_iterations();
                d["max_iterations_per_step"] = ps.max_iterations_used();
                d["last_relative_residual"] = ps.last_residual();
                d["compressibility_1_Pa"] = ps.compressibility();
              }
              return 0;
            });
            return d;
          },
          "iterations and residual of the pressure Poisson solves (implicit-mps; empty for wc-mps)")
      .def_property_readonly(
          "positions",
          [](py::object self) {
            auto& s = self.cast<PySolver&>();
            const auto& x = s.with([](auto& q) -> const mps::VecField<2>& { return q.particles().x; });
            return s.view(self, x.data(), {x.cols(), 2}, {2 * 8, 8});
          },
          "positions [m], shape (N, 2); a view valid until the next step")
      .def_property_readonly(
          "velocities",
          [](py::object self) {
            auto& s = self.cast<PySolver&>();
            const auto& u = s.with([](auto& q) -> const mps::VecField<2>& { return q.particles().u; });
            return s.view(self, u.data(), {u.cols(), 2}, {2 * 8, 8});
          },
          "velocities [m/s], shape (N, 2)")
      .def_property_readonly(
          "pressure",
          [](py::object self) {
            auto& s = self.cast<PySolver&>();
            const auto& p = s.with([](auto& q) -> const mps::ScalarField<>& { return q.particles().p; });
            return s.view(self, p.data(), {p.size()}, {8});
          },
          "pressure [Pa], shape (N,)")
      .def_property_readonly(
          "kind",
          [](py::object self) {
            auto& s = self.cast<PySolver&>();
            const auto& k = s.with([](auto& q) -> const std::vector<mps::Kind>& { return q.particles().kind; });
            return s.view(self, reinterpret_cast<const std::uint8_t*>(k.data()), {py::ssize_t(k.size())}, {1});
          },
          "0 fluid, 1 wall, 2 dummy; shape (N,)")
      .def_property_readonly(
          "id",
          [](py::object self) {
            auto& s = self.cast<PySolver&>();
            const auto& id = s.with([](auto& q) -> const std::vector<std::int64_t>& { return q.particles().id; });
            return s.view(self, id.data(), {py::ssize_t(id.size())}, {8});
          },
          "stable particle ids (particles are reordered by cell now and then); shape (N,)")
      .def(
          "every",
          [](py::object self, double interval, py::function f) {
            auto* s = &self.cast<PySolver&>();
            std::visit([&](auto& q) {
              q->every(interval, [s, f](const auto&) { f(py::cast(s, py::return_value_policy::reference)); });
            }, s->sim);
          },
          py::arg("interval"), py::arg("callback"),
          "calls callback(solver) now and every `interval` s of simulated time (0: every step)")
      .def("step", [](PySolver& s) { std::visit([](auto& q) { q->step(); }, s.sim); })
      .def("run_until", [](PySolver& s, double t) { std::visit([&](auto& q) { q->run_until(t); }, s.sim); },
           py::arg("end_time"))
      .def(
          "write_frame",
          [](PySolver& s, const std::string& folder, const std::string& name) {
            auto& series = s.series[folder + "/" + name];
            if (!series) {
              mps::harness::prepare_output(folder);
              series = std::make_unique<mps::io::VtuSeries>(folder, name);
            }
            s.with([&](auto& q) {
              series->write(q.particles(), q.reference().n0, double(q.time()));
              return 0;
            });
          },
          py::arg("folder"), py::arg("name") = "frames", "appends a VTU frame to FOLDER/NAME.pvd (ParaView)")
      .def("save_checkpoint",
           [](const PySolver& s, const std::string& path) {
             s.with([&](auto& q) {
               q.save_checkpoint(path);
               return 0;
             });
           })
      .def("restore", [](PySolver& s, const std::string& path) { std::visit([&](auto& q) { q->restore(path); }, s.sim); });

  m.def(
      "surge_front",
      [](const PySolver& s) {
        return s.with([](auto& q) { return mps::probes::surge_front(q.particles(), q.parameters().spacing); });
      },
      py::arg("solver"), "surge front x [m] from the upstream wall (droplets beyond a 2 l0 gap ignored)");
  m.def(
      "water_level",
      [](const PySolver& s, double x0, double x1) {
        return s.with([&](auto& q) { return mps::probes::water_level(q.particles(), x0, x1, q.parameters().spacing); });
      },
      py::arg("solver"), py::arg("x0"), py::arg("x1"), "free-surface height [m] in the strip x0 <= x < x1");
}

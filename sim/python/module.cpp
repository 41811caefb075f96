// rowsim._rowsim: the Python binding of rowsim's own libraries (the ones the
// command links): scenarios, runs, a controller in Python, a run stepped
// face by face. The package rowsim (sim/python/rowsim) builds its API on it.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/drawing/recording/run_recording.hpp"
#include "render/reports/run/run_report.hpp"
#include "sim/app/files/version.hpp"
#include "sim/app/pipeline/run_pipeline.hpp"
#include "sim/controller_link/controller_factory.hpp"
#include "sim/controller_link/controller_fault.hpp"
#include "sim/controller_link/controller_spec.hpp"
#include "sim/core/input_error.hpp"
#include "sim/input/seed_text.hpp"
#include "sim/os/interrupt.hpp"
#include "sim/python/face_stepper.hpp"
#include "sim/python/host_error.hpp"
#include "sim/python/python_controller.hpp"
#include "sim/python/tables.hpp"
#include "sim/scenario/load.hpp"
#include "sim/scenario/schema.hpp"

namespace py = pybind11;

namespace rowsim::python {
namespace {

// Python's signals, looked at every this many physics steps while a run
// holds no GIL: a KeyboardInterrupt within a few milliseconds of wall time.
constexpr int kStepsBetweenSignalChecks = 128;

// With the GIL free: takes it and runs Python's signal handlers; an
// exception one raises (KeyboardInterrupt) is kept and the run unwound.
void checkSignals(HostError& error) {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() == 0) return;
  py::error_already_set raised;
  error.keep(raised, std::string());
  throw PythonRaised("a signal's handler raised");
}

py::object fromJson(const nlohmann::json& json) {
  return py::module_::import("json").attr("loads")(json.dump());
}

scenario::Scenario withSeed(scenario::Scenario s, const std::optional<std::string>& seed) {
  if (seed) s.sim.seed = parseSeed(*seed, "seed");
  return s;
}

// Scenario.apply: "dotted.key=value" assignments as `--set` takes them.
scenario::Scenario withAssignments(scenario::Scenario s, const std::vector<std::string>& sets) {
  for (const std::string& set : sets) scenario::applyOverride(s, set, "--set " + set);
  scenario::validateScenario(s);
  return s;
}

py::list keyTable() {
  py::list keys;
  for (const scenario::KeySpec& k : scenario::scenarioKeys()) {
    py::dict row;
    row["key"] = k.key;
    row["unit"] = k.unit;
    row["min"] = k.min;
    row["max"] = k.max;
    row["choices"] = k.choices;
    row["doc"] = k.doc;
    keys.append(row);
  }
  return keys;
}

// rowsim.run: one run, with its files in `out` (the command's folder, by
// its rules) or in memory only.
py::dict runScenario(const scenario::Scenario& base, const std::optional<std::string>& seed,
                     const py::object& controller, const std::optional<std::string>& spec,
                     const std::optional<std::string>& out, bool render, bool report,
                     std::optional<int> threads, bool quiet) {
  scenario::Scenario s = withSeed(base, seed);
  if (spec) controller_link::applyControllerSpec(s.controller, *spec);
  if (render) s.render.enabled = true;
  scenario::validateScenario(s);
  if (s.render.enabled) {
    if (!out) {
      throw InputError(
          std::string("rowsim.run"),
          "render=True writes video.mp4 and its stills into a run's folder: give out=");
    }
    render::checkRenderSettings(s);
  }
  if (!controller.is_none() && !py::hasattr(controller, "step")) {
    throw py::type_error(
        "controller= takes an object with step(scan) -> command, or a --controller "
        "text (LIB.so, isolate:, exec:, connect:); got " +
        std::string(py::str(py::type::of(controller).attr("__name__"))));
  }
  auto error = std::make_shared<HostError>();
  app::RunOptions options;
  options.quiet = quiet;
  options.report = report;
  options.threads = threads.value_or(app::defaultRunThreads());
  if (options.threads < 1 || options.threads > 2) {
    throw InputError(std::string("rowsim.run"),
                     "threads: expected 1 or 2, got " + std::to_string(options.threads));
  }
  if (!controller.is_none()) {
    controller_link::LinkSettings settings = controller_link::linkSettings(s);
    settings.name = pythonControllerName(controller);
    const py::handle object = controller;
    options.controller = [settings, object, error](const std::string& config) {
      return std::make_unique<PythonController>(settings, object, config, *error);
    };
  }
  int steps = 0;
  options.after_step = [&steps, error] {
    if (++steps % kStepsBetweenSignalChecks == 0) checkSignals(*error);
  };
  app::SimulatedRun run;
  std::filesystem::path folder;
  try {
    py::gil_scoped_release release;
    if (out) {
      options.write_report = render::writeRunReport;
      if (s.render.enabled) options.observers = render::makeRenderObservers;
      folder = app::executeRun(s, *out, options, &run).folder;
    } else {
      run = app::simulateRun(s, options);
    }
  } catch (const PythonRaised&) {
    error->raise();
  }
  py::dict result;
  result["summary"] = fromJson(run.summary);
  result["tables"] = recordTables(*run.sim, run.spectra);
  result["folder"] = out ? py::object(py::str(folder.string())) : py::object(py::none());
  return result;
}

// rowsim.Simulation's engine: a FaceStepper, its waits interruptible.
class SteppedRun {
 public:
  SteppedRun(const scenario::Scenario& s, const std::optional<std::string>& seed, int threads)
      : scenario_(withSeed(s, seed)), stepper_(scenario_, threads) {
    scenario::validateScenario(scenario_);
  }

  py::object reset() {
    const FaceScan* scan = nullptr;
    try {
      py::gil_scoped_release release;
      scan = stepper_.reset(hook());
    } catch (const PythonRaised&) {
      error_->raise();
    }
    return scan ? py::cast(toScan(scan->view())) : py::object(py::none());
  }

  py::tuple stepFace(const py::object& command) {
    rg_command c{};
    try {
      c = toCommand(command);
    } catch (const std::invalid_argument& e) {
      throw py::type_error(e.what());
    }
    if (!std::isfinite(c.voltage_v) || !std::isfinite(c.target_y_m)) {
      throw py::value_error(
          "step_face: the command holds a non-finite number; it never reaches "
          "the valve");
    }
    const FaceScan* scan = nullptr;
    try {
      py::gil_scoped_release release;
      scan = stepper_.step(c, hook());
    } catch (const PythonRaised&) {
      error_->raise();
    } catch (const std::logic_error& e) {
      throw py::value_error(e.what());
    }
    if (scan == nullptr) return py::make_tuple(py::none(), true);
    return py::make_tuple(py::cast(toScan(scan->view())), false);
  }

  py::dict state() const {
    const run::Simulation& sim = started();
    run::TraceRow row{};
    const double t = sim.time_s();
    row.t_s = t;
    sim.stage().fillTrace(t, sim.implement().X_WS(), row);
    py::dict state;
    state["t_s"] = t;
    state["distance_m"] = row.distance_m;
    state["tractor_y_m"] = row.tractor_y_m;
    state["tractor_nominal_y_m"] = row.tractor_nominal_y_m;
    state["implement_x_m"] = sim.implement().X_WS().translation().x();
    state["implement_y_m"] = sim.implement().X_WS().translation().y();
    state["target_y_m"] = row.target_y_m;
    state["slide_m"] = sim.implement().slidePosition_m();
    state["voltage_v"] = sim.voltage_v();
    state["faces"] = sim.faces().size();
    state["done"] = stepper_.done();
    return state;
  }

  py::object metrics() const { return fromJson(started().metrics()); }

  py::dict tables() const {
    const run::Simulation& sim = started();
    return recordTables(sim, stepper_.done() ? run::lateralSpectra(sim) : std::nullopt);
  }

 private:
  const run::Simulation& started() const {
    if (stepper_.simulation() == nullptr) throw py::value_error("call reset() first");
    return *stepper_.simulation();
  }
  FaceStepper::WaitHook hook() {
    return [error = error_] { checkSignals(*error); };
  }

  scenario::Scenario scenario_;
  std::shared_ptr<HostError> error_ = std::make_shared<HostError>();
  FaceStepper stepper_;
};

}  // namespace
}  // namespace rowsim::python

PYBIND11_MODULE(_rowsim, m) {
  using namespace rowsim;
  using namespace rowsim::python;
  m.doc() = "rowsim's C++ libraries; use the package rowsim";
  m.attr("__version__") = app::rowsimVersion();

  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<controller_link::ControllerFault> controller_error(m, "ControllerError",
                                                                          PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Interrupted&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    } catch (const InputError& e) {
      input_error(e.what());
    } catch (const controller_link::ControllerFault& e) {
      controller_error(e.what());
    }
  });

  py::class_<scenario::Scenario>(m, "Scenario")
      .def_static("load", [](const std::string& path) { return scenario::loadScenario(path); })
      .def_static("default", &scenario::defaultScenario)
      .def("apply", &withAssignments, py::arg("assignments"))
      .def("to_json",
           [](const scenario::Scenario& s) { return scenario::scenarioToJson(s).dump(); })
      .def_property_readonly("name", [](const scenario::Scenario& s) { return s.name; })
      .def_property_readonly("source", [](const scenario::Scenario& s) -> py::object {
        if (s.source.empty()) return py::none();
        return py::str(s.source.string());
      });
  m.def("key_table", &keyTable);

  py::class_<Scan>(m, "Scan")
      .def_readonly("face", &Scan::face)
      .def_readonly("t_s", &Scan::t_s)
      .def_readonly("sample_t_s", &Scan::sample_t_s)
      .def_readonly("angle_rad", &Scan::angle_rad)
      .def_readonly("range_m", &Scan::range_m)
      .def_readonly("valid", &Scan::valid)
      .def("__len__", [](const Scan& s) { return s.range_m.size(); })
      .def_property_readonly("samples",
                             [](const Scan& s) {
                               // The protocol client's form: (t_s, angle_rad, range_m, valid)
                               // tuples.
                               py::list samples;
                               const auto t = s.sample_t_s.unchecked<1>();
                               const auto a = s.angle_rad.unchecked<1>();
                               const auto r = s.range_m.unchecked<1>();
                               const auto v = s.valid.unchecked<1>();
                               for (py::ssize_t i = 0; i < t.shape(0); ++i) {
                                 samples.append(py::make_tuple(t(i), a(i), r(i), v(i) ? 1 : 0));
                               }
                               return samples;
                             })
      .def("__repr__", [](const Scan& s) {
        return "Scan(face=" + std::to_string(s.face) + ", t_s=" + std::to_string(s.t_s) +
               ", samples=" + std::to_string(s.range_m.size()) + ")";
      });

  m.def("run", &runScenario, py::arg("scenario"), py::arg("seed"), py::arg("controller"),
        py::arg("spec"), py::arg("out"), py::arg("render"), py::arg("report"), py::arg("threads"),
        py::arg("quiet"));

  py::class_<SteppedRun>(m, "SteppedRun")
      .def(py::init<const scenario::Scenario&, const std::optional<std::string>&, int>(),
           py::arg("scenario"), py::arg("seed"), py::arg("threads"))
      .def("reset", &SteppedRun::reset)
      .def("step_face", &SteppedRun::stepFace, py::arg("command"))
      .def("state", &SteppedRun::state)
      .def("metrics", &SteppedRun::metrics)
      .def("tables", &SteppedRun::tables);
}

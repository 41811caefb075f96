#include "sim/python/python_controller.hpp"

#include <cstdio>
#include <stdexcept>

#include "sim/controller_link/controller_fault.hpp"

namespace py = pybind11;

namespace rowsim::python {

Scan toScan(const rg_scan& scan) {
  Scan s;
  s.face = scan.face;
  s.t_s = scan.t_s;
  const auto n = static_cast<py::ssize_t>(scan.count);
  s.sample_t_s = py::array_t<double>(n);
  s.angle_rad = py::array_t<double>(n);
  s.range_m = py::array_t<double>(n);
  s.valid = py::array_t<bool>(n);
  double* t = s.sample_t_s.mutable_data();
  double* angle = s.angle_rad.mutable_data();
  double* range = s.range_m.mutable_data();
  bool* valid = s.valid.mutable_data();
  for (py::ssize_t i = 0; i < n; ++i) {
    t[i] = scan.samples[i].t_s;
    angle[i] = scan.samples[i].angle_rad;
    range[i] = scan.samples[i].range_m;
    valid[i] = scan.samples[i].valid != 0;
  }
  return s;
}

namespace {

double number(py::handle value, const char* field) {
  try {
    return value.cast<double>();
  } catch (const py::cast_error&) {
    throw std::invalid_argument(std::string(field) + " must be a number, got " +
                                std::string(py::str(py::type::of(value).attr("__name__"))));
  }
}

}  // namespace

rg_command toCommand(py::handle answer) {
  rg_command command{};
  if (py::hasattr(answer, "voltage_v")) {
    command.voltage_v = number(answer.attr("voltage_v"), "voltage_v");
    if (py::hasattr(answer, "target_y_m"))
      command.target_y_m = number(answer.attr("target_y_m"), "target_y_m");
    if (py::hasattr(answer, "target_found"))
      command.target_found = py::bool_(answer.attr("target_found")) ? 1 : 0;
    return command;
  }
  if (py::isinstance<py::tuple>(answer) || py::isinstance<py::list>(answer)) {
    const py::sequence fields = py::reinterpret_borrow<py::sequence>(answer);
    if (fields.size() < 1 || fields.size() > 3) {
      throw std::invalid_argument(
          "a command sequence is (voltage_v[, target_y_m[, target_found]]), "
          "got " +
          std::to_string(fields.size()) + " items");
    }
    command.voltage_v = number(fields[0], "voltage_v");
    if (fields.size() > 1) command.target_y_m = number(fields[1], "target_y_m");
    if (fields.size() > 2) command.target_found = py::bool_(fields[2]) ? 1 : 0;
    return command;
  }
  if (py::isinstance<py::float_>(answer) || py::isinstance<py::int_>(answer) ||
      py::hasattr(answer, "__float__")) {
    command.voltage_v = number(answer, "voltage_v");
    return command;
  }
  throw std::invalid_argument(
      "step() must return a rowsim.Command, a (voltage_v, target_y_m, target_found) tuple or a "
      "voltage, got " +
      std::string(py::str(py::type::of(answer).attr("__name__"))));
}

std::string pythonControllerName(py::handle controller) {
  const py::handle type = py::type::of(controller);
  return "python:" + std::string(py::str(type.attr("__module__"))) + "." +
         std::string(py::str(type.attr("__qualname__")));
}

PythonController::PythonController(controller_link::LinkSettings settings, py::handle controller,
                                   const std::string& config, HostError& error)
    : ControllerLink(std::move(settings)), error_(error) {
  py::gil_scoped_acquire gil;
  try {
    controller_ = py::reinterpret_borrow<py::object>(controller);
    type_ = pythonControllerName(controller_);
    step_ = controller_.attr("step");
    if (py::hasattr(controller_, "configure")) {
      call(controller_.attr("configure"), "in configure()", py::str(config));
    }
    if (py::hasattr(controller_, "reset"))
      call(controller_.attr("reset"), "in reset()", py::none());
  } catch (...) {
    // The members are destroyed after `gil` lets the GIL go: let them go first.
    step_ = py::object();
    controller_ = py::object();
    throw;
  }
}

PythonController::~PythonController() {
  py::gil_scoped_acquire gil;
  step_ = py::object();
  controller_ = py::object();
}

py::object PythonController::call(const py::object& method, const std::string& when,
                                  const py::object& argument) {
  const std::string message = "controller '" + name() + "' " + when;
  try {
    return argument.is_none() ? method() : method(argument);
  } catch (py::error_already_set& raised) {
    const bool passes = passesThrough(raised);
    const std::string what = std::string(py::str(raised.type().attr("__name__"))) + ": " +
                             std::string(py::str(raised.value()));
    error_.keep(raised, passes ? std::string() : message + ": " + what);
    throw PythonRaised(message);
  }
}

rg_command PythonController::exchange(const rg_scan& scan, std::uint64_t face) {
  char when[96];
  std::snprintf(when, sizeof when, "at face %llu (t = %.4f s)",
                static_cast<unsigned long long>(face), scan.t_s);
  py::gil_scoped_acquire gil;
  const py::object answer = call(step_, when, py::cast(toScan(scan)));
  rg_command command{};
  try {
    command = toCommand(answer);
  } catch (const std::invalid_argument& e) {
    throw controller_link::ControllerFault(name(), when, e.what());
  }
  return command;
}

nlohmann::json PythonController::identity() const {
  return {{"transport", "python"}, {"class", type_}};
}

}  // namespace rowsim::python

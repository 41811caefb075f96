#pragma once
// A controller written in Python, in rowsim's own process: an object with
// step(scan) -> command, and optionally configure(config) and reset(). It
// gets what rg_scan carries (as a Scan: NumPy arrays of the face's samples,
// the face's number and its hand-over time) and answers what rg_command
// carries (a Command, or a (voltage_v, target_y_m, target_found) tuple).
// The simulation runs with the GIL released; each call takes it.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>

#include "sim/controller_link/controller_link.hpp"
#include "sim/python/host_error.hpp"

namespace rowsim::python {

// One mirror face as a Python controller sees it (rg_scan), all SI: times
// [s], the mirror angle alpha [rad] (0 straight down, + toward +y, left),
// the measured range along the beam [m], ignored where `valid` is false.
struct Scan {
  std::int64_t face = 0;  // the mirror's running face number (docs/cosim-protocol.md)
  double t_s = 0;         // hand-over time, the end of the face's sweep [s]
  pybind11::array_t<double> sample_t_s;
  pybind11::array_t<double> angle_rad;
  pybind11::array_t<double> range_m;
  pybind11::array_t<bool> valid;
};

// With the GIL held: the Scan of `scan` (its samples copied).
Scan toScan(const rg_scan& scan);

// With the GIL held: rg_command from what a controller's step() returned: a
// Command, or a sequence (voltage_v[, target_y_m[, target_found]]), or a
// number (the voltage alone: no target reported). Throws
// std::invalid_argument saying what was expected.
rg_command toCommand(pybind11::handle answer);

class PythonController final : public controller_link::ControllerLink {
 public:
  // With the GIL free or held. Calls configure(config) (when the object has
  // it; config is the rowguide.h string the scenario gives any controller)
  // and then reset(); a Python exception in either is kept in `error` and
  // thrown as PythonRaised.
  PythonController(controller_link::LinkSettings settings, pybind11::handle controller,
                   const std::string& config, HostError& error);
  ~PythonController() override;

 protected:
  rg_command exchange(const rg_scan& scan, std::uint64_t face) override;
  void goodbye(std::uint64_t) override {}
  nlohmann::json identity() const override;

 private:
  // Calls `method` with the GIL held; a Python exception is kept and
  // rethrown as PythonRaised with `when` in its message.
  pybind11::object call(const pybind11::object& method, const std::string& when,
                        const pybind11::object& argument);

  pybind11::object controller_;
  pybind11::object step_;
  std::string type_;  // module.qualname of the object's class
  HostError& error_;
};

// The name a Python controller has in messages and summary.json:
// "python:<module>.<class>" (with the GIL held).
std::string pythonControllerName(pybind11::handle controller);

}  // namespace rowsim::python

#pragma once
// A Python exception that must cross rowsim's C++ on its way back to the
// caller: raised in a controller's step() or by a signal's handler
// (KeyboardInterrupt) while the simulation runs with the GIL released. The
// exception itself stays here (it may only be touched with the GIL held);
// what unwinds the simulation is a C++ PythonRaised, so that every
// destructor on the way (the staging folder, the ray thread, child
// processes) runs as for any other error.

#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>

namespace rowsim::python {

// What unwinds the C++ after a Python exception was kept in a HostError.
class PythonRaised : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class HostError {
 public:
  HostError() = default;
  HostError(const HostError&) = delete;
  HostError& operator=(const HostError&) = delete;
  // Drops what is kept (with the GIL, whichever thread ends it).
  ~HostError();

  // With the GIL held: keeps the Python exception being handled, and the
  // message a ControllerError raised for it carries (empty: raise it as it
  // is, as for KeyboardInterrupt).
  void keep(pybind11::error_already_set& raised, const std::string& controller_message);
  bool holds() const { return static_cast<bool>(exception_); }
  // With the GIL held: raises the kept exception in Python (as the cause of
  // a ControllerError when it came from a controller) and throws
  // pybind11::error_already_set for pybind11 to hand back.
  [[noreturn]] void raise();

 private:
  pybind11::object exception_;  // the exception instance, with its traceback
  std::string controller_message_;
};

// With the GIL held: whether `raised` is one to pass on unchanged (a
// KeyboardInterrupt or SystemExit, not an error of the controller's).
bool passesThrough(const pybind11::error_already_set& raised);

}  // namespace rowsim::python

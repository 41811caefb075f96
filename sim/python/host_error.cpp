#include "sim/python/host_error.hpp"

namespace py = pybind11;

namespace rowsim::python {

HostError::~HostError() {
  if (!exception_) return;
  py::gil_scoped_acquire gil;
  exception_ = py::object();
}

void HostError::keep(py::error_already_set& raised, const std::string& controller_message) {
  exception_ = raised.value();
  if (raised.trace()) PyException_SetTraceback(exception_.ptr(), raised.trace().ptr());
  controller_message_ = controller_message;
}

void HostError::raise() {
  py::object exception = std::move(exception_);
  exception_ = py::object();
  if (controller_message_.empty()) {
    PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(exception.ptr())), exception.ptr());
    throw py::error_already_set();
  }
  const py::object error_type = py::module_::import("rowsim._rowsim").attr("ControllerError");
  py::object error = error_type(controller_message_);
  // `raise ControllerError(...) from exception`
  PyException_SetCause(error.ptr(), exception.release().ptr());
  PyErr_SetObject(error_type.ptr(), error.ptr());
  throw py::error_already_set();
}

bool passesThrough(const py::error_already_set& raised) {
  return raised.matches(PyExc_KeyboardInterrupt) || raised.matches(PyExc_SystemExit);
}

}  // namespace rowsim::python

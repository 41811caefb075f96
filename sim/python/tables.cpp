#include "sim/python/tables.hpp"

#include <pybind11/numpy.h>

#include <vector>

namespace py = pybind11;

namespace rowsim::python {
namespace {

// A column of `rows`, each row's value as `value` gives it.
template <typename T, typename Row, typename Value>
py::array_t<T> column(const std::vector<Row>& rows, Value value) {
  py::array_t<T> out(static_cast<py::ssize_t>(rows.size()));
  T* data = out.mutable_data();
  for (std::size_t i = 0; i < rows.size(); ++i) data[i] = value(rows[i]);
  return out;
}

py::array_t<double> scaled(const std::vector<double>& values, double factor) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  double* data = out.mutable_data();
  for (std::size_t i = 0; i < values.size(); ++i) data[i] = factor * values[i];
  return out;
}

}  // namespace

py::dict recordTables(const run::Simulation& sim,
                      const std::optional<run::LateralSpectra>& spectra) {
  py::dict tables;
  py::dict trace;
  for (const run::TraceColumn& c : run::kTraceColumns) {
    const auto member = c.value;
    trace[c.name] =
        column<double>(sim.trace(), [member](const run::TraceRow& r) { return r.*member; });
  }
  tables["trace"] = trace;

  using run::FaceRow;
  const std::vector<FaceRow>& faces = sim.faces();
  py::dict f;
  f["face"] = column<std::int64_t>(faces, [](const FaceRow& r) { return r.face; });
  f["t_s"] = column<double>(faces, [](const FaceRow& r) { return r.t_s; });
  f["samples"] = column<std::int32_t>(faces, [](const FaceRow& r) { return r.samples; });
  f["valid"] = column<std::int32_t>(faces, [](const FaceRow& r) { return r.valid; });
  f["found"] = column<bool>(faces, [](const FaceRow& r) { return r.found; });
  f["detected_y_m"] = column<double>(faces, [](const FaceRow& r) { return r.detected_y_m; });
  f["truth_y_m"] = column<double>(faces, [](const FaceRow& r) { return r.truth_y_m; });
  f["voltage_v"] = column<double>(faces, [](const FaceRow& r) { return r.voltage_v; });
  f["in_run"] = column<bool>(faces, [](const FaceRow& r) { return r.in_run; });
  tables["faces"] = f;

  if (const auto* stations = sim.stage().stations()) {
    using run::StationRow;
    py::dict s;
    s["distance_m"] = column<double>(*stations, [](const StationRow& r) { return r.distance_m; });
    s["tractor_offset_m"] =
        column<double>(*stations, [](const StationRow& r) { return r.tractor_offset_m; });
    s["implement_offset_m"] =
        column<double>(*stations, [](const StationRow& r) { return r.implement_offset_m; });
    tables["stations"] = s;
  }
  if (spectra) {
    // psd.csv's columns: the densities in mm^2 / (cycles/m).
    py::dict p;
    const std::vector<double>& f = spectra->tractor.frequency_cpm;
    p["frequency_cpm"] = py::array_t<double>(static_cast<py::ssize_t>(f.size()), f.data());
    p["tractor_psd_mm2_m"] = scaled(spectra->tractor.density_m2_cpm, 1e6);
    p["implement_psd_mm2_m"] = scaled(spectra->implement.density_m2_cpm, 1e6);
    tables["psd"] = p;
  }
  return tables;
}

}  // namespace rowsim::python

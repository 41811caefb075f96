#pragma once
// A run's records as NumPy columns, named and ordered as the run's CSV files
// name them (trace.csv, faces.csv, stations.csv, psd.csv), in the same
// units; the values are the doubles themselves, not the files' 9 digits.

#include <pybind11/pybind11.h>

#include <optional>

#include "sim/run/lateral_spectra.hpp"
#include "sim/run/simulation.hpp"

namespace rowsim::python {

// With the GIL held: {"trace": {column: array}, "faces": ..., "stations": ...
// (field runs), "psd": ... (field runs of one Welch segment or more)}.
pybind11::dict recordTables(const run::Simulation& sim,
                            const std::optional<run::LateralSpectra>& spectra);

}  // namespace rowsim::python

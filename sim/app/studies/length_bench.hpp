#pragma once
// `rowsim bench --length-m L`: a long row, to show that memory and the cost
// per metre stay flat in the field's length (the field is generated in
// tiles as the tractor advances).

#include "sim/scenario/scenario.hpp"

namespace rowsim::app {

// Runs `s` once, headless, timing the step loop metre by metre of the
// tractor's travel, and prints the peak resident memory of this process and
// the mean wall time per metre in the first and the last 100 m of the
// measured run (or its halves, for a run under 200 m).
void benchLength(const scenario::Scenario& s, int threads);

}  // namespace rowsim::app

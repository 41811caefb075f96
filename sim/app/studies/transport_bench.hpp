#pragma once
// `rowsim bench --transports` / `--controller SPEC ...`: the same scenario
// run with the controller behind each transport, side by side: the round
// trip of a face (handing the scan over to holding the command) and its
// overhead over the in-process path, and the run's real-time factor.

#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace rowsim::app {

// The specs `--transports` compares: in-process, isolate: (the built-in
// rowguide in rowguide-host) and exec: the Python reference controller.
std::vector<std::string> standardTransports();

// Times `s` with each controller spec (the built-in in-process path first,
// as the baseline, if not among them), best of `repeat` runs taken in turn,
// and prints the table.
void benchTransports(const scenario::Scenario& s, std::vector<std::string> specs, int repeat);

}  // namespace rowsim::app

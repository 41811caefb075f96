#pragma once
// `rowsim bench [SCENARIO.yaml] [--repeat N]`: the real-time factor of a
// headless run (default: 20 m of soybean rows at 0.5 m/s), the cost of one
// physics step and one laser ray on the same world, and the run's cost
// over the bare Bullet work it needs (the same number of steps and rays
// timed alone). With --render: the cost of one 1280x720 chase-camera frame
// of the soybean field, and of the whole run rendered to video at 30 fps.
// With --length-m L: only a run of L m on a field 10 m longer, its peak
// memory and its time per metre at either end (length_bench.hpp).
// With --transports or --controller SPEC...: only the controller transports
// side by side (default scenario: the built-in soybean run at 1.0 m/s, as
// `rowsim run` runs it). With --startup: only what rowsim pays outside the
// physics (startup_bench.hpp).

#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace rowsim::app {

struct BenchRequest {
  std::string scenario_file;  // empty: soybean rows at 0.5 m/s
  int repeat = 3;             // best of this many
  bool render = false;        // also time rendering: one chase frame, and the whole run at 30 fps
  bool transports = false;    // compare the standard transports instead (transport_bench.hpp)
  double length_m = 0;        // > 0: only a run this long [m] (length_bench.hpp)
  std::vector<std::string> sets;         // --set KEY=VALUE overrides, applied in order
  std::vector<std::string> controllers;  // compare these controller specs instead
  std::optional<int> threads;            // --threads; none: defaultRunThreads()
  bool startup = false;   // what rowsim pays outside the physics instead (startup_bench.hpp)
  bool studies = false;   // --startup: also validate and a sweep (minutes)
  int sweep_cases = 200;  // --startup --studies: the sweep's cases [-]
};

void addBenchCommand(CLI::App& app, BenchRequest& request);
int benchCommand(const BenchRequest& request);

}  // namespace rowsim::app

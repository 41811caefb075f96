#pragma once
// `rowsim bench [SCENARIO.yaml] [--repeat N]`: the real-time factor of a
// headless run (default: 20 m of soybean rows at 0.5 m/s), the cost of one
// physics step and one laser ray on the same world, and the run's cost
// over the bare Bullet work it needs (the same number of steps and rays
// timed alone). With --render: the cost of one 1280x720 chase-camera frame
// of the soybean field, and of the whole run rendered to video at 30 fps.

#include <string>

namespace CLI {
class App;
}

namespace rowsim::app {

struct BenchRequest {
  std::string scenario_file;  // empty: soybean rows at 0.5 m/s
  int repeat = 3;             // best of this many
  bool render = false;        // also time rendering: one chase frame, and the whole run at 30 fps
};

void addBenchCommand(CLI::App& app, BenchRequest& request);
int benchCommand(const BenchRequest& request);

}  // namespace rowsim::app

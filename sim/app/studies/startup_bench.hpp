#pragma once
// `rowsim bench --startup`: what rowsim pays outside the physics, each
// figure side by side in one run (docs/performance.md, "Start-up"): how
// long `rowsim keys` and `rowsim --version` take, a short run's process
// against its step loop, whether rowsim runs as it is under valgrind and
// gdb, and with --studies a `rowsim validate --seeds 10 -j 2` and a sweep
// of the soybean 1.0 m/s run's seeds against the sum of their step loops
// over the two jobs. Each is rowsim as a child process (the executable
// this one runs), best of `repeat` where it is timed; what the runs write
// goes to a temporary folder this command makes and removes.

namespace rowsim::app {

// sweep_cases: how many seeds the --studies sweep runs [-, >= 1].
void benchStartup(int repeat, bool studies, int sweep_cases);

}  // namespace rowsim::app

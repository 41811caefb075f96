#include "sim/app/studies/length_bench.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "sim/os/malloc_tunables.hpp"
#include "sim/run/simulation.hpp"
#include "sim/world/tractor.hpp"

namespace rowsim::app {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kSpan_m = 100.0;  // the stretches compared at either end of the run

// Peak resident memory of this process so far [MB] (Linux reports KiB).
double peakResident_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

}  // namespace

void benchLength(const scenario::Scenario& s, int threads) {
  const auto a = Clock::now();
  run::Simulation sim(s, threads);
  const auto b = Clock::now();
  // Wall time [s] when the tractor's rear axle first passed each whole
  // metre of world x after the start.
  const world::Tractor* tractor = sim.stage().tractor();
  std::vector<double> at_metre_s;
  const double x_start_m = tractor->X_WC().translation().x();
  while (!sim.finished()) {
    sim.step();
    const double travelled_m = tractor->X_WC().translation().x() - x_start_m;
    while (static_cast<double>(at_metre_s.size()) <= travelled_m) {
      at_metre_s.push_back(std::chrono::duration<double>(Clock::now() - b).count());
    }
  }
  const double loop_s = std::chrono::duration<double>(Clock::now() - b).count();
  // Skip the run-up: the stretches lie within the measured run.
  const auto first = static_cast<std::size_t>(s.tractor.run_up_m) + 1;
  const std::size_t last = at_metre_s.empty() ? 0 : at_metre_s.size() - 1;
  const auto span = static_cast<std::size_t>(
      std::min(kSpan_m, std::max(1.0, 0.5 * static_cast<double>(last - std::min(first, last)))));
  std::printf("scenario                 %s (%s, %.2f m/s, %.0f m run on a %.0f m field)\n",
              s.name.c_str(), scenario::name(s.field.target).c_str(), s.tractor.speed_m_s,
              s.tractor.run_length_m, s.field.length_m);
  std::printf("world set-up             %.3f s\n", std::chrono::duration<double>(b - a).count());
  std::printf("malloc tunables          %s\n", mallocTunablesInEffect().c_str());
  std::printf("run (step loop)          %.3f s wall for %.1f s simulated, real-time factor %.1f\n",
              loop_s, sim.time_s(), sim.time_s() / loop_s);
  if (last >= first + 2 * span) {
    const double head_s = (at_metre_s[first + span] - at_metre_s[first]) / span;
    const double tail_s = (at_metre_s[last] - at_metre_s[last - span]) / span;
    std::printf("time per metre, first %zu m  %.2f ms\n", span, 1e3 * head_s);
    std::printf("time per metre, last %zu m   %.2f ms (%.2f x the first)\n", span, 1e3 * tail_s,
                tail_s / head_s);
  } else {
    std::printf("time per metre           run too short to compare its ends (%zu m)\n", last);
  }
  std::printf("peak resident memory     %.1f MB (this process)\n", peakResident_mb());
}

}  // namespace rowsim::app

#include "sim/app/studies/transport_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "sim/controller_link/controller_spec.hpp"
#include "sim/run/simulation.hpp"

#ifndef ROWSIM_DATA_DIR
#error "ROWSIM_DATA_DIR must be defined by the build"
#endif

namespace rowsim::app {
namespace {

struct TransportTiming {
  double loop_s = 0;  // the step loop's wall time, handshake and goodbye excluded [s]
  double sim_time_s = 0;
  double round_trip_mean_s = 0;  // per face [s]
  double round_trip_max_s = 0;
  std::uint64_t faces = 0;
};

// `spec` empty: the scenario's controller as it is.
TransportTiming measure(scenario::Scenario s, const std::string& spec) {
  if (!spec.empty()) controller_link::applyControllerSpec(s.controller, spec);
  run::Simulation sim(s);
  const auto start = std::chrono::steady_clock::now();
  while (!sim.finished()) sim.step();
  TransportTiming t;
  t.loop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  t.sim_time_s = sim.time_s();
  const nlohmann::json timing = sim.controllerSummary()["timing"];
  t.round_trip_mean_s = timing["round_trip_mean_us"].get<double>() * 1e-6;
  t.round_trip_max_s = timing["round_trip_max_us"].get<double>() * 1e-6;
  t.faces = timing["faces"].get<std::uint64_t>();
  return t;
}

// The spec, shortened to fit its column.
std::string shortened(const std::string& spec, std::size_t width) {
  return spec.size() <= width ? spec : "..." + spec.substr(spec.size() - (width - 3));
}

}  // namespace

std::vector<std::string> standardTransports() {
  return {"", "isolate:",
          "exec:python3 " + std::string(ROWSIM_DATA_DIR) +
              "/controller/clients/python/rowguide_client.py"};
}

void benchTransports(const scenario::Scenario& s, std::vector<std::string> specs, int repeat) {
  // The built-in rowguide in-process is the baseline, spec "".
  scenario::Scenario baseline = s;
  baseline.controller.transport = "in-process";
  baseline.controller.library.clear();
  specs.erase(std::remove(specs.begin(), specs.end(), std::string()), specs.end());
  specs.insert(specs.begin(), std::string());

  std::vector<TransportTiming> best(specs.size());
  for (int round = 0; round < repeat; ++round) {
    // In turn, so that a busy moment of the machine does not fall on one transport only.
    for (std::size_t i = 0; i < specs.size(); ++i) {
      const TransportTiming t = measure(baseline, specs[i]);
      if (round == 0 || t.loop_s < best[i].loop_s) best[i] = t;
    }
  }
  std::printf("transports: %s (%s, %.2f m/s, %.0f m), %llu faces of %.1f ms, best of %d\n",
              s.name.c_str(), scenario::name(s.field.target).c_str(), s.tractor.speed_m_s,
              s.tractor.run_length_m, static_cast<unsigned long long>(best[0].faces),
              1e3 * 60.0 / s.sensor.mirror_rpm / s.sensor.mirror_faces, repeat);
  std::printf("%-11s %-40s %10s %10s %12s %8s %10s %8s\n", "transport", "controller", "rt mean",
              "rt max", "overhead", "run", "real-time", "vs");
  std::printf("%-11s %-40s %10s %10s %12s %8s %10s %8s\n", "", "", "[us]", "[us]", "[us/face]",
              "[s]", "factor", "in-proc");
  const double base_rtf = best[0].sim_time_s / best[0].loop_s;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    scenario::ControllerParams c = baseline.controller;
    if (!specs[i].empty()) controller_link::applyControllerSpec(c, specs[i]);
    const TransportTiming& t = best[i];
    const double rtf = t.sim_time_s / t.loop_s;
    std::printf("%-11s %-40s %10.1f %10.1f %12.1f %8.3f %10.1f %8.2f\n", c.transport.c_str(),
                shortened(controller_link::controllerName(c), 40).c_str(),
                1e6 * t.round_trip_mean_s, 1e6 * t.round_trip_max_s,
                1e6 * (t.round_trip_mean_s - best[0].round_trip_mean_s), t.loop_s, rtf,
                rtf / base_rtf);
  }
}

}  // namespace rowsim::app

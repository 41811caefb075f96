#include "sim/app/commands/run_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "render/drawing/recording/run_recording.hpp"
#include "render/reports/run/run_report.hpp"
#include "sim/app/commands/metrics_table.hpp"
#include "sim/app/pipeline/run_pipeline.hpp"
#include "sim/app/pipeline/watched_run.hpp"
#include "sim/controller_link/controller_spec.hpp"
#include "sim/core/input_error.hpp"
#include "sim/input/seed_text.hpp"
#include "sim/scenario/load.hpp"

namespace rowsim::app {

scenario::Scenario prepareScenario(const RunRequest& request) {
  if (request.scenario_given && request.scenario_file.empty()) {
    throw InputError(std::string("rowsim run"),
                     "the scenario file argument is empty; give a file, or no argument at all "
                     "for the built-in default");
  }
  scenario::Scenario s = request.scenario_given ? scenario::loadScenario(request.scenario_file,
                                                                         request.scenario_origin)
                                                : scenario::defaultScenario();
  for (const std::string& set : request.sets) scenario::applyOverride(s, set, "--set " + set);
  if (request.seed) s.sim.seed = parseSeed(*request.seed, "--seed");
  if (!request.controller_library.empty()) {
    controller_link::applyControllerSpec(s.controller, request.controller_library);
  }
  if (request.realtime) s.sim.realtime = true;
  if (request.render) s.render.enabled = true;
  scenario::validateScenario(s);
  return s;
}

void addRunCommand(CLI::App& app, RunRequest& request) {
  CLI::App* run = app.add_subcommand("run", "Run one scenario headless and write its results");
  run->add_option("scenario", request.scenario_file,
                  "scenario file (YAML); without one, the built-in soybean run at 1.0 m/s")
      ->each([&request](const std::string&) { request.scenario_given = true; });
  run->add_option("--out", request.out_dir, "output folder (default out/<scenario name>)");
  // A sweep's cases run its snapshot of the base scenario, read once.
  run->add_option("--scenario-origin", request.scenario_origin,
                  "the file the scenario is a copy of: names it, and its relative paths resolve "
                  "from that file's folder (what a sweep's cases run)")
      ->group("");
  run->add_option("--seed", request.seed, "master seed (overrides sim.seed)");
  run->add_option("--controller", request.controller_library,
                  "LIB.so (in-process), isolate:LIB.so, exec:COMMAND or connect:HOST:PORT "
                  "(default: built-in rowguide; docs/cosim-protocol.md)");
  run->add_flag("--realtime", request.realtime,
                "pace simulated time to the wall clock (hardware in the loop; sets sim.realtime)");
  run->add_option("--set", request.sets,
                  "override a scenario key, e.g. --set tractor.speed_m_s=1.5");
  run->add_flag("--render", request.render, "also render video.mp4 and PNG stills (OSMesa)");
  run->add_flag("--quiet", request.quiet, "no progress or summary on the terminal");
  run->add_flag("--no-report", request.no_report, "skip the plots and report.html");
  run->add_flag("--summary-only", request.summary_only,
                "write summary.json alone: no CSVs, plots or report.html (a study's case whose "
                "study reads only its summary)");
  run->add_option("--threads", request.threads,
                  "threads the run may use: 2 casts a field's laser rays on the second, with the "
                  "same results (default: 2 where two CPUs are free to this process, else 1)")
      ->check(CLI::Range(1, 2));
}

namespace {

int runScenario(const RunRequest& request, const scenario::Scenario& s,
                const std::filesystem::path& out) {
  RunOptions options;
  options.quiet = request.quiet;
  options.report = !request.no_report && !request.summary_only;
  options.tables = !request.summary_only;
  options.threads = request.threads.value_or(defaultRunThreads());
  options.write_report = render::writeRunReport;
  if (s.render.enabled) options.observers = render::makeRenderObservers;
  const RunOutcome outcome = executeRun(s, out, options);
  if (!request.quiet) {
    std::cout << metricsTable(outcome.summary) << "wrote " << outcome.folder.string() << "\n";
  }
  for (const ExpectationFailure& failure : outcome.failed) {
    std::cerr << "expectation failed: " << failure.sentence() << "\n";
  }
  return outcome.failed.empty() ? 0 : 1;
}

}  // namespace

int runCommand(const RunRequest& request) {
  const scenario::Scenario s = prepareScenario(request);
  if (s.render.enabled) render::checkRenderSettings(s);
  const std::filesystem::path out = request.out_dir.empty()
                                        ? std::filesystem::path("out") / s.name
                                        : std::filesystem::path(request.out_dir);
  // A plugin rowsim did not build runs in rowsim's own process: the run is
  // watched from outside it, so that no way the plugin ends the process
  // passes for success (docs/safety.md).
  const bool third_party_plugin =
      s.controller.transport == "in-process" && !s.controller.library.empty();
  if (!third_party_plugin) return runScenario(request, s, out);
  return runWatched(controller_link::controllerName(s.controller), out,
                    [&] { return runScenario(request, s, out); });
}

}  // namespace rowsim::app

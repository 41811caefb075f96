// rowsim: co-simulation testbed for automatic row guidance of
// tractor-mounted implements. Subcommands: run, sweep (and sweep-case, a
// Slurm task's), tune, validate, bench, model-check, keys, metrics.

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iostream>
#include <string>

#include "sim/app/commands/bench_command.hpp"
#include "sim/app/commands/model_check_command.hpp"
#include "sim/app/commands/run_command.hpp"
#include "sim/app/commands/sweep_command.hpp"
#include "sim/app/commands/tune_command.hpp"
#include "sim/app/commands/validate_command.hpp"
#include "sim/app/engines/case_runner.hpp"
#include "sim/app/files/version.hpp"
#include "sim/app/pipeline/run_pipeline.hpp"
#include "sim/app/studies/sweep.hpp"
#include "sim/app/studies/tune_spec.hpp"
#include "sim/core/input_error.hpp"
#include "sim/metrics/metric_table.hpp"
#include "sim/os/fault_report.hpp"
#include "sim/os/interrupt.hpp"
#include "sim/os/malloc_tunables.hpp"
#include "sim/scenario/load.hpp"

namespace {

// `code`, unless what rowsim printed to standard output (a summary, a
// table the user redirected to a file) did not all reach it: a full disk
// (`rowsim keys > /dev/full`) is a failed write, exit 2, never success.
int checkedExit(int code) {
  std::cout.flush();
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0 && std::ferror(stdout) == 0 && std::cout.good();
  if (flushed) return code;
  const int error = errno;
  std::cerr << "rowsim: error: writing to standard output failed"
            << (error != 0 ? std::string(" (") + std::strerror(error) + ")" : std::string())
            << "; what was printed is incomplete\n";
  return 2;
}

// How the command line was entered: as this process's program, or in a
// forked copy of a study that runs one of its cases (case_runner.hpp),
// which started with the study's malloc tunables already in effect.
enum class Entry { kProgram, kForkedCase };

int runCommandLine(int argc, char** argv, Entry entry);

}  // namespace

int main(int argc, char** argv) {
  rowsim::app::startCasesThrough([](int case_argc, char** case_argv) {
    return checkedExit(runCommandLine(case_argc, case_argv, Entry::kForkedCase));
  });
  return checkedExit(runCommandLine(argc, argv, Entry::kProgram));
}

namespace {

// Runs a parsed command: every command's bad input and runtime errors end
// here, one line on stderr (an InputError names the file, key and what is
// expected), exit 2. A signal ends here too, after the partial output has
// been removed.
int runGuarded(const std::string& command_name, const std::function<int()>& command) {
  rowsim::installInterruptHandlers();
  rowsim::installFaultReporters();
  try {
    return command();
  } catch (const rowsim::Interrupted& e) {
    std::cerr << "rowsim " << command_name << ": " << e.what()
              << "; stopped, its partial output removed, nothing written\n";
    return e.exitCode();
  } catch (const rowsim::InputError& e) {
    std::cerr << "rowsim: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "rowsim: error: " << e.what() << "\n";
  }
  return 2;
}

int parseFailure(const CLI::App& app, const CLI::ParseError& e) {
  const int code = app.exit(e);
  return code == 0 ? 0 : 2;
}

int runCommandLine(int argc, char** argv, Entry entry) {
  if (entry == Entry::kProgram) rowsim::startWithMallocTunables(argc, argv);
  CLI::App app(
      "rowsim: physics-based co-simulation of automatic row guidance "
      "(tractor, hydraulic side-shift, polygon-mirror laser, rowguide controller)");
  app.require_subcommand(0, 1);
  // The version summary.json records as rowsim_version.
  app.set_version_flag("--version", rowsim::app::rowsimVersion());

  rowsim::app::RunRequest run;
  rowsim::app::addRunCommand(app, run);
  if (entry == Entry::kForkedCase) {
    // A study's case is always `rowsim run ...`: the other commands' options
    // are not built (a millisecond a case).
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      return parseFailure(app, e);
    }
    return runGuarded("run", [&run] { return rowsim::app::runCommand(run); });
  }
  rowsim::app::SweepRequest sweep;
  rowsim::app::addSweepCommand(app, sweep);
  rowsim::app::SweepCaseRequest sweep_case;
  rowsim::app::addSweepCaseCommand(app, sweep_case);
  rowsim::app::BenchRequest bench;
  rowsim::app::addBenchCommand(app, bench);
  rowsim::app::TuneRequest tune;
  rowsim::app::addTuneCommand(app, tune);
  rowsim::app::ValidateRequest validate;
  rowsim::app::addValidateCommand(app, validate);
  rowsim::app::ModelCheckRequest model_check;
  rowsim::app::addModelCheckCommand(app, model_check);
  CLI::App* keys = app.add_subcommand(
      "keys", "Print every key of a scenario (or of a sweep or tune file) as a Markdown table");
  std::string keys_of = "scenario";
  keys->add_option("file", keys_of, "which file's keys: scenario (the default), sweep or tune")
      ->check(CLI::IsMember({"scenario", "sweep", "tune"}));
  CLI::App* metrics =
      app.add_subcommand("metrics", "Print every metric a run reports as a Markdown table");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return parseFailure(app, e);
  }
  CLI::App* const command = app.get_subcommands().empty() ? nullptr : app.get_subcommands().front();
  const std::string command_name = command ? command->get_name() : "run";
  return runGuarded(command_name, [&]() -> int {
    if (app.got_subcommand("sweep")) return rowsim::app::sweepCommand(sweep);
    if (app.got_subcommand("sweep-case")) return rowsim::app::sweepCaseCommand(sweep_case);
    if (app.got_subcommand("tune")) return rowsim::app::tuneCommand(tune);
    if (app.got_subcommand("bench")) return rowsim::app::benchCommand(bench);
    if (app.got_subcommand("validate")) return rowsim::app::validateCommand(validate);
    if (app.got_subcommand("model-check")) return rowsim::app::modelCheckCommand(model_check);
    if (keys->parsed()) {
      std::cout << (keys_of == "sweep"  ? rowsim::app::sweepFileKeysMarkdown()
                    : keys_of == "tune" ? rowsim::app::tuneFileKeysMarkdown()
                                        : rowsim::scenario::keysMarkdown());
      return 0;
    }
    if (metrics->parsed()) {
      std::cout << rowsim::metrics::metricsMarkdown();
      return 0;
    }
    // `rowsim` alone, like `rowsim run`, runs the built-in default scenario.
    return rowsim::app::runCommand(run);
  });
}

}  // namespace

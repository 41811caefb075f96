// The rowsim command line end to end: the same scenario and seed give the
// same bytes; rendering and the controller's packaging (built in or loaded
// as a plugin) change nothing; a sweep's numbers do not depend on its
// worker count; bad input is exit 2 with a message naming file and key and
// leaves no output folder.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "run_helpers.hpp"
#include "sim/os/malloc_tunables.hpp"

namespace rowsim::test {
namespace {

// A short field run: 4 m of soybean rows is enough faces and stations to
// compare, in about a second.
const std::string kShortRunNoSeed = "run --set tractor.run_length_m=4 --quiet";
const std::string kShortRun = kShortRunNoSeed + " --seed 7";

// Metrics that measure the computer running the simulation, not the
// simulation: excluded from comparisons.
nlohmann::json simulationMetrics(nlohmann::json metrics) {
  metrics.erase("wall_time_s");
  metrics.erase("real_time_factor");
  metrics.erase("render_time_s");
  return metrics;
}

void expectSameRun(const std::filesystem::path& a, const std::filesystem::path& b) {
  for (const char* file : {"trace.csv", "faces.csv", "stations.csv"}) {
    EXPECT_EQ(readFile(a / file), readFile(b / file)) << file;
  }
  EXPECT_EQ(simulationMetrics(readJson(a / "summary.json")["metrics"]),
            simulationMetrics(readJson(b / "summary.json")["metrics"]));
}

TEST(Cli, SameScenarioAndSeedGiveTheSameBytes) {
  const auto a = freshDir("determinism_a");
  const auto b = freshDir("determinism_b");
  ASSERT_EQ(runRowsim(kShortRun + " --no-report --out " + a.string()).exit_code, 0);
  ASSERT_EQ(runRowsim(kShortRun + " --no-report --out " + b.string()).exit_code, 0);
  expectSameRun(a, b);
  EXPECT_FALSE(readFile(a / "trace.csv").empty());
}

// --summary-only (a study's case whose study reads only its summary):
// summary.json alone, with the metrics of the run that writes everything.
TEST(Cli, ASummaryOnlyRunWritesItsSummaryAloneWithTheSameMetrics) {
  const auto full = freshDir("summary_only_full");
  const auto alone = freshDir("summary_only_alone");
  ASSERT_EQ(runRowsim(kShortRun + " --no-report --out " + full.string()).exit_code, 0);
  ASSERT_EQ(runRowsim(kShortRun + " --summary-only --out " + alone.string()).exit_code, 0);
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(alone)) {
    if (entry.path().filename().string().front() != '.') {  // the folder's own marker
      files.push_back(entry.path().filename().string());
    }
  }
  EXPECT_EQ(files, std::vector<std::string>{"summary.json"});
  EXPECT_EQ(simulationMetrics(readJson(full / "summary.json")["metrics"]),
            simulationMetrics(readJson(alone / "summary.json")["metrics"]));
}

TEST(Cli, ARosPackageTractorRunsOnItsPackagePathAndNotWithout) {
  // tests/data/ros_packages/zl1_description: the shipped tractor laid out as
  // a ROS package, its bonnet mesh a package:// URI. On the package path it
  // is the shipped tractor, so the run is the shipped run, byte for byte.
  const std::string urdf =
      std::string(ROWSIM_SOURCE_DIR) + "/tests/data/ros_packages/zl1_description/urdf/zl1.urdf";
  const std::string packages = std::string(ROWSIM_SOURCE_DIR) + "/tests/data/ros_packages";
  const auto shipped = freshDir("package_shipped");
  const auto ros = freshDir("package_ros");
  ASSERT_EQ(runRowsim(kShortRun + " --no-report --out " + shipped.string()).exit_code, 0);
  ASSERT_EQ(
      runRowsim(kShortRun + " --no-report --set tractor.urdf=" + urdf +
                " --set models.package_path=/nonexistent:" + packages + " --out " + ros.string())
          .exit_code,
      0);
  expectSameRun(shipped, ros);
  const auto refused = freshDir("package_refused");
  const CommandResult r =
      runRowsim(kShortRun + " --set tractor.urdf=" + urdf + " --out " + refused.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("zl1.urdf"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("models.package_path"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(refused));
}

// A write that fails (a full disk) is never exit 0: `rowsim keys >
// /dev/full` exited 0 having printed nothing.
TEST(Cli, AFailedWriteToStandardOutputIsExitTwo) {
  EXPECT_EQ(runRowsim("keys >/dev/full").exit_code, 2);
  EXPECT_EQ(runRowsim("metrics >/dev/full").exit_code, 2);
  EXPECT_EQ(runRowsim("keys >/dev/null").exit_code, 0);
}

// `rowsim model-check t.urdf` looked in the source tree, not the working
// folder: a relative path on the command line is the user's.
TEST(Cli, ModelCheckReadsARelativePathFromTheWorkingFolder) {
  const std::filesystem::path dir = freshDir("model_check_relative");
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(std::string(ROWSIM_SOURCE_DIR) + "/models/tractor/kubota_zl1_33.urdf",
                             dir / "my_tractor.urdf");
  std::filesystem::copy(std::string(ROWSIM_SOURCE_DIR) + "/models/tractor/meshes", dir / "meshes",
                        std::filesystem::copy_options::recursive);
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  const CommandResult r = runRowsim("model-check my_tractor.urdf");
  std::filesystem::current_path(before);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find((dir / "my_tractor.urdf").string()), std::string::npos) << r.output;
}

TEST(Cli, ModelCheckPrintsTheRolesItFindsAndRefusesWhatARunWould) {
  // The shipped tractor: its wheels and hitch as docs/models.md gives them.
  const CommandResult tractor = runRowsim("model-check " + std::string(ROWSIM_SOURCE_DIR) +
                                          "/models/tractor/kubota_zl1_33.urdf");
  EXPECT_EQ(tractor.exit_code, 0) << tractor.output;
  for (const char* part :
       {"mass 1410.0 kg", "wheelbase 1.750 m", "'wheel_rear_left' at (0.000, 0.600, 0.000) m",
        "radius 0.565 m, width 0.315 m", "hitch link 'hitch' at (-0.700, 0.000, -0.115) m",
        "ok: rowsim can run this model"}) {
    EXPECT_NE(tractor.output.find(part), std::string::npos) << part << " in " << tractor.output;
  }
  const CommandResult implement = runRowsim("model-check " + std::string(ROWSIM_SOURCE_DIR) +
                                            "/models/implement/side_shift_implement.urdf");
  EXPECT_EQ(implement.exit_code, 0) << implement.output;
  EXPECT_NE(implement.output.find("slide joint 'side_shift'"), std::string::npos)
      << implement.output;
  EXPECT_NE(implement.output.find("(200.0 kg)"), std::string::npos) << implement.output;
  // A ROS-style tractor without its roles named: what a run would refuse.
  const std::string packages = std::string(ROWSIM_SOURCE_DIR) + "/tests/data/ros_packages";
  const CommandResult unnamed = runRowsim(
      "model-check " + packages +
      "/compact_tractor_description/urdf/compact_tractor.urdf --set models.package_path=" +
      packages);
  EXPECT_EQ(unnamed.exit_code, 2) << unnamed.output;
  EXPECT_NE(unnamed.output.find("no link 'chassis'"), std::string::npos) << unnamed.output;
  EXPECT_NE(unnamed.output.find("tractor.chassis_link"), std::string::npos) << unnamed.output;
}

TEST(Cli, ADifferentSeedGivesADifferentRun) {
  const auto a = freshDir("seed_a");
  const auto b = freshDir("seed_b");
  ASSERT_EQ(runRowsim(kShortRun + " --no-report --out " + a.string()).exit_code, 0);
  ASSERT_EQ(runRowsim(kShortRunNoSeed + " --seed 8 --no-report --out " + b.string()).exit_code, 0);
  EXPECT_NE(readFile(a / "trace.csv"), readFile(b / "trace.csv"));
}

TEST(Cli, RenderingChangesNoResult) {
  const auto plain = freshDir("render_off");
  const auto rendered = freshDir("render_on");
  ASSERT_EQ(runRowsim(kShortRun + " --out " + plain.string()).exit_code, 0);
  const std::string render =
      " --render --set render.width_px=320 --set render.height_px=240 --set render.fps=10";
  const CommandResult r = runRowsim(kShortRun + render + " --out " + rendered.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expectSameRun(plain, rendered);
  ASSERT_TRUE(std::filesystem::exists(rendered / "video.mp4"));
  ASSERT_TRUE(std::filesystem::exists(rendered / "frames" / "00000.png"));
  // Rendering's wall time is reported apart from the simulation's.
  EXPECT_GT(readJson(rendered / "summary.json")["metrics"]["render_time_s"].get<double>(), 0.0);
  EXPECT_FALSE(readJson(plain / "summary.json")["metrics"].contains("render_time_s"));
  EXPECT_TRUE(std::filesystem::exists(rendered / "report.html"));
  EXPECT_TRUE(std::filesystem::exists(plain / "field_run.png"));

  if (std::system("command -v ffprobe > /dev/null") != 0) GTEST_SKIP() << "ffprobe not installed";
  const std::string probe =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height -of csv=p=0 " +
      (rendered / "video.mp4").string() + " > " + (rendered / "probe.txt").string();
  ASSERT_EQ(std::system(probe.c_str()), 0);
  int width = 0, height = 0, frames = 0;
  ASSERT_EQ(
      std::sscanf(readFile(rendered / "probe.txt").c_str(), "%d,%d,%d", &width, &height, &frames),
      3);
  EXPECT_EQ(width, 320);
  EXPECT_EQ(height, 240);
  // One frame at t = 0 and one every 1/fps of simulated time after it.
  const double sim_time_s =
      readJson(rendered / "summary.json")["metrics"]["sim_time_s"].get<double>();
  EXPECT_NEAR(frames, static_cast<int>(sim_time_s * 10) + 1, 1);
}

TEST(Cli, ARenderedRunLogsItsProgressEveryTenPercentWhereStderrIsNoTerminal) {
  // The test's pipe is not a terminal: a rendered run (minutes long in
  // earnest) writes one line per 10 % instead of a redrawn one.
  const auto out = freshDir("render_progress");
  const CommandResult r = runRowsim(
      "run --set tractor.run_length_m=4 --seed 7 --no-report --render --set render.width_px=64 "
      "--set render.height_px=48 --set render.fps=5 --out " +
      out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* percent : {": 10 %  t = ", ": 50 %  t = ", ": 90 %  t = "}) {
    EXPECT_NE(r.output.find(percent), std::string::npos) << percent << " in:\n" << r.output;
  }
  EXPECT_NE(r.output.find("  frame "), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\r'), std::string::npos) << "no redrawn line on a pipe";
}

TEST(Cli, BenchRunsWithSetOverridesAndRefusesBadOnes) {
  // Half the physics rate: 500 steps per simulated second, give or take
  // the settling and the last step.
  const CommandResult half = runRowsim("bench --repeat 1 --set sim.physics_rate_hz=500");
  ASSERT_EQ(half.exit_code, 0) << half.output;
  long long steps = 0;
  double simulated_s = 0;
  const std::size_t at = half.output.find("simulated time");
  ASSERT_NE(at, std::string::npos) << half.output;
  ASSERT_EQ(std::sscanf(half.output.c_str() + at, "simulated time %lf s in %lld physics steps",
                        &simulated_s, &steps),
            2)
      << half.output;
  EXPECT_GT(simulated_s, 40.0) << "the 20 m run at 0.5 m/s";
  EXPECT_NEAR(static_cast<double>(steps), simulated_s * 500, 50.0) << half.output;

  const CommandResult bad = runRowsim("bench --set sim.physics_rate_hz=7");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("sim.physics_rate_hz"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("out of range"), std::string::npos) << bad.output;
}

TEST(Cli, ThePluginLibraryBehavesLikeTheBuiltInController) {
  const auto builtin = freshDir("controller_builtin");
  const auto plugin = freshDir("controller_plugin");
  ASSERT_EQ(runRowsim(kShortRun + " --no-report --out " + builtin.string()).exit_code, 0);
  const CommandResult r = runRowsim(kShortRun + " --no-report --controller " + ROWGUIDE_SHARED +
                                    " --out " + plugin.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expectSameRun(builtin, plugin);
  EXPECT_EQ(readJson(plugin / "summary.json")["controller"]["library"].get<std::string>(),
            std::string(ROWGUIDE_SHARED));
}

TEST(Cli, ASweepGivesTheSameNumbersSerialAndParallel) {
  const auto serial = freshDir("sweep_serial");
  const auto parallel = freshDir("sweep_parallel");
  const std::string sweep = std::string(SCENARIO_TEST_DIR) + "/reduced_frequency_response.yaml";
  ASSERT_EQ(runRowsim("sweep " + sweep + " -j 1 --quiet --out " + serial.string()).exit_code, 0);
  ASSERT_EQ(runRowsim("sweep " + sweep + " -j 2 --quiet --out " + parallel.string()).exit_code, 0);
  const nlohmann::json a = readJson(serial / "sweep.json");
  const nlohmann::json b = readJson(parallel / "sweep.json");
  ASSERT_EQ(a["cases"].size(), b["cases"].size());
  for (std::size_t i = 0; i < a["cases"].size(); ++i) {
    EXPECT_EQ(simulationMetrics(a["cases"][i]["metrics"]),
              simulationMetrics(b["cases"][i]["metrics"]));
  }
  // The thesis's frequency response: gain falls and lag grows with frequency.
  const nlohmann::json& points = a["bode"][0]["points"];
  ASSERT_GE(points.size(), 3u);
  for (std::size_t i = 1; i < points.size(); ++i) {
    // The dead band's stops move the measured amplitude at low frequency:
    // +-10 mm on the 150 mm stroke is up to 20 log10(170 / 150) = 1.1 dB;
    // two cycles of one seed average little of it, so 0.5 dB (the full
    // validation holds 0.2 dB over its seeds and cycles).
    EXPECT_LT(points[i]["gain_db"].get<double>(), points[i - 1]["gain_db"].get<double>() + 0.5)
        << "gain must not rise with frequency beyond the dead band's low-frequency ripple";
    EXPECT_GT(points[i]["phase_lag_deg"].get<double>(),
              points[i - 1]["phase_lag_deg"].get<double>());
  }
  EXPECT_TRUE(std::filesystem::exists(serial / "bode.png"));
  EXPECT_TRUE(std::filesystem::exists(serial / "sweep.csv"));
  EXPECT_TRUE(std::filesystem::exists(serial / "report.html"));
  // Cases run side by side share the CPUs: one thread each.
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(parallel / "cases")) {
    EXPECT_EQ(readJson(entry.path() / "summary.json")["threads"].get<int>(), 1) << entry.path();
    ++cases;
  }
  EXPECT_EQ(cases, static_cast<int>(b["cases"].size()));
}

// The 3-case field sweep tests/scenario/short_field_seeds.yaml into a
// fresh DIR/name, as the environment now stands; it must succeed.
std::filesystem::path sweepShortFieldSeeds(const std::string& name) {
  const std::string sweep = std::string(SCENARIO_TEST_DIR) + "/short_field_seeds.yaml";
  const auto out = freshDir(name);
  const CommandResult r = runRowsim("sweep " + sweep + " -j 2 --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return out;
}

// Case `name`'s CSVs in sweep folder `a` are written and equal `b`'s.
void expectSameCaseTables(const std::filesystem::path& a, const std::filesystem::path& b,
                          const std::filesystem::path& name) {
  for (const char* file : {"trace.csv", "faces.csv", "stations.csv", "psd.csv"}) {
    const std::string bytes = readFile(a / "cases" / name / file);
    EXPECT_FALSE(bytes.empty()) << name << "/" << file;
    EXPECT_EQ(bytes, readFile(b / "cases" / name / file)) << name << "/" << file;
  }
}

// The cache of mesh imports (sim/geometry/mesh_cache.hpp) changes no byte
// a sweep writes: its cases run with no cache, with an empty one (each case
// imports and stores) and with that one filled (each case answered from
// it), and every case's CSVs are the same.
TEST(Cli, ASweepWritesTheSameBytesWithAndWithoutTheMeshCache) {
  const auto cache = freshDir("mesh_cache");
  const char* was = std::getenv("ROWSIM_CACHE_DIR");
  const std::string saved = was != nullptr ? was : "";
  ::setenv("ROWSIM_CACHE_DIR", "", 1);
  const auto none = sweepShortFieldSeeds("sweep_no_cache");
  ::setenv("ROWSIM_CACHE_DIR", cache.c_str(), 1);
  const auto cold = sweepShortFieldSeeds("sweep_cold_cache");
  std::size_t entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(cache / "meshes")) {
    EXPECT_EQ(entry.path().extension(), ".mesh") << entry.path();
    ++entries;
  }
  EXPECT_EQ(entries, 2u);  // the bonnet and the leaflet
  const auto warm = sweepShortFieldSeeds("sweep_warm_cache");
  if (was != nullptr) {
    ::setenv("ROWSIM_CACHE_DIR", saved.c_str(), 1);
  } else {
    ::unsetenv("ROWSIM_CACHE_DIR");
  }
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(none / "cases")) {
    expectSameCaseTables(none, cold, entry.path().filename());
    expectSameCaseTables(none, warm, entry.path().filename());
    ++cases;
  }
  EXPECT_EQ(cases, 3);
}

// A study's cases start as forked copies of it (case_runner.hpp), which
// skip the exec and the libraries' loading; ROWSIM_CASE_START=exec has each
// exec rowsim as before. Either way every case writes the same bytes.
TEST(Cli, ASweepsCasesWriteTheSameBytesForkedOrExeced) {
  ::setenv("ROWSIM_CASE_START", "fork", 1);
  const auto forked = sweepShortFieldSeeds("sweep_forked_cases");
  ::setenv("ROWSIM_CASE_START", "exec", 1);
  const auto execed = sweepShortFieldSeeds("sweep_execed_cases");
  ::unsetenv("ROWSIM_CASE_START");
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(forked / "cases")) {
    const std::filesystem::path name = entry.path().filename();
    expectSameCaseTables(forked, execed, name);
    nlohmann::json a = readJson(forked / "cases" / name / "summary.json");
    nlohmann::json b = readJson(execed / "cases" / name / "summary.json");
    for (nlohmann::json* summary : {&a, &b}) {
      (*summary)["metrics"] = simulationMetrics((*summary)["metrics"]);
      (*summary)["controller"].erase("timing");
    }
    EXPECT_EQ(a, b) << name;
    ++cases;
  }
  EXPECT_EQ(cases, 3);
}

// rowsim tune: the same candidates whatever the worker count (every
// candidate on the same seeds, the search deterministic), and best.yaml's
// keys, run by hand on those seeds, give the objective tune.csv reports.
TEST(Cli, ATuneIsRepeatableAndItsBestReproducesByHand) {
  const auto serial = freshDir("tune_serial");
  const auto parallel = freshDir("tune_parallel");
  const std::string tune = std::string(SCENARIO_TEST_DIR) + "/tiny_tune.yaml";
  ASSERT_EQ(runRowsim("tune " + tune + " -j 1 --quiet --out " + serial.string()).exit_code, 0);
  ASSERT_EQ(runRowsim("tune " + tune + " -j 2 --quiet --out " + parallel.string()).exit_code, 0);
  EXPECT_EQ(readFile(serial / "tune.csv"), readFile(parallel / "tune.csv"));
  EXPECT_EQ(readFile(serial / "best.yaml"), readFile(parallel / "best.yaml"));
  for (const char* file : {"convergence.png", "report.html"}) {
    EXPECT_TRUE(std::filesystem::exists(serial / file)) << file;
  }

  // The best search candidate's row: its keys and objective.
  std::istringstream csv(readFile(serial / "tune.csv"));
  std::string line;
  std::getline(csv, line);  // header: candidate,phase,label,seeds,moving_average,deadband,objective
  std::string best_average, best_deadband;
  double best_objective = INFINITY;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
    ASSERT_GE(f.size(), 7u) << line;
    if (f[1] == "holdout") continue;
    if (std::stod(f[6]) < best_objective) {
      best_objective = std::stod(f[6]);
      best_average = f[4];
      best_deadband = f[5];
    }
  }
  const std::string yaml = readFile(serial / "best.yaml");
  EXPECT_NE(yaml.find("controller.moving_average: " + best_average + "\n"), std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("controller.deadband_mm: " + best_deadband + "\n"), std::string::npos)
      << yaml;
  double sum_mm = 0;
  for (const int seed : {1, 2}) {
    const auto out = freshDir("tune_by_hand_" + std::to_string(seed));
    ASSERT_EQ(runRowsim("run " + std::string(ROWSIM_SOURCE_DIR) +
                        "/scenarios/field/soybean_1.5.yaml --set tractor.run_length_m=5" +
                        " --set controller.moving_average=" + best_average +
                        " --set controller.deadband_mm=" + best_deadband + " --seed " +
                        std::to_string(seed) + " --quiet --out " + out.string())
                  .exit_code,
              0);
    sum_mm += readJson(out / "summary.json")["metrics"]["implement_rms_mm"].get<double>();
  }
  // The same runs: the same numbers, to the last bits of the mean.
  EXPECT_NEAR(sum_mm / 2.0, best_objective, 1e-12 * best_objective);
}

TEST(Cli, BenchLengthReportsPeakMemoryAndTimePerMetreAtBothEnds) {
  const CommandResult r = runRowsim("bench --length-m 40 --set tractor.speed_m_s=3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* line : {"40 m run on a 50 m field", "time per metre, first ",
                           "time per metre, last ", "peak resident memory"}) {
    EXPECT_NE(r.output.find(line), std::string::npos) << line << " in:\n" << r.output;
  }
  const CommandResult short_run = runRowsim("bench --length-m 5");
  EXPECT_NE(short_run.exit_code, 0) << short_run.output;
  EXPECT_NE(short_run.output.find("--length-m"), std::string::npos) << short_run.output;
}

// The bench's scratch folders (startup_bench.cpp), in the temporary folder.
int benchScratchFolders() {
  int found = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(std::filesystem::temp_directory_path())) {
    found += e.path().filename().string().rfind("rowsim-bench-", 0) == 0 ? 1 : 0;
  }
  return found;
}

TEST(Cli, BenchStartupReportsEachGoalAndLeavesNothingBehind) {
  const int before = benchScratchFolders();
  const CommandResult r = runRowsim("bench --startup --repeat 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* line :
       {"`rowsim keys` | ", "`rowsim --version` | ", "process against its step loop | ",
        "valgrind --tool=none", "gdb -batch"}) {
    EXPECT_NE(r.output.find(line), std::string::npos) << line << " in:\n" << r.output;
  }
  EXPECT_NE(r.output.find("x | <= 1.3x |"), std::string::npos) << r.output;
  EXPECT_EQ(benchScratchFolders(), before) << "a rowsim-bench-* folder was left behind";
}

// Runs the short field run with GLIBC_TUNABLES set to `caller` and
// LD_BIND_NOW to `caller_bind_now` (unset for nullptr) and an exec:
// controller that first writes down what it was given: rowsim's summary
// says which malloc tunables it ran with; the controller's file, what its
// child saw of both and of rowsim's marks.
struct TunablesSeen {
  std::string by_rowsim;
  std::string by_child;
};
TunablesSeen runWithCallerTunables(const std::string& name, const char* caller,
                                   const char* caller_bind_now = nullptr) {
  const auto out = freshDir(name);
  const std::filesystem::path seen = out.string() + "_child_env.txt";
  const std::string client =
      std::string(ROWSIM_SOURCE_DIR) + "/controller/clients/python/rowguide_client.py";
  const std::string controller = "'exec:sh -c \"printenv GLIBC_TUNABLES > " + seen.string() +
                                 "; printenv ROWSIM_CALLER_GLIBC_TUNABLES >> " + seen.string() +
                                 "; printenv LD_BIND_NOW >> " + seen.string() +
                                 "; printenv ROWSIM_CALLER_LD_BIND_NOW >> " + seen.string() +
                                 "; exec python3 " + client + "\"'";
  const auto set = [](const char* name, const char* value) {
    if (value != nullptr) {
      ::setenv(name, value, 1);
    } else {
      ::unsetenv(name);
    }
  };
  set("GLIBC_TUNABLES", caller);
  set("LD_BIND_NOW", caller_bind_now);
  const CommandResult r =
      runRowsim(kShortRun + " --no-report --controller " + controller + " --out " + out.string());
  ::unsetenv("GLIBC_TUNABLES");
  ::unsetenv("LD_BIND_NOW");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  if (r.exit_code != 0) return {};
  return {readJson(out / "summary.json")["malloc_tunables"].get<std::string>(), readFile(seen)};
}

TEST(Cli, RowsimRunsWithItsMallocTunablesAndItsChildrenWithTheCallers) {
  const TunablesSeen unset = runWithCallerTunables("tunables_unset", nullptr);
  const TunablesSeen other = runWithCallerTunables("tunables_other", "glibc.rtld.nns=4", "yes");
  const TunablesSeen own = runWithCallerTunables("tunables_own", "glibc.malloc.arena_max=2");
#ifdef ROWSIM_SANITIZED
  // The sanitizers' allocator is not glibc's: rowsim starts once, as it is.
  EXPECT_NE(unset.by_rowsim.find("sanitizer"), std::string::npos) << unset.by_rowsim;
#else
  EXPECT_EQ(unset.by_rowsim, kRowsimMallocTunables);
  EXPECT_EQ(other.by_rowsim, std::string("glibc.rtld.nns=4:") + kRowsimMallocTunables);
  EXPECT_EQ(own.by_rowsim, "glibc.malloc.arena_max=2");
#endif
  // A child gets the environment rowsim was given, and nothing of rowsim's
  // second start (whose LD_BIND_NOW binds rowsim's libraries at once).
  EXPECT_EQ(unset.by_child, "");
  EXPECT_EQ(other.by_child, "glibc.rtld.nns=4\nyes\n");
  EXPECT_EQ(own.by_child, "glibc.malloc.arena_max=2\n");
}

TEST(Cli, AReplayedTrackIsDrivenAsRecorded) {
  const auto out = freshDir("replay");
  const CommandResult r = runRowsim(
      "run --quiet --no-report --set tractor.run_length_m=12 --set driver.mode=replay "
      "--set driver.track_csv=" +
      std::string(SCENARIO_TEST_DIR) + "/replay_track.csv --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // stations.csv: distance_m, tractor_offset_m, implement_offset_m. The
  // driver steers along the recorded 40 mm, 12 m sine as a person would:
  // with look-ahead and reaction delay it overshoots the turns by up to
  // about 25 mm, and the tractor bounces on the rough soil by a few mm. So
  // the track is followed in shape and within 20 mm RMS, against the
  // record's own 28 mm RMS. The soil's realisation matters: over seeds 1-4
  // the correlation was 0.895-0.976 and the RMS 9-16 mm.
  constexpr double kFollowRms_m = 0.020;
  constexpr double kMinCorrelation = 0.85;
  double sum_tr = 0, sum_tt = 0, sum_rr = 0;
  std::istringstream lines(readFile(out / "stations.csv"));
  std::string line;
  std::getline(lines, line);
  int stations = 0;
  double sum_sq = 0;
  while (std::getline(lines, line)) {
    double distance = 0, tractor = 0, implement = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &distance, &tractor, &implement), 3);
    const double recorded = 0.04 * std::sin(2 * 3.14159265358979 * distance / 12.0);
    sum_sq += (tractor - recorded) * (tractor - recorded);
    sum_tr += tractor * recorded;
    sum_tt += tractor * tractor;
    sum_rr += recorded * recorded;
    ++stations;
  }
  ASSERT_EQ(stations, 61);
  EXPECT_LT(std::sqrt(sum_sq / stations), kFollowRms_m);
  EXPECT_GT(sum_tr / std::sqrt(sum_tt * sum_rr), kMinCorrelation);
}

TEST(Cli, AnUnmetExpectationIsExitOne) {
  const auto out = freshDir("expect_fails");
  const CommandResult r = runRowsim("run " + std::string(SCENARIO_TEST_DIR) +
                                    "/impossible_expectation.yaml --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("implement_rms_mm"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out / "summary.json")) << "a run that ran keeps its results";
}

struct BadInput {
  const char* name;
  std::string arguments;
  std::vector<std::string> message_parts;  // all must appear in the message
};

// Test names and failure messages show the case's name, not its bytes.
void PrintTo(const BadInput& input, std::ostream* os) { *os << input.name; }

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, IsExitTwoWithAClearMessageAndNoFolder) {
  const auto out = freshDir(std::string("bad_") + GetParam().name);
  const CommandResult r = runRowsim(GetParam().arguments + " --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  for (const auto& part : GetParam().message_parts) {
    EXPECT_NE(r.output.find(part), std::string::npos)
        << "'" << part << "' missing from: " << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(out)) << "a failed run must not leave an output folder";
  for (const auto& entry : std::filesystem::directory_iterator(out.parent_path())) {
    EXPECT_EQ(entry.path().filename().string().find("." + out.filename().string() + ".partial"),
              std::string::npos)
        << "staging folder left behind: " << entry.path();
  }
}

const std::string kTests = SCENARIO_TEST_DIR;

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadInput,
    ::testing::Values(
        BadInput{"malformed_yaml",
                 "run " + kTests + "/bad/malformed.yaml",
                 {"malformed.yaml:", "invalid YAML"}},
        BadInput{"empty_file", "run " + kTests + "/bad/empty.yaml", {"empty.yaml", "empty"}},
        BadInput{"unknown_key",
                 "run " + kTests + "/bad/typo.yaml",
                 {"typo.yaml:4", "tractor.sped_m_s", "unknown key"}},
        BadInput{"wrong_type",
                 "run " + kTests + "/bad/wrong_type.yaml",
                 {"wrong_type.yaml:3", "sensor.mirror_rpm", "expected"}},
        BadInput{"out_of_range",
                 "run --set tractor.speed_m_s=12",
                 {"tractor.speed_m_s", "out of range", "m/s"}},
        BadInput{"missing_mesh",
                 "run --set field.leaflet_mesh=/nonexistent/leaf.obj",
                 {"/nonexistent/leaf.obj"}},
        BadInput{"broken_urdf",
                 "run --set tractor.urdf=" + kTests + "/bad/broken.urdf",
                 {"broken.urdf"}},
        BadInput{"missing_urdf_link",
                 "run --set tractor.urdf=" + kTests + "/bad/no_wheels.urdf",
                 {"no_wheels.urdf", "wheel_front_left"}},
        BadInput{"missing_plugin",
                 "run --controller /nonexistent/libmine.so",
                 {"/nonexistent/libmine.so"}},
        BadInput{
            "bad_controller_value", "run --set controller.extra=threshold_mm=-5", {"threshold_mm"}},
        BadInput{"unknown_camera",
                 "run --render --set render.camera=fisheye",
                 {"render.camera", "fisheye"}},
        BadInput{"odd_frame_size", "run --render --set render.width_px=641", {"even"}},
        BadInput{
            "missing_scenario", "run /nonexistent/scenario.yaml", {"/nonexistent/scenario.yaml"}}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace rowsim::test

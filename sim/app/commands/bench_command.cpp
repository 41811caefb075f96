#include "sim/app/commands/bench_command.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>

#include "render/drawing/image/png_writer.hpp"
#include "render/drawing/recording/run_recording.hpp"
#include "render/drawing/scene/scene_renderer.hpp"
#include "render/drawing/video/video_encoder.hpp"
#include "sim/app/files/output_folder.hpp"
#include "sim/app/pipeline/run_pipeline.hpp"
#include "sim/app/studies/length_bench.hpp"
#include "sim/app/studies/startup_bench.hpp"
#include "sim/app/studies/transport_bench.hpp"
#include "sim/core/input_error.hpp"
#include "sim/os/malloc_tunables.hpp"
#include "sim/run/field_scenery.hpp"
#include "sim/run/field_specs.hpp"
#include "sim/run/part_params.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/load.hpp"
#include "sim/sensor/polygon_mirror.hpp"
#include "sim/world/collision_groups.hpp"

namespace rowsim::app {
namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Bullet's own work in a run as it runs: the wall time of each step and of
// each ray's cast, summed (cache effects included; rays cast on their own
// thread are timed there) [s].
struct WorkTime {
  double steps_s = 0;
  double rays_s = 0;
};

class WorkTimer final : public world::WorkProbe {
 public:
  void stepBegins() override { step_start_ = Clock::now(); }
  void stepEnds() override { time_.steps_s += seconds(step_start_, Clock::now()); }
  void castBegins() override { cast_start_ = Clock::now(); }
  void castEnds() override { time_.rays_s += seconds(cast_start_, Clock::now()); }
  // Read once the world's rays are in (PhysicsWorld::settleRays).
  const WorkTime& time() const { return time_; }

 private:
  Clock::time_point step_start_;  // the stepping thread's
  Clock::time_point cast_start_;  // the casting thread's
  WorkTime time_;
};

// Every ray a run asks, in order (to cast them again in a bare world).
class RayRecorder final : public world::WorkProbe {
 public:
  void rayAsked(const world::RayQuery& ray) override { rays.push_back(ray); }
  std::vector<world::RayQuery> rays;
};

struct Timing {
  double setup_s = 0, loop_s = 0, steps_s = 0, rays_s = 0, pose_rays_s = 0;
  double one_thread_loop_s = 0;  // the loop with every ray cast on the stepping thread
  WorkTime in_loop;              // Bullet's work timed inside the run's loop
  std::int64_t steps = 0, rays = 0;
  double sim_time_s = 0;
};

double castAll(world::PhysicsWorld& world, const std::vector<world::RayQuery>& rays,
               std::size_t begin, std::size_t end, double& sink) {
  const auto a = Clock::now();
  for (std::size_t i = begin; i < end; ++i) {
    sink += world.castRay(rays[i].origin_W, rays[i].direction_W, rays[i].max_m, rays[i].mask)
                .distance_m;
  }
  return seconds(a, Clock::now());
}

// The run's own rays cast again in a bare world of the same scenery: their
// time [s]. A field's tiles are made around the rays as they go, untimed,
// with every plant in; a rig's world is the rig as it stands at the start.
double castAgain(const scenario::Scenario& s, const std::vector<world::RayQuery>& rays,
                 world::PhysicsWorld& rig_world, double& sink) {
  if (s.sim.type == scenario::SimType::kRig) return castAll(rig_world, rays, 0, rays.size(), sink);
  world::PhysicsWorld world(s.sim.solver_iterations);
  run::FieldSpecs specs = run::fieldSpecs(s);
  run::FieldScene scene;
  scene.line = specs.line;
  scene.terrain = specs.terrain;
  // A ray reaches under 1 m: tiles standing from kSceneryBehind_m behind a
  // ray's origin to kServed_m + 1 m ahead of it serve every ray starting
  // within kServed_m of it [m].
  constexpr double kServed_m = 4.0;
  constexpr double kRayReach_m = 1.0;
  run::FieldScenery scenery(run::tiledField(s, std::move(specs)), scene, world,
                            run::laserParams(s.sensor), kServed_m + kRayReach_m);
  double total_s = 0;
  for (std::size_t begin = 0; begin < rays.size();) {
    const double x_m = rays[begin].origin_W.x();
    scenery.keep(x_m, x_m);
    scenery.admitAllPlants();
    scenery.waitForWorker();
    std::size_t end = begin;
    while (end < rays.size() && std::abs(rays[end].origin_W.x() - x_m) < kServed_m) ++end;
    total_s += castAll(world, rays, begin, end, sink);
    begin = end;
  }
  return total_s;
}

// Every ray a run of the scenario casts, in order (the run is the same
// every time: the same scenario and seed).
std::vector<world::RayQuery> raysOfRun(const scenario::Scenario& s) {
  RayRecorder recorder;
  run::Simulation sim(s);
  sim.physics().watchWork(&recorder);
  while (!sim.finished()) sim.step();
  sim.physics().settleRays();
  return std::move(recorder.rays);
}

double loopTime_s(const scenario::Scenario& s, int threads) {
  run::Simulation sim(s, threads);
  const auto a = Clock::now();
  while (!sim.finished()) sim.step();
  return seconds(a, Clock::now());
}

Timing measure(const scenario::Scenario& s, const std::vector<world::RayQuery>& rays, int threads) {
  Timing t;
  {
    const auto a = Clock::now();
    run::Simulation sim(s, threads);
    const auto b = Clock::now();
    while (!sim.finished()) sim.step();
    const auto c = Clock::now();
    t.setup_s = seconds(a, b);
    t.loop_s = seconds(b, c);
    t.steps = sim.steps();
    t.rays = sim.raysCast();
    t.sim_time_s = sim.time_s();
  }
  t.one_thread_loop_s = threads > 1 ? loopTime_s(s, 1) : t.loop_s;
  {
    // Bullet's calls timed where the run makes them, on one thread, in a
    // run of their own (the timers cost the loop a little).
    WorkTimer timer;
    run::Simulation sim(s);
    sim.physics().watchWork(&timer);
    while (!sim.finished()) sim.step();
    sim.physics().settleRays();
    t.in_loop = timer.time();
  }
  // The same work, bare: a fresh world of the same scenario stepped as many
  // times (the machine at rest: Bullet's work per step is the same), and
  // the run's rays cast again.
  run::Simulation bare(s);
  world::PhysicsWorld& world = bare.physics();
  const auto a = Clock::now();
  for (std::int64_t i = 0; i < t.steps; ++i) world.step(bare.dt_s());
  const auto b = Clock::now();
  t.steps_s = seconds(a, b);
  double sink = 0;  // keeps the casts from being optimised away
  t.rays_s = castAgain(s, rays, world, sink);

  // The measure of earlier benches, for comparison: as many rays over one
  // face's fan of beams from the rest pose.
  const Eigen::Isometry3d X_WS = bare.implement().X_WS();
  const sensor::LaserParams laser = run::laserParams(s.sensor);
  const sensor::PolygonMirrorParams& mirror = laser.mirror;
  const double face_s = sensor::faceDuration_s(mirror);
  const double reach_m = sensor::castReach_m(laser);
  const auto c = Clock::now();
  for (std::int64_t i = 0; i < t.rays; ++i) {
    const sensor::Beam beam =
        sensor::beamAt(mirror, face_s * (0.3 + 0.4 * static_cast<double>(i % 64) / 64.0));
    const auto answer = world.castRay(X_WS * beam.origin_S, X_WS.linear() * beam.direction_S,
                                      reach_m, world::kLaserSees);
    sink += answer.distance_m;
  }
  t.pose_rays_s = seconds(c, Clock::now());
  if (std::isnan(sink)) std::fprintf(stderr, " ");
  return t;
}

// A new folder of the bench's own in the temporary directory (mkdtemp never
// returns one that existed), removed with everything in it when it goes out
// of scope: so the bench removes nothing rowsim did not make.
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string name = (std::filesystem::temp_directory_path() / "rowsim_bench.XXXXXX").string();
    if (::mkdtemp(name.data()) == nullptr) {
      throw std::runtime_error("rowsim bench: cannot make a scratch folder in " +
                               std::filesystem::temp_directory_path().string());
    }
    path_ = name;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// What a recorded frame costs after it is drawn: a PNG still, and H.264
// encoding by ffmpeg (which runs beside the renderer, in its own process).
void benchFrameOutputs(const render::SceneRenderer& scene, const scenario::RenderParams& params) {
  const ScratchFolder scratch;
  const std::filesystem::path& folder = scratch.path();
  const auto a = Clock::now();
  render::writePng(folder / "still.png", scene.width(), scene.height(), scene.rgb(),
                   render::kStillCompression);
  const auto b = Clock::now();
  constexpr int kEncodedFrames = 30;
  {
    render::VideoEncoder video(folder / "frames.mp4", scene.width(), scene.height(), params.fps);
    for (int i = 0; i < kEncodedFrames; ++i) video.addFrame(scene.rgb());
    video.finish();
  }
  const auto c = Clock::now();
  std::printf("  PNG still             %6.1f ms (compression level %d)\n", 1e3 * seconds(a, b),
              render::kStillCompression);
  std::printf("  H.264 encoding        %6.1f ms a frame (%d frames through ffmpeg, libx264)\n",
              1e3 * seconds(b, c) / kEncodedFrames, kEncodedFrames);
}

void benchRendering(scenario::Scenario s) {
  s.render.enabled = true;
  render::checkRenderSettings(s);
  // One frame: the scene built once, then drawn as the run goes on (a
  // frame every 0.5 s of travel, so the terrain window moves as in a video).
  run::Simulation sim(s, 1, {}, run::SceneryViewer::kRenderer);
  render::SceneRenderer scene(sim, s.render);
  double frame_s = 1e9;
  double assembly_s = 0;  // of the best frame
  render::FrameTimes best;
  int frames = 0;
  for (int i = 0; i < 8 && !sim.finished(); ++i) {
    for (int k = 0; k < 500 && !sim.finished(); ++k) sim.step();
    const auto a = Clock::now();
    scene.draw(sim);
    const double took_s = seconds(a, Clock::now());
    if (took_s < frame_s) {
      frame_s = took_s;
      assembly_s = scene.lastAssembly_s();
      best = scene.lastFrameTimes();
    }
    ++frames;
  }
  std::printf("render: one %dx%d %s frame   %.1f ms (best of %d, readback included)\n",
              s.render.width_px, s.render.height_px, s.render.camera.c_str(), 1e3 * frame_s,
              frames);
  std::printf("  scene assembly        %6.1f ms (terrain window, poses)\n", 1e3 * assembly_s);
  std::printf("  draw + rasterise      %6.1f ms (%ld triangles, llvmpipe)\n", 1e3 * best.draw_s,
              best.triangles);
  std::printf("  anti-aliasing         %6.1f ms (%s)\n", 1e3 * best.antialias_s,
              render::kSceneAntiAliasing == render::AntiAliasing::kFxaa ? "FXAA pass"
                                                                        : "multisample resolve");
  std::printf("  readback              %6.1f ms\n", 1e3 * best.readback_s);
  benchFrameOutputs(scene, s.render);
  // The whole run, rendered and encoded, into a throwaway folder.
  const ScratchFolder scratch;
  const std::filesystem::path out = scratch.path() / "run";
  RunOptions options;
  options.quiet = true;
  options.report = false;
  options.observers = render::makeRenderObservers;
  const auto a = Clock::now();
  const RunOutcome outcome = executeRun(s, out, options);
  const double total_s = seconds(a, Clock::now());
  std::printf(
      "render: whole run at %d fps   %.1f s for %.1f s simulated (video, stills, encoding)\n",
      s.render.fps, total_s, outcome.summary["metrics"]["sim_time_s"].get<double>());
}

}  // namespace

void addBenchCommand(CLI::App& app, BenchRequest& request) {
  CLI::App* bench =
      app.add_subcommand("bench", "Time a headless run and the bare Bullet work it needs");
  bench->add_option("scenario", request.scenario_file,
                    "scenario (default: soybean rows at 0.5 m/s, 20 m)");
  bench->add_option("--repeat", request.repeat, "best of this many runs")
      ->check(CLI::Range(1, 100));
  bench->add_flag("--render", request.render,
                  "also time rendering (a chase frame, the whole run at 30 fps)");
  bench->add_flag(
      "--transports", request.transports,
      "compare the controller transports: in-process, isolate:, exec: Python reference");
  bench->add_option("--controller", request.controllers,
                    "compare these controller specs (repeatable) with the in-process rowguide");
  bench
      ->add_option("--length-m", request.length_m,
                   "time a run this long (field 10 m longer): peak memory, time per metre")
      ->check(CLI::Range(20.0, 4990.0));
  bench->add_option("--set", request.sets,
                    "override a scenario key, e.g. --set sim.physics_rate_hz=500 (repeatable)");
  bench->add_flag("--startup", request.startup,
                  "time what rowsim pays outside the physics: keys, --version, a short run against "
                  "its step loop, valgrind and gdb");
  bench->add_flag("--studies", request.studies,
                  "with --startup: also validate --seeds 10 and a sweep against their step loops");
  bench->add_option("--sweep-cases", request.sweep_cases, "with --studies: the sweep's cases")
      ->check(CLI::Range(1, 10000));
  bench
      ->add_option("--threads", request.threads,
                   "threads the timed run may use, as rowsim run --threads (default as there)")
      ->check(CLI::Range(1, 2));
}

int benchCommand(const BenchRequest& request) {
  if (request.startup) {
    benchStartup(request.repeat, request.studies, request.sweep_cases);
    return 0;
  }
  if (request.transports || !request.controllers.empty()) {
    const scenario::Scenario s = request.scenario_file.empty()
                                     ? scenario::defaultScenario()
                                     : scenario::loadScenario(request.scenario_file);
    std::vector<std::string> specs = request.controllers;
    if (request.transports) {
      for (const std::string& spec : standardTransports()) specs.push_back(spec);
    }
    benchTransports(s, specs, request.repeat);
    return 0;
  }
  scenario::Scenario s = request.scenario_file.empty()
                             ? scenario::defaultScenario()
                             : scenario::loadScenario(request.scenario_file);
  if (request.scenario_file.empty()) {
    s.name = "soybean_0.5_bench";
    s.tractor.speed_m_s = 0.5;
  }
  if (request.length_m > 0) {
    s.field.length_m = request.length_m + 10.0;
    s.tractor.run_length_m = request.length_m;
  }
  for (const std::string& set : request.sets) scenario::applyOverride(s, set, "--set " + set);
  scenario::validateScenario(s);
  const int threads = request.threads.value_or(defaultRunThreads());
  if (request.length_m > 0) {
    benchLength(s, threads);
    return 0;
  }
  const std::vector<world::RayQuery> rays = raysOfRun(s);
  Timing best;
  double best_one_thread_s = 0;
  for (int i = 0; i < request.repeat; ++i) {
    const Timing t = measure(s, rays, threads);
    if (i == 0 || t.loop_s < best.loop_s) best = t;
    if (i == 0 || t.one_thread_loop_s < best_one_thread_s) best_one_thread_s = t.one_thread_loop_s;
  }
  best.one_thread_loop_s = best_one_thread_s;
  const double bare_s = best.steps_s + best.rays_s;
  std::printf("scenario                 %s (%s, %.2f m/s, %.0f m)\n", s.name.c_str(),
              scenario::name(s.field.target).c_str(), s.tractor.speed_m_s, s.tractor.run_length_m);
  std::printf("simulated time           %.2f s in %lld physics steps, %lld laser rays\n",
              best.sim_time_s, static_cast<long long>(best.steps),
              static_cast<long long>(best.rays));
  std::printf("world set-up             %.3f s (terrain, plants, BVHs, settling)\n", best.setup_s);
  std::printf("threads                  %d%s\n", threads,
              threads > 1 ? " (the laser's rays cast on the second)" : "");
  std::printf("malloc tunables          %s\n", mallocTunablesInEffect().c_str());
  std::printf("run (step loop)          %.3f s wall, real-time factor %.1f\n", best.loop_s,
              best.sim_time_s / best.loop_s);
  if (threads > 1) {
    std::printf("  on one thread          %.3f s wall, real-time factor %.1f\n",
                best.one_thread_loop_s, best.sim_time_s / best.one_thread_loop_s);
  }
  std::printf("bare Bullet: steps       %.3f s, %.2f us per step\n", best.steps_s,
              1e6 * best.steps_s / best.steps);
  std::printf("bare Bullet: rays        %.3f s, %.2f us per ray (the run's rays cast again)\n",
              best.rays_s, 1e6 * best.rays_s / best.rays);
  std::printf("run / bare Bullet work   %.2f", best.loop_s / bare_s);
  if (threads > 1) std::printf(" (on one thread %.2f)", best.one_thread_loop_s / bare_s);
  std::printf("\n");
  std::printf("  rays from one pose     %.3f s, %.2f us per ray; run / bare with these %.2f\n",
              best.pose_rays_s, 1e6 * best.pose_rays_s / best.rays,
              best.loop_s / (best.steps_s + best.pose_rays_s));
  // The same Bullet calls timed where the run makes them: what the loop
  // adds around Bullet (the controller, the scanner, the stage, records),
  // with the caches as the run leaves them.
  const double in_loop_s = best.in_loop.steps_s + best.in_loop.rays_s;
  std::printf("Bullet inside the run    %.3f s (steps %.3f s, rays %.3f s; on one thread)\n",
              in_loop_s, best.in_loop.steps_s, best.in_loop.rays_s);
  std::printf("run on one thread / Bullet in the run  %.2f\n", best.one_thread_loop_s / in_loop_s);
  if (request.render) benchRendering(s);
  return 0;
}

}  // namespace rowsim::app

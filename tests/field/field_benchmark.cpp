// Time to generate the field at the start of a simulation run: the terrain
// of a 26 m x 2.4 m plot at 5 mm with the line-marker groove, and three
// soybean rows of 25 m. Run by hand (Release): ./field_benchmark

#include <benchmark/benchmark.h>

#include "sim/field/plant_field.hpp"
#include "sim/field/terrain.hpp"

namespace rowsim::field {
namespace {

TargetLine seederLine() {
  TargetLine line;
  line.meander_amplitude_m = 0.03;
  line.meander_wavelength_m = 12.0;
  return line;
}

void BM_GenerateTerrain(benchmark::State& state) {
  TerrainSpec spec;
  spec.x_min_m = -1.0;
  spec.x_max_m = 25.0;
  spec.y_min_m = -1.2;
  spec.y_max_m = 1.2;
  spec.groove = true;
  spec.line = seederLine();
  std::uint64_t seed = 0;
  for (auto _ : state) benchmark::DoNotOptimize(generateTerrain(spec, ++seed));
}
BENCHMARK(BM_GenerateTerrain)->Unit(benchmark::kMillisecond);

void BM_GeneratePlants(benchmark::State& state) {
  PlantFieldSpec spec;
  spec.line = seederLine();
  spec.x_begin_m = 0.0;
  spec.x_end_m = 25.0;
  spec.weeds_per_m2 = 2.0;
  spec.leaflet_mesh = std::filesystem::path(ROWSIM_MODELS_DIR) / "plants/soybean_leaflet.obj";
  const auto ground_z_m = [](double x_m, double y_m) { return 0.001 * x_m + 0.002 * y_m; };
  std::uint64_t seed = 0;
  std::size_t triangles = 0;
  for (auto _ : state) {
    const std::vector<Plant> plants = generatePlants(spec, ground_z_m, ++seed);
    triangles = 0;
    for (const Plant& plant : plants) triangles += plant.mesh_W.triangles.size();
    state.counters["plants"] = static_cast<double>(plants.size());
  }
  state.counters["triangles"] = static_cast<double>(triangles);
}
BENCHMARK(BM_GeneratePlants)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rowsim::field

BENCHMARK_MAIN();

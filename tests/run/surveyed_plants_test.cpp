// Crop plants surveyed in a real field (field.plants_csv) replace the
// generated rows: every plant the field stage builds stands exactly where
// the survey put it, and in closed loop the implement follows the row they
// make. tests/data/surveyed_plants.csv: 843 plants in three rows over 30 m
// with measured heights and canopy widths (a run on a shorter field leaves
// out those beyond its end).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sim/input/csv_table.hpp"
#include "sim/run/field_scene.hpp"
#include "sim/run/records.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario.hpp"
#include "tests/run/short_run.hpp"

namespace rowsim::run {
namespace {

const std::string kPlants = std::string(ROWSIM_SOURCE_DIR) + "/tests/data/surveyed_plants.csv";

TEST(SurveyedPlants, EveryPlantStandsWhereTheSurveyPutIt) {
  const scenario::Scenario s =
      test::shippedScenario("scenarios/field/soybean_0.5.yaml", {"field.plants_csv=" + kPlants});
  const Simulation sim(s);
  const NamedColumns survey =
      readNamedColumns(kPlants, "surveyed plants", scenario::kSurveyedPlantColumns,
                       scenario::kSurveyedPlantOptionalColumns);
  const FieldScene* scene = sim.stage().fieldScene();
  ASSERT_NE(scene, nullptr);
  std::size_t built = 0;
  for (const field::FieldTile& tile : scene->tiles) {
    std::size_t surveyed_here = 0;
    for (std::size_t i = 0; i < survey.rows(); ++i) {
      const double x_m = survey.columns.at("x_m")[i];
      surveyed_here += x_m >= tile.x_begin_m && x_m < tile.x_end_m ? 1 : 0;
    }
    EXPECT_EQ(tile.plants.size(), surveyed_here) << "tile " << tile.index;  // no weeds here
    for (const field::Plant& plant : tile.plants) {
      bool found = false;
      for (std::size_t i = 0; i < survey.rows() && !found; ++i) {
        found = plant.base_W.x() == survey.columns.at("x_m")[i] &&
                plant.base_W.y() == survey.columns.at("y_m")[i];
      }
      EXPECT_TRUE(found) << "a plant at (" << plant.base_W.x() << ", " << plant.base_W.y()
                         << ") is not in the survey";
      ++built;
    }
  }
  // The live tiles at the start hold the first 6 m of three rows (about 28
  // plants a metre).
  EXPECT_GT(built, 120u);
}

TEST(SurveyedPlants, TheImplementFollowsTheSurveyedRow) {
  const scenario::Scenario s = test::shippedScenario(
      "scenarios/field/soybean_0.5.yaml",
      {"field.plants_csv=" + kPlants, "tractor.run_length_m=10", "field.length_m=20"});
  Simulation sim(s);
  test::runToEnd(sim);
  const std::vector<StationRow>& stations = *sim.stage().stations();
  double tractor = 0, implement = 0;
  for (const StationRow& row : stations) {
    tractor += row.tractor_offset_m * row.tractor_offset_m;
    implement += row.implement_offset_m * row.implement_offset_m;
  }
  // The driver weaves about 60 mm RMS; the implement stays on the row to a
  // fraction of that (generated rows: 6-10 mm RMS at 0.5 m/s).
  EXPECT_LT(std::sqrt(implement), 0.5 * std::sqrt(tractor));
  const auto found = std::count_if(sim.faces().begin(), sim.faces().end(),
                                   [](const FaceRow& face) { return face.in_run && face.found; });
  EXPECT_GT(found, 40);  // about 43 % of some 120 faces in the run
}

}  // namespace
}  // namespace rowsim::run

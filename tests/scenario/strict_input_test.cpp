// Strict input through the real command line: every way a scenario, sweep,
// model or track can be wrong is exit 2 before anything runs, with a message
// naming the file, the line where known, the key and what is expected, and
// no output folder. A sweep records exactly what its cases run.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_helpers.hpp"

namespace rowsim::test {
namespace {

const std::string kBad = std::string(SCENARIO_TEST_DIR) + "/bad";
const std::string kSeedRule = "seed must be an integer in [0, 18446744073709551615]";
const std::string kSectionHint = "is a section: expected a mapping of its keys";

struct StrictCase {
  const char* name;
  std::string arguments;
  std::vector<std::string> message_parts;  // all must appear in the message
};

void PrintTo(const StrictCase& input, std::ostream* os) { *os << input.name; }

class StrictInput : public ::testing::TestWithParam<StrictCase> {};

TEST_P(StrictInput, IsExitTwoWithAClearMessageAndNoFolder) {
  const auto out = freshDir(std::string("strict_") + GetParam().name);
  const CommandResult r = runRowsim(GetParam().arguments + " --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  for (const auto& part : GetParam().message_parts) {
    EXPECT_NE(r.output.find(part), std::string::npos)
        << "'" << part << "' missing from: " << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(out)) << "refused input must not leave an output folder";
}

std::string run(const std::string& bad_file) { return "run " + kBad + "/" + bad_file; }
std::string sweep(const std::string& bad_file) { return "sweep " + kBad + "/" + bad_file; }

INSTANTIATE_TEST_SUITE_P(
    Cases, StrictInput,
    ::testing::Values(
        // 1. A key given twice, in any spelling, and a second document.
        StrictCase{"duplicate_key",
                   run("duplicate_key.yaml"),
                   {"duplicate_key.yaml:5", "'tractor.speed_m_s' is given twice", "line 4"}},
        StrictCase{"two_sections",
                   run("two_sections.yaml"),
                   {"two_sections.yaml:7", "'sim' is given twice", "line 3"}},
        StrictCase{"nested_and_dotted",
                   run("nested_and_dotted.yaml"),
                   {"nested_and_dotted.yaml:4", "'sim.seed' is given twice", "line 3"}},
        StrictCase{"two_documents",
                   run("two_documents.yaml"),
                   {"two_documents.yaml:3", "a second YAML document"}},
        StrictCase{"duplicate_grid_key",
                   sweep("duplicate_grid_key_sweep.yaml"),
                   {"duplicate_grid_key_sweep.yaml:6", "'controller.deadband_mm' is given twice",
                    "in 'grid'"}},
        StrictCase{
            "duplicate_case_key",
            sweep("duplicate_case_key_sweep.yaml"),
            {"duplicate_case_key_sweep.yaml:6", "'rig.step_mm' is given twice", "in case 2"}},
        // 2. Expectation bounds are finite numbers.
        StrictCase{"nan_bound",
                   run("nan_bound.yaml"),
                   {"nan_bound.yaml:4", "expect.tractor_rms_mm.max", "finite number"}},
        StrictCase{"inf_bound",
                   run("inf_bound.yaml"),
                   {"inf_bound.yaml:4", "expect.tractor_rms_mm.min", "finite number"}},
        // 3. One seed rule in files and in --set.
        StrictCase{"negative_seed",
                   run("negative_seed.yaml"),
                   {"negative_seed.yaml:4", "sim.seed", "'-1'", kSeedRule}},
        StrictCase{"huge_seed",
                   run("huge_seed.yaml"),
                   {"huge_seed.yaml:4", "sim.seed", "99999999999999999999", kSeedRule}},
        StrictCase{"set_negative_seed", "run --set sim.seed=-1", {"--set", "sim.seed", kSeedRule}},
        StrictCase{"set_huge_seed",
                   "run --set sim.seed=99999999999999999999",
                   {"--set", "sim.seed", kSeedRule}},
        StrictCase{"set_exponent_seed", "run --set sim.seed=1e3", {"sim.seed", kSeedRule}},
        StrictCase{"seed_option_negative", "run --seed -1", {"--seed", kSeedRule}},
        StrictCase{"seed_option_huge", "run --seed 99999999999999999999", {"--seed", kSeedRule}},
        // 4. Text is UTF-8 without NUL; a name is a plain file name.
        StrictCase{"nul_description",
                   run("nul_description.yaml"),
                   {"nul_description.yaml:3", "description", "NUL"}},
        StrictCase{"invalid_utf8_name",
                   run("invalid_utf8_name.yaml"),
                   {"invalid_utf8_name.yaml:2", "key 'name'", "not valid UTF-8"}},
        StrictCase{"path_name",
                   run("path_name.yaml"),
                   {"path_name.yaml:2", "key 'name'", "'/'", "letters, digits"}},
        StrictCase{"set_path_name", "run --set name=a/b", {"--set", "key 'name'", "'/'"}},
        StrictCase{"set_dot_dot_name", "run --set name=..", {"key 'name'", "'..'"}},
        // 5. Only a regular file of bounded size is read.
        StrictCase{"directory", "run " + kBad, {kBad, "is a directory"}},
        StrictCase{"dev_zero", "run /dev/zero", {"/dev/zero", "character device"}},
        StrictCase{"dev_urandom", "run /dev/urandom", {"/dev/urandom", "character device"}},
        StrictCase{"sweep_dev_zero", "sweep /dev/zero", {"/dev/zero", "character device"}},
        StrictCase{"track_dev_zero",
                   "run --set driver.mode=replay --set driver.track_csv=/dev/zero",
                   {"/dev/zero", "character device", "CSV"}},
        // 6. Messages say the real problem.
        StrictCase{"section_number",
                   run("section_number.yaml"),
                   {"section_number.yaml:3", "'sim' " + kSectionHint, "sim: {seed: 1}"}},
        StrictCase{"section_list",
                   run("section_list.yaml"),
                   {"section_list.yaml:3", "'tractor' " + kSectionHint}},
        StrictCase{"section_empty",
                   run("section_empty.yaml"),
                   {"section_empty.yaml:3", "'sim' " + kSectionHint}},
        StrictCase{"no_value",
                   run("no_value.yaml"),
                   {"no_value.yaml:3", "tractor.speed_m_s", "no value given", "expected a number"}},
        StrictCase{"field_too_long",
                   "run --set field.length_m=6000",
                   {"field.length_m", "expected a number in [5, 5000] m"}},
        // 7. Too many sweep cases need --max-cases.
        StrictCase{"too_many_cases",
                   sweep("too_many_cases_sweep.yaml"),
                   {"too_many_cases_sweep.yaml", "1089 cases", "--max-cases 1089"}},
        StrictCase{"max_cases_option",
                   sweep("two_cases_sweep.yaml") + " --max-cases 1",
                   {"two_cases_sweep.yaml", "2 cases", "limit of 1"}},
        // 8. A corrupt mesh fails the model's load, headless.
        StrictCase{"corrupt_tractor_mesh",
                   "run --set tractor.urdf=" + kBad + "/corrupt_mesh.urdf",
                   {"corrupt_mesh.urdf", "link 'chassis'", "corrupt_mesh.obj", "does not load"}},
        StrictCase{"corrupt_implement_mesh",
                   "run --set implement.urdf=" + kBad + "/corrupt_mesh.urdf",
                   {"corrupt_mesh.urdf", "link 'chassis'", "corrupt_mesh.obj"}},
        // 9. A replayed track must stay on the field and cover the run.
        StrictCase{
            "track_off_field",
            "run --set driver.mode=replay --set driver.track_csv=" + kBad + "/off_field_track.csv",
            {"off_field_track.csv", "driver.track_csv", "off the field", "field.width_m"}},
        StrictCase{
            "track_too_short",
            "run --set driver.mode=replay --set driver.track_csv=" + kBad + "/short_track.csv",
            {"short_track.csv", "driver.track_csv", "tractor.run_length_m", "cover"}},
        // 10. A surveyed target line must cover the field and keep the wheels on it.
        StrictCase{"line_too_short",
                   "run --set field.line_csv=" + kBad + "/short_line.csv",
                   {"short_line.csv", "field.line_csv", "field.length_m", "cover"}},
        StrictCase{"line_off_field",
                   "run --set field.line_csv=" + kBad + "/off_field_line.csv",
                   {"off_field_line.csv", "field.line_csv", "off the field", "field.width_m"}},
        // Checked between its points: two points 1 cm apart swung the tractor
        // 8.5 m off a 2.4 m field; x_m of +-1e308 made the spline not finite.
        StrictCase{
            "line_near_duplicate_points",
            "run --set field.line_csv=" + kBad + "/near_duplicate_line.csv",
            {"near_duplicate_line.csv", "field.line_csv", "surveyed points", "slope", "too close"}},
        StrictCase{"line_huge_x",
                   "run --set field.line_csv=" + kBad + "/huge_line.csv",
                   {"huge_line.csv", "field.line_csv", "not finite"}},
        StrictCase{"line_sharper_than_a_tractor_turns",
                   "run --set field.line_csv=" + kBad + "/sharp_line.csv",
                   {"sharp_line.csv", "field.line_csv", "surveyed points", "slope"}},
        StrictCase{"line_missing",
                   "run --set field.line_csv=" + kBad + "/no_such_line.csv",
                   {"no_such_line.csv"}},
        StrictCase{"line_with_meander",
                   "run --set field.meander_amplitude_mm=50 --set field.line_csv=" +
                       std::string(ROWSIM_SOURCE_DIR) + "/tests/data/surveyed_line.csv",
                   {"surveyed_line.csv", "field.line_csv", "field.meander_amplitude_mm"}},
        // 11. Surveyed plants: known columns, on the field, of a plant's size.
        StrictCase{"plants_unknown_column",
                   "run --set field.plants_csv=" + kBad + "/stage_plants.csv",
                   {"stage_plants.csv:1", "unknown column 'stage'", "x_m, y_m"}},
        StrictCase{"plants_off_width",
                   "run --set field.plants_csv=" + kBad + "/wide_plants.csv",
                   {"wide_plants.csv:3", "field.plants_csv", "field.width_m"}},
        StrictCase{"plants_too_tall",
                   "run --set field.plants_csv=" + kBad + "/tall_plants.csv",
                   {"tall_plants.csv:3", "height_mm", "(0, 1000] mm"}},
        StrictCase{"plants_stage_unknown",
                   run("reproductive_stage.yaml"),
                   {"reproductive_stage.yaml:4", "field.plant_stage", "'R1'", "'VE' 'VC' 'V1'"}},
        StrictCase{"plants_half_a_leaf",
                   "run --set field.plants_csv=" + kBad + "/half_leaf_plants.csv",
                   {"half_leaf_plants.csv:3", "trifoliates", "whole number in [0, 5]"}},
        StrictCase{"plants_none_on_field",
                   "run --set field.plants_csv=" + kBad + "/far_plants.csv",
                   {"far_plants.csv", "no plant lies on the field", "field.length_m"}},
        StrictCase{
            "plants_on_groove",
            "run --set field.target=groove --set field.plants_csv=" + kBad + "/far_plants.csv",
            {"far_plants.csv", "field.target 'row'"}},
        // 12. Link roles name links the URDF has, of the right kind.
        StrictCase{"roles_unknown_wheel",
                   "run --set \"tractor.wheel_links=a, b, c, d\"",
                   {"kubota_zl1_33.urdf", "no link 'a'", "tractor.chassis_link, wheel_links"}},
        StrictCase{"roles_three_wheels",
                   "run --set \"tractor.wheel_links=a, b, c\"",
                   {"tractor.wheel_links", "four distinct link names"}},
        StrictCase{"roles_massless_chassis",
                   "run --set tractor.chassis_link=hitch",
                   {"kubota_zl1_33.urdf", "link 'hitch'", "tractor.chassis_link", "<inertial>"}},
        StrictCase{"roles_fixed_wheel",
                   "run --set \"tractor.wheel_links=wheel_front_left, wheel_front_right, "
                   "wheel_rear_left, hitch\"",
                   {"kubota_zl1_33.urdf", "joint 'hitch_joint'", "continuous or revolute"}},
        StrictCase{"roles_bad_hitch_point",
                   "run --set tractor.hitch_xyz_m=1,2",
                   {"tractor.hitch_xyz_m", "three numbers"}},
        StrictCase{"roles_unknown_steered_wheel",
                   "run --set tractor.steered_wheels=front_wheel",
                   {"tractor.steered_wheels", "'front_wheel'", "tractor.wheel_links"}},
        // 13. Tune files: known keys, ranges within the keys', metrics the
        // runs report, a budget that reaches every integer combination.
        StrictCase{"tune_unknown_key",
                   "tune " + kBad + "/tune_unknown_key.yaml",
                   {"tune_unknown_key.yaml:7", "unknown key 'iterations'", "budget"}},
        StrictCase{"tune_out_of_range",
                   "tune " + kBad + "/tune_out_of_range.yaml",
                   {"tune_out_of_range.yaml:4", "parameters.controller.deadband_mm",
                    "within the key's own, 0 to 100 mm"}},
        StrictCase{"tune_rig_metric",
                   "tune " + kBad + "/tune_rig_metric.yaml",
                   {"tune_rig_metric.yaml", "metric 'gain_db'", "soybean_1.5.yaml"}},
        StrictCase{"tune_small_budget",
                   "tune " + kBad + "/tune_small_budget.yaml",
                   {"tune_small_budget.yaml", "budget: 10 runs", "7 combinations"}},
        // 14. A measured terrain: a raster, placed over the whole field.
        StrictCase{"terrain_missing",
                   "run --set field.terrain=" + kBad + "/no_such_dem.tif",
                   {"no_such_dem.tif", "field.terrain", "no such file"}},
        StrictCase{"terrain_not_a_raster",
                   "run --set field.terrain=" + std::string(ROWSIM_SOURCE_DIR) +
                       "/tests/data/surveyed_line.csv",
                   {"surveyed_line.csv", "field.terrain", "cannot be read as a raster"}},
        StrictCase{"terrain_elsewhere",
                   "run --set field.terrain=" + std::string(ROWSIM_SOURCE_DIR) +
                       "/tests/data/surveyed_terrain.tif",
                   {"surveyed_terrain.tif", "does not overlap the run", "field.terrain_origin_x_m",
                    "the raster covers easting 612335.6 to 612375.6"}},
        // 15. The field's swells: a class, and not over a terrain that holds its own.
        StrictCase{"unevenness_unknown_class",
                   "run --set field.unevenness=F",
                   {"field.unevenness", "'none' 'A' 'B' 'C' 'D' 'E'"}},
        StrictCase{"unevenness_over_a_terrain",
                   "run --set field.unevenness=C --set field.terrain=" +
                       std::string(ROWSIM_SOURCE_DIR) + "/tests/data/surveyed_terrain.tif",
                   {"field.unevenness", "a measured field.terrain already holds"}}),
    [](const ::testing::TestParamInfo<StrictCase>& info) { return std::string(info.param.name); });

// Cases that need a file made at run time.
class StrictInputFile : public ::testing::Test {
 protected:
  // A folder per test: ctest runs them in parallel.
  void SetUp() override {
    name_ = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = freshDir("strict_files_" + name_);
    std::filesystem::create_directories(dir_);
  }
  void expectRefused(const std::string& arguments, const std::vector<std::string>& parts) {
    const auto out = freshDir("strict_file_out_" + name_);
    const CommandResult r = runRowsim(arguments + " --quiet --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    for (const auto& part : parts) {
      EXPECT_NE(r.output.find(part), std::string::npos)
          << "'" << part << "' missing from: " << r.output;
    }
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  std::string name_;
  std::filesystem::path dir_;
};

TEST_F(StrictInputFile, AFifoIsRefusedAtOnce) {
  const auto fifo = dir_ / "scenario.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  expectRefused("run " + fifo.string(), {fifo.string(), "FIFO"});
}

TEST_F(StrictInputFile, AFileAbove16MiBIsRefused) {
  const auto big = dir_ / "big.yaml";
  { std::ofstream(big) << "name: big\n"; }
  std::filesystem::resize_file(big, (16u << 20) + 1);  // sparse: no 16 MiB written
  expectRefused("run " + big.string(), {big.string(), "larger than 16 MiB"});
}

TEST_F(StrictInputFile, AStemThatCannotNameTheScenarioAsksForANameKey) {
  const auto file = dir_ / "my run.yaml";
  { std::ofstream(file) << "tractor.run_length_m: 4\n"; }
  expectRefused("run '" + file.string() + "'", {"my run.yaml", "a space", "add a `name:` key"});
}

// Splits RFC 4180 CSV text into rows of fields.
std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        rows.back().back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        rows.back().back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rows.back().emplace_back();
    } else if (c == '\n') {
      rows.emplace_back(1);
    } else {
      rows.back().back() += c;
    }
  }
  if (rows.back().size() == 1 && rows.back().front().empty()) rows.pop_back();
  return rows;
}

// --seed wins over sim.seed wherever it was given, as its help says.
TEST(StrictSeed, TheSeedOptionOverridesSimSeed) {
  const auto by_key = freshDir("strict_seed_key");
  const auto by_option = freshDir("strict_seed_option");
  ASSERT_EQ(runRowsim("run --set tractor.run_length_m=4 --quiet --no-report --set sim.seed=5 "
                      "--seed 6 --out " +
                      by_option.string())
                .exit_code,
            0);
  ASSERT_EQ(runRowsim("run --set tractor.run_length_m=4 --quiet --no-report --seed 6 --out " +
                      by_key.string())
                .exit_code,
            0);
  EXPECT_EQ(readJson(by_option / "summary.json")["seed"], 6);
  EXPECT_EQ(readFile(by_option / "trace.csv"), readFile(by_key / "trace.csv"));
}

TEST(StrictSweep, RecordsExactlyWhatItsCasesRun) {
  const auto dir = freshDir("strict_sweep_values");
  std::filesystem::create_directories(dir);
  const std::vector<std::string> descriptions = {"a,b", "c=d # e", "say \"hi\""};
  {
    std::ofstream file(dir / "text_values.yaml");
    file << "name: text_values\n"
         << "base: " << ROWSIM_SOURCE_DIR << "/scenarios/indoor/step_base.yaml\n"
         << "set: {rig.duration_s: 2}\n"
         << "grid:\n  description: ['a,b', 'c=d # e', 'say \"hi\"']\n";
  }
  const auto out = dir / "out";
  const CommandResult r = runRowsim("sweep " + (dir / "text_values.yaml").string() +
                                    " -j 2 --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = parseCsv(readFile(out / "sweep.csv"));
  ASSERT_EQ(rows.size(), descriptions.size() + 1);
  ASSERT_GE(rows[0].size(), 3u);
  EXPECT_EQ(rows[0][2], "description");
  const nlohmann::json sweep_json = readJson(out / "sweep.json");
  for (std::size_t i = 0; i < descriptions.size(); ++i) {
    EXPECT_EQ(rows[i + 1].size(), rows[0].size()) << "row " << i + 1 << " has shifted columns";
    EXPECT_EQ(rows[i + 1][2], descriptions[i]);
    EXPECT_EQ(sweep_json["cases"][i]["parameters"]["description"], descriptions[i]);
    const auto folder = out / sweep_json["cases"][i]["folder"].get<std::string>();
    EXPECT_EQ(readJson(folder / "summary.json")["scenario"]["description"], descriptions[i])
        << "the case must run the value the sweep records";
  }
}

}  // namespace
}  // namespace rowsim::test

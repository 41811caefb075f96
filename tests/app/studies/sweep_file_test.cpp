// Tests of sim/app/studies/sweep.cpp: a sweep file's keys may each be given once,
// its values are read as their keys' types and kept exactly as written (what
// the cases run), its name is a plain file name, and more cases than the
// limit need --max-cases. Every shipped scenario and sweep loads.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "sim/app/studies/sweep.hpp"
#include "sim/app/studies/tune_spec.hpp"
#include "sim/app/studies/validation_references.hpp"
#include "sim/core/input_error.hpp"
#include "sim/scenario/load.hpp"
#include "tests/support/temp_folder_test.hpp"

namespace rowsim::app {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

class SweepFile : public test::TempFolderTest {
 protected:
  void SetUp() override {
    TempFolderTest::SetUp();
    write("base.yaml", "name: base\nsim.type: rig\nrig.duration_s: 2\n");
  }
  // The message of the InputError that loading `text` throws ("" if none).
  std::string loadError(const std::string& text, const std::string& name = "sweep.yaml",
                        std::size_t max_cases = kDefaultMaxSweepCases) const {
    try {
      loadSweep(write(name, text), max_cases);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(SweepFile, AKeyGivenTwiceIsAnError) {
  EXPECT_THAT(loadError("name: a\nbase: base.yaml\nname: b\n"),
              AllOf(HasSubstr("sweep.yaml:3"), HasSubstr("'name' is given twice at the top level"),
                    HasSubstr("first at line 1")));
  EXPECT_THAT(loadError("base: base.yaml\nset: {rig.step_mm: 60, rig.step_mm: 80}\n"),
              AllOf(HasSubstr("sweep.yaml:2"), HasSubstr("'rig.step_mm' is given twice in 'set'")));
  EXPECT_THAT(loadError("base: base.yaml\ngrid:\n  rig.step_mm: [60]\n  rig.step_mm: [80]\n"),
              AllOf(HasSubstr("sweep.yaml:4"), HasSubstr("'rig.step_mm' is given twice in 'grid'"),
                    HasSubstr("first at line 3")));
  EXPECT_THAT(
      loadError("base: base.yaml\ncases:\n  - {rig.step_mm: 60}\n  - {rig.step_mm: 60, "
                "rig.step_mm: 80}\n"),
      AllOf(HasSubstr("sweep.yaml:4"), HasSubstr("'rig.step_mm' is given twice in case 2")));
  EXPECT_THAT(loadError("base: base.yaml\n---\ngrid: {rig.step_mm: [60]}\n"),
              AllOf(HasSubstr("sweep.yaml:2"), HasSubstr("a second YAML document")));
}

TEST_F(SweepFile, AKeyInSetAndGridOrInGridAndACaseIsAnError) {
  EXPECT_THAT(
      loadError("base: base.yaml\nset: {rig.step_mm: 60}\ngrid: {rig.step_mm: [80, 100]}\n"),
      AllOf(HasSubstr("sweep.yaml:3"), HasSubstr("'rig.step_mm' is in both 'set' and 'grid'")));
  EXPECT_THAT(
      loadError("base: base.yaml\ngrid: {rig.step_mm: [80, 100]}\ncases:\n  - {rig.step_mm: 60}\n"),
      AllOf(HasSubstr("sweep.yaml:4"), HasSubstr("'rig.step_mm' is in both 'grid' and case 1")));
  // A case may replace what `set` gives every case.
  const SweepSpec spec = loadSweep(
      write("exception.yaml",
            "base: base.yaml\nset: {rig.step_mm: 60}\ncases:\n  - {}\n  - {rig.step_mm: 80}\n"));
  ASSERT_EQ(spec.cases.size(), 2u);
  EXPECT_EQ(spec.cases[1].sets.back(),
            std::make_pair(std::string("rig.step_mm"), std::string("80")));
}

TEST_F(SweepFile, ValuesAreKeptExactlyAsWritten) {
  const SweepSpec spec = loadSweep(write("text.yaml",
                                         "base: base.yaml\ngrid:\n  description: ['a,b', 'c=d # "
                                         "e', \"say \\\"hi\\\"\"]\n  rig.step_mm: [60.0]\n"));
  ASSERT_EQ(spec.cases.size(), 3u);
  const std::vector<std::string> written = {"a,b", "c=d # e", "say \"hi\""};
  for (std::size_t i = 0; i < written.size(); ++i) {
    const SweepCase& c = spec.cases[i];
    ASSERT_EQ(c.sets.size(), 2u);
    EXPECT_EQ(c.sets[0], std::make_pair(std::string("description"), written[i]));
    EXPECT_EQ(c.sets[1], std::make_pair(std::string("rig.step_mm"), std::string("60.0")));
    EXPECT_EQ(c.label, "description=" + written[i] + ",step_mm=60.0");
    // What the case runs through `rowsim run --set` is that text.
    scenario::Scenario s;
    scenario::applyOverride(s, c.sets[0].first + "=" + c.sets[0].second, "--set");
    EXPECT_EQ(s.description, written[i]);
  }
  EXPECT_EQ(spec.swept_keys, (std::vector<std::string>{"description", "rig.step_mm"}));
}

TEST_F(SweepFile, ValuesAreCheckedAsTheirKeysTypesAtTheirLines) {
  EXPECT_THAT(loadError("base: base.yaml\ngrid:\n  rig.step_mm: [60, fast]\n"),
              AllOf(HasSubstr("sweep.yaml:3"), HasSubstr("rig.step_mm"),
                    HasSubstr("'fast' is not a number")));
  EXPECT_THAT(loadError("base: base.yaml\ngrid:\n  sim.seed: [1, -1]\n"),
              AllOf(HasSubstr("sweep.yaml:3"), HasSubstr("sim.seed"),
                    HasSubstr("seed must be an integer in [0, 18446744073709551615]")));
  EXPECT_THAT(loadError("base: base.yaml\ncases:\n  - {description: \"a\\0b\"}\n"),
              AllOf(HasSubstr("sweep.yaml:3"), HasSubstr("NUL")));
  EXPECT_THAT(loadError("base: base.yaml\ngrid:\n  rig.step_mm: [[60]]\n"),
              AllOf(HasSubstr("sweep.yaml:3"), HasSubstr("needs one value, not a list")));
  EXPECT_THAT(loadError("base: base.yaml\nset: {rig.step_mm: }\n"),
              AllOf(HasSubstr("sweep.yaml:2"), HasSubstr("no value given")));
}

TEST_F(SweepFile, MoreCasesThanTheLimitNeedMaxCases) {
  const std::string six =
      "base: base.yaml\ngrid:\n  rig.step_mm: [10, 20, 30]\n"
      "  controller.deadband_mm: [5, 10]\n";
  EXPECT_THAT(loadError(six, "six.yaml", 5),
              AllOf(HasSubstr("six.yaml"), HasSubstr("the sweep has 6 cases"),
                    HasSubstr("more than the limit of 5"), HasSubstr("--max-cases 6")));
  EXPECT_EQ(loadSweep(write("six.yaml", six), 6).cases.size(), 6u);
  EXPECT_THAT(loadError("base: base.yaml\ngrid:\n"
                        "  rig.step_mm: [10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110]\n"
                        "  controller.deadband_mm: [0, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50]\n"
                        "  controller.moving_average: [1, 2, 3, 4, 5, 6, 7, 8, 9]\n"
                        "cases: [{}]\n"),
              AllOf(HasSubstr("1089 cases"), HasSubstr("limit of 1000")));
}

TEST_F(SweepFile, ANameMustBeAPlainFileName) {
  EXPECT_THAT(loadError("name: ../elsewhere\nbase: base.yaml\n"),
              AllOf(HasSubstr("sweep.yaml:1"), HasSubstr("key 'name'"),
                    HasSubstr("cannot name the sweep"), HasSubstr("'/'")));
  EXPECT_THAT(
      loadError("base: base.yaml\n", "my sweep.yaml"),
      AllOf(HasSubstr("my sweep.yaml"), HasSubstr("'my sweep'"), HasSubstr("add a `name:` key")));
  EXPECT_THAT(loadError("name: s\ndescription: \"a\\0b\"\nbase: base.yaml\n"),
              AllOf(HasSubstr("sweep.yaml:2"), HasSubstr("key 'description'"), HasSubstr("NUL")));
  EXPECT_THAT(loadError("name: [a]\nbase: base.yaml\n"),
              AllOf(HasSubstr("sweep.yaml:1"), HasSubstr("key 'name' needs one text value")));
  EXPECT_EQ(loadSweep(write("my sweep.yaml", "name: my_sweep\nbase: base.yaml\n")).name,
            "my_sweep");
}

TEST_F(SweepFile, ACaseTheBaseCannotTakeNamesTheCase) {
  EXPECT_THAT(loadError("base: base.yaml\ngrid:\n  sensor.range_min_mm: [300, 800]\n"),
              AllOf(HasSubstr("sweep.yaml: case 2 (range_min_mm=800)"),
                    HasSubstr("sensor.range_min_mm must be below sensor.range_max_mm")));
}

// Every scenario, sweep, tune and reference file the repository ships loads as before.
TEST(ShippedFiles, EveryScenarioAndSweepLoads) {
  int files = 0;
  for (const char* folder : {"scenarios", "tests/scenario"}) {
    for (const auto& entry :
         fs::recursive_directory_iterator(fs::path(ROWSIM_SOURCE_DIR) / folder)) {
      const fs::path& file = entry.path();
      if (file.extension() != ".yaml" || file.parent_path().filename() == "bad") continue;
      ++files;
      if (file == thesisReferencesFile()) {
        EXPECT_NO_THROW(loadReferences(file)) << file;  // validate's references, not a scenario
      } else if (YAML::LoadFile(file.string())["parameters"]) {
        EXPECT_NO_THROW(loadTune(file)) << file;
      } else if (YAML::LoadFile(file.string())["base"]) {
        // The convergence study's sweeps are large on purpose (run_study.sh
        // passes --max-cases); the others stay within the default limit.
        const bool study = file.parent_path().parent_path().filename() == "studies";
        EXPECT_NO_THROW(loadSweep(file, study ? 3000 : kDefaultMaxSweepCases)) << file;
      } else {
        EXPECT_NO_THROW(scenario::loadScenario(file)) << file;
      }
    }
  }
  EXPECT_GE(files, 16);
}

}  // namespace
}  // namespace rowsim::app

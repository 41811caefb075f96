// Tests of sim/scenario (load.cpp, schema.cpp): the built-in default, strict
// loading of YAML files with errors that name the file, the line and the
// key, nested and dotted keys, --set overrides, and the JSON and Markdown
// written from the key table.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sim/core/input_error.hpp"
#include "sim/input/csv_table.hpp"
#include "sim/input/input_file.hpp"
#include "sim/input/seed_text.hpp"
#include "sim/metrics/metric_table.hpp"
#include "sim/scenario/load.hpp"
#include "sim/scenario/schema.hpp"
#include "tests/support/temp_folder_test.hpp"

namespace rowsim::scenario {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

// Numbers that go through YAML text and back: exact for these values.
constexpr double kExact = 0.0;
const std::string kSeedRule = "seed must be an integer in [0, 18446744073709551615]";

// A folder of its own per test, removed afterwards.
class ScenarioFile : public test::TempFolderTest {
 protected:
  // The message of the InputError that loading `text` throws ("" if none).
  std::string loadError(const std::string& text, const std::string& name = "case.yaml") const {
    try {
      loadScenario(write(name, text));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST(Scenario, BuiltInDefaultValidates) {
  const Scenario s = defaultScenario();
  EXPECT_NO_THROW(validateScenario(s));
  EXPECT_EQ(name(s.field.target), "row");
  EXPECT_EQ(s.tractor.speed_m_s, 1.0);
  // Row target: the sensor 300 mm left of the frame centre (thesis).
  EXPECT_DOUBLE_EQ(s.sensorLateralOffset_m(), 0.3);
  EXPECT_NO_THROW(validateScenario(Scenario{}));
}

TEST_F(ScenarioFile, LoadsAValidFile) {
  const fs::path file = write("groove_15.yaml",
                              "description: line marker at 1.5 m/s\n"
                              "field:\n"
                              "  target: groove\n"
                              "  row_count: 5\n"
                              "tractor:\n"
                              "  speed_m_s: 1.5\n"
                              "sensor:\n"
                              "  lateral_offset_mm: -20\n"
                              "sim.seed: 7\n"
                              "expect:\n"
                              "  implement_rms_mm: {max: 25}\n");
  const Scenario s = loadScenario(file);
  EXPECT_EQ(s.name, "groove_15");  // the file's stem unless the file names it
  EXPECT_EQ(name(s.field.target), "groove");
  EXPECT_EQ(s.field.row_count, 5);
  EXPECT_NEAR(s.tractor.speed_m_s, 1.5, kExact);
  ASSERT_TRUE(s.sensor.lateral_offset_mm.has_value());
  EXPECT_NEAR(*s.sensor.lateral_offset_mm, -20.0, kExact);
  EXPECT_EQ(s.sim.seed, 7u);
  ASSERT_EQ(s.expect.count("implement_rms_mm"), 1u);
  EXPECT_FALSE(s.expect.at("implement_rms_mm").min.has_value());
  EXPECT_NEAR(*s.expect.at("implement_rms_mm").max, 25.0, kExact);
  EXPECT_EQ(s.source, fs::absolute(file));
  EXPECT_EQ(s.base_dir, fs::absolute(file).parent_path());
  // Everything not named keeps its default.
  EXPECT_EQ(s.sensor.mirror_rpm, Scenario{}.sensor.mirror_rpm);
}

// A file read again is taken from memory only while it holds the same
// text: rewritten within the same instant, to the same length, it is read
// anew; what it names beyond itself is checked again each time.
TEST_F(ScenarioFile, AFileReadAgainIsParsedAgainOnlyWhenItsTextChanged) {
  const fs::path file = write("again.yaml", "tractor: {speed_m_s: 1.5}\n");
  EXPECT_NEAR(loadScenario(file).tractor.speed_m_s, 1.5, kExact);
  EXPECT_NEAR(loadScenario(file).tractor.speed_m_s, 1.5, kExact);
  write("again.yaml", "tractor: {speed_m_s: 2.5}\n");
  EXPECT_NEAR(loadScenario(file).tractor.speed_m_s, 2.5, kExact);
  EXPECT_THAT(loadError("tractor: {speed_m_s: 8.5}\n", "again.yaml"),
              HasSubstr("tractor.speed_m_s"));

  const fs::path line = write("line.csv", "x_m,y_m\n0,0\n10,0\n20,0\n30,0\n");
  const fs::path with_line = write("with_line.yaml", "field: {line_csv: " + line.string() + "}\n");
  EXPECT_NO_THROW(loadScenario(with_line));
  fs::remove(line);
  EXPECT_THROW(loadScenario(with_line), InputError);
}

TEST_F(ScenarioFile, NestedAndDottedKeysAreTheSame) {
  const Scenario nested = loadScenario(write("nested.yaml", "tractor: {speed_m_s: 1.5}\n"));
  const Scenario dotted = loadScenario(write("dotted.yaml", "tractor.speed_m_s: 1.5\n"));
  const Scenario block = loadScenario(write("block.yaml", "tractor:\n  speed_m_s: 1.5\n"));
  EXPECT_NEAR(nested.tractor.speed_m_s, 1.5, kExact);
  EXPECT_NEAR(dotted.tractor.speed_m_s, 1.5, kExact);
  EXPECT_NEAR(block.tractor.speed_m_s, 1.5, kExact);
  // All else equal, the three give the same scenario (the name is the stem).
  auto withoutName = [](nlohmann::json j) {
    j.erase("name");
    return j;
  };
  EXPECT_EQ(withoutName(scenarioToJson(nested)), withoutName(scenarioToJson(dotted)));
  EXPECT_EQ(withoutName(scenarioToJson(nested)), withoutName(scenarioToJson(block)));
}

TEST_F(ScenarioFile, HydraulicsThatCannotBeAreRefusedNamingTheKeys) {
  // A hysteresis loop wider than twice v_min would leave the spool open
  // with no command; static friction under the sliding friction is not
  // friction at all.
  EXPECT_THAT(loadError("hydraulics: {spool_hysteresis_v: 2.5, opening_v: 1.0}\n", "loop.yaml"),
              AllOf(HasSubstr("loop.yaml"), HasSubstr("hydraulics.spool_hysteresis_v"),
                    HasSubstr("twice opening_v")));
  EXPECT_THAT(loadError("implement: {slide_coulomb_n: 500, slide_static_n: 400}\n", "slip.yaml"),
              AllOf(HasSubstr("slip.yaml"), HasSubstr("implement.slide_static_n"),
                    HasSubstr("at least slide_coulomb_n")));
  EXPECT_THAT(loadError("hydraulics: {bulk_modulus_mpa: 5}\n", "soft.yaml"),
              AllOf(HasSubstr("soft.yaml"), HasSubstr("hydraulics.bulk_modulus_mpa")));
}

TEST_F(ScenarioFile, InvalidYamlNamesTheFileAndLine) {
  const std::string message = loadError("tractor:\n  speed_m_s: [1.5, 2\n", "broken.yaml");
  EXPECT_THAT(message, AllOf(HasSubstr("broken.yaml:"), HasSubstr("invalid YAML")));
}

TEST_F(ScenarioFile, EmptyFileIsAnError) {
  EXPECT_THAT(loadError("", "empty.yaml"), AllOf(HasSubstr("empty.yaml"), HasSubstr("empty")));
  EXPECT_THAT(loadError("  \n\n\t\n", "blank.yaml"),
              AllOf(HasSubstr("blank.yaml"), HasSubstr("empty")));
  // Only a comment: valid YAML, but no keys.
  EXPECT_THAT(loadError("# nothing here\n", "comment.yaml"),
              AllOf(HasSubstr("comment.yaml"), HasSubstr("no keys")));
  // Not a mapping at the top level.
  EXPECT_THAT(loadError("- a\n- b\n", "list.yaml"),
              AllOf(HasSubstr("list.yaml"), HasSubstr("expected")));
}

TEST_F(ScenarioFile, MissingFileIsAnError) {
  try {
    loadScenario(dir_ / "absent.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("absent.yaml"));
  }
}

TEST_F(ScenarioFile, UnknownTopLevelKeyNamesFileLineAndKey) {
  const std::string message = loadError("name: x\nbogus_key: 3\n", "top.yaml");
  EXPECT_THAT(message, AllOf(HasSubstr("top.yaml:2"), HasSubstr("'bogus_key'")));
}

TEST_F(ScenarioFile, UnknownNestedKeyNamesFileLineAndDottedKey) {
  const std::string message =
      loadError("name: x\ntractor:\n  speed_m_s: 1.0\n  top_speed: 3\n", "nested.yaml");
  EXPECT_THAT(message, AllOf(HasSubstr("nested.yaml:4"), HasSubstr("'tractor.top_speed'")));
  // An unknown section is an unknown key too.
  EXPECT_THAT(loadError("\nplough:\n  depth_mm: 3\n", "section.yaml"),
              AllOf(HasSubstr("section.yaml:2"), HasSubstr("'plough'")));
  // A dotted key one level down.
  EXPECT_THAT(loadError("sensor:\n  mirror.rpm: 3\n", "dots.yaml"),
              AllOf(HasSubstr("dots.yaml:2"), HasSubstr("'sensor.mirror.rpm'")));
}

TEST_F(ScenarioFile, WrongTypeNamesTheKeyAndWhatIsExpected) {
  const std::string message = loadError("tractor:\n  speed_m_s: abc\n", "type.yaml");
  EXPECT_THAT(message, AllOf(HasSubstr("type.yaml:2"), HasSubstr("tractor.speed_m_s"),
                             HasSubstr("'abc'"), HasSubstr("expected a number"), HasSubstr("m/s")));
  // A list where a number belongs.
  EXPECT_THAT(
      loadError("tractor.speed_m_s: [1, 2]\n", "list.yaml"),
      AllOf(HasSubstr("list.yaml:1"), HasSubstr("tractor.speed_m_s"), HasSubstr("expected")));
  // A bool key.
  EXPECT_THAT(loadError("render.enabled: maybe\n", "bool.yaml"),
              AllOf(HasSubstr("bool.yaml:1"), HasSubstr("render.enabled"),
                    HasSubstr("expected true or false")));
}

TEST_F(ScenarioFile, NonIntegerForAnIntegerKeyIsAnError) {
  const std::string message = loadError("field:\n  row_count: 2.5\n", "integer.yaml");
  EXPECT_THAT(message, AllOf(HasSubstr("integer.yaml:2"), HasSubstr("field.row_count"),
                             HasSubstr("not an integer"), HasSubstr("expected an integer")));
  EXPECT_THAT(loadError("sim.seed: 1.5\n", "seed.yaml"),
              AllOf(HasSubstr("seed.yaml:1"), HasSubstr("sim.seed"), HasSubstr(kSeedRule)));
  // A whole number written with a decimal point is an integer.
  EXPECT_EQ(loadScenario(write("whole.yaml", "field.row_count: 5.0\n")).field.row_count, 5);
}

// "60", "true" and !!str 0.1 are text in YAML: refused where a number or a
// truth value belongs, as the schema's type errors.
TEST_F(ScenarioFile, ANumberOrATruthValueWrittenAsTextIsAnError) {
  EXPECT_THAT(loadError("tractor:\n  speed_m_s: \"1.5\"\n", "quoted.yaml"),
              AllOf(HasSubstr("quoted.yaml:2"), HasSubstr("tractor.speed_m_s"),
                    HasSubstr("'1.5' is written as text"), HasSubstr("expected a number")));
  EXPECT_THAT(loadError("controller.deadband_mm: !!str 10\n", "tagged.yaml"),
              AllOf(HasSubstr("controller.deadband_mm"), HasSubstr("written as text")));
  EXPECT_THAT(
      loadError("sim.realtime: 'true'\n", "bool.yaml"),
      AllOf(HasSubstr("sim.realtime"), HasSubstr("written as text"), HasSubstr("true or false")));
  EXPECT_EQ(loadScenario(write("plain.yaml", "tractor.speed_m_s: 1.5\n")).tractor.speed_m_s, 1.5);
}

// 1.0000000000000002 was reported as "1 is out of range [0, 1]".
TEST_F(ScenarioFile, AValueJustOutOfRangeIsPrintedWithTheDigitsThatShowWhy) {
  EXPECT_THAT(loadError("field.plant_stage_spread: 1.0000000000000002\n", "edge.yaml"),
              HasSubstr("1.0000000000000002 is out of range"));
  // A subnormal value is printed too, not an exception of the printing's own.
  EXPECT_THAT(loadError("tractor.speed_m_s: 1e-310\n", "tiny.yaml"),
              HasSubstr("1e-310 is out of range"));
}

TEST_F(ScenarioFile, AUtf16FileIsRefusedAsNotUtf8) {
  const fs::path file = dir_ / "utf16.yaml";
  std::ofstream(file, std::ios::binary) << std::string("\xFF\xFEt\0r\0:\0", 8);
  try {
    loadScenario(file);
    FAIL() << "a UTF-16 scenario was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), AllOf(HasSubstr("utf16.yaml"), HasSubstr("UTF-16")));
  }
}

// A list-valued key written as a YAML list, as well as the text it reads.
TEST_F(ScenarioFile, AListValuedKeyTakesAYamlSequence) {
  const Scenario s = loadScenario(write("lists.yaml",
                                        "tractor:\n"
                                        "  hitch_xyz_m: [-0.65, 0.0, -0.10]\n"
                                        "  wheel_links: [a, b, c, d]\n"
                                        "models:\n"
                                        "  package_path: [/x, /y]\n"));
  EXPECT_EQ(s.tractor.hitch_xyz_m, "-0.65,0.0,-0.10");
  EXPECT_EQ(s.tractor.wheel_links, "a,b,c,d");
  EXPECT_EQ(s.models.package_path, "/x:/y");
  EXPECT_THAT(loadError("tractor.wheel_links: []\n", "empty.yaml"), HasSubstr("an empty list"));
  EXPECT_THAT(loadError("tractor.speed_m_s: [1, 2]\n", "one.yaml"),
              HasSubstr("a list where one value belongs"));
}

TEST_F(ScenarioFile, OutOfRangeValueNamesTheRange) {
  const std::string message = loadError("tractor:\n  speed_m_s: 10\n", "range.yaml");
  EXPECT_THAT(message,
              AllOf(HasSubstr("range.yaml:2"), HasSubstr("tractor.speed_m_s"),
                    HasSubstr("out of range"), HasSubstr("expected a number in [0.1, 3.5]")));
  EXPECT_THAT(loadError("sim.seed: -1\n", "negative.yaml"),
              AllOf(HasSubstr("negative.yaml:1"), HasSubstr("sim.seed"), HasSubstr(kSeedRule)));
  EXPECT_THAT(loadError("field.row_count: 8\n", "rows.yaml"),
              AllOf(HasSubstr("rows.yaml:1"), HasSubstr("field.row_count"),
                    HasSubstr("expected an integer in [1, 7]")));
  // Not a finite number.
  EXPECT_THAT(
      loadError("tractor.speed_m_s: .nan\n", "nan.yaml"),
      AllOf(HasSubstr("nan.yaml:1"), HasSubstr("tractor.speed_m_s"), HasSubstr("expected")));
}

TEST_F(ScenarioFile, UnknownChoiceListsTheChoices) {
  const std::string message = loadError("field:\n  target: maize\n", "choice.yaml");
  EXPECT_THAT(message, AllOf(HasSubstr("choice.yaml:2"), HasSubstr("field.target"),
                             HasSubstr("'maize'"), HasSubstr("expected one of 'groove' 'row'")));
}

TEST_F(ScenarioFile, AnUnknownPlantStageListsTheStages) {
  // R1 is a reproductive stage (flowering): beyond the plant model.
  const std::string message = loadError("field:\n  plant_stage: R1\n", "stage.yaml");
  EXPECT_THAT(message,
              AllOf(HasSubstr("stage.yaml:2"), HasSubstr("field.plant_stage"), HasSubstr("'R1'"),
                    HasSubstr("expected one of 'VE' 'VC' 'V1' 'V2' 'V3'")));
  EXPECT_THAT(loadError("field.plant_stage_spread: 1.5\n", "spread.yaml"),
              AllOf(HasSubstr("spread.yaml:1"), HasSubstr("field.plant_stage_spread"),
                    HasSubstr("[0, 1]")));
  EXPECT_EQ(loadScenario(write("v3.yaml", "field.plant_stage: V3\n")).field.plant_stage,
            field::SoybeanStage::kV3);
}

TEST_F(ScenarioFile, UnknownExpectMetricNamesTheFileAndMetric) {
  const std::string message = loadError("expect:\n  happiness: {min: 1}\n", "metric.yaml");
  EXPECT_THAT(message, AllOf(HasSubstr("metric.yaml"), HasSubstr("'happiness'"),
                             HasSubstr("tractor_rms_mm")));
  // A rig metric is unknown to a field run ...
  EXPECT_THAT(loadError("expect:\n  gain_db: {min: -3}\n", "rig_metric.yaml"),
              HasSubstr("'gain_db'"));
  // ... and known to a crank rig run.
  EXPECT_NO_THROW(loadScenario(
      write("crank.yaml", "sim.type: rig\nrig.motion: crank\nexpect:\n  gain_db: {min: -3}\n")));
  // A bound that is neither min nor max, and one that is not a number.
  EXPECT_THAT(loadError("expect:\n  tractor_rms_mm: {most: 3}\n", "bound.yaml"),
              AllOf(HasSubstr("bound.yaml:2"), HasSubstr("expect.tractor_rms_mm"),
                    HasSubstr("expected min or max")));
  EXPECT_THAT(loadError("expect:\n  tractor_rms_mm: {max: lots}\n", "number.yaml"),
              AllOf(HasSubstr("number.yaml:2"), HasSubstr("expect.tractor_rms_mm.max")));
}

TEST_F(ScenarioFile, CrossKeyChecksNameTheKeys) {
  EXPECT_THAT(loadError("sensor: {range_min_mm: 500, range_max_mm: 400}\n", "range.yaml"),
              AllOf(HasSubstr("range.yaml"), HasSubstr("sensor.range_min_mm")));
  EXPECT_THAT(loadError("driver.mode: replay\n", "replay.yaml"), HasSubstr("driver.track_csv"));
}

TEST_F(ScenarioFile, LargeSeedsAreExact) {
  // sim.seed is a 64-bit integer: seeds above 2^53 must not be rounded to a
  // neighbouring double, or two seeds would give the same run and the
  // seed written to summary.json would not be the one asked for.
  const std::uint64_t seed = 9007199254740993ull;  // 2^53 + 1
  const Scenario s = loadScenario(write("seed.yaml", "sim.seed: 9007199254740993\n"));
  EXPECT_EQ(s.sim.seed, seed);
  Scenario o;
  applyOverride(o, "sim.seed=12345678901234567891", "--set");
  EXPECT_EQ(o.sim.seed, 12345678901234567891ull);
}

TEST_F(ScenarioFile, AKeyGivenTwiceIsAnError) {
  EXPECT_THAT(loadError("tractor:\n  speed_m_s: 1.0\n  speed_m_s: 1.5\n", "twice.yaml"),
              AllOf(HasSubstr("twice.yaml:3"), HasSubstr("'tractor.speed_m_s' is given twice"),
                    HasSubstr("first at line 2")));
  EXPECT_THAT(loadError("sim:\n  seed: 1\nsim:\n  type: rig\n", "sections.yaml"),
              AllOf(HasSubstr("sections.yaml:3"), HasSubstr("'sim' is given twice")));
  // Nested and dotted spell the same key, in either order.
  EXPECT_THAT(loadError("sim: {seed: 1}\nsim.seed: 2\n", "nested_first.yaml"),
              AllOf(HasSubstr("nested_first.yaml:2"), HasSubstr("'sim.seed' is given twice")));
  EXPECT_THAT(loadError("sim.seed: 2\nsim: {seed: 1}\n", "dotted_first.yaml"),
              AllOf(HasSubstr("dotted_first.yaml:2"), HasSubstr("'sim.seed' is given twice")));
  EXPECT_THAT(
      loadError("expect:\n  tractor_rms_mm: {max: 60, max: 70}\n", "bound.yaml"),
      AllOf(HasSubstr("bound.yaml:2"), HasSubstr("'expect.tractor_rms_mm.max' is given twice")));
  // A section and dotted keys of it may be mixed while no key repeats.
  const Scenario mixed = loadScenario(write("mixed.yaml", "sim: {seed: 3}\nsim.type: rig\n"));
  EXPECT_EQ(mixed.sim.seed, 3u);
  EXPECT_EQ(name(mixed.sim.type), "rig");
}

TEST_F(ScenarioFile, ASecondYamlDocumentIsAnError) {
  EXPECT_THAT(loadError("name: a\n---\ntractor.speed_m_s: 1.5\n", "two.yaml"),
              AllOf(HasSubstr("two.yaml:2"), HasSubstr("a second YAML document")));
  EXPECT_THAT(loadError("name: a\n---\n", "trailing.yaml"),
              AllOf(HasSubstr("trailing.yaml"), HasSubstr("a second YAML document")));
  // A leading document marker starts the one document.
  EXPECT_NEAR(loadScenario(write("marked.yaml", "---\ntractor.speed_m_s: 1.5\n")).tractor.speed_m_s,
              1.5, kExact);
}

// yaml-cpp 0.7's LoadAll never returns on a stray ',' after a document
// (found by tests/fuzz, regressions/scenario/leading_comma.yaml).
TEST_F(ScenarioFile, TextAfterTheDocumentIsAnErrorNotAHang) {
  for (const std::string text : {",", "[a],", "- a\n,", "# c\n,", "a: 1\n,"}) {
    EXPECT_THAT(loadError(text, "comma.yaml"), HasSubstr("comma.yaml")) << text;
  }
}

TEST_F(ScenarioFile, ExpectBoundsMustBeFiniteNumbers) {
  for (const std::string bound : {"{max: .nan}", "{max: .NaN}", "{max: .inf}", "{min: -.inf}"}) {
    EXPECT_THAT(loadError("expect:\n  tractor_rms_mm: " + bound + "\n", "bound.yaml"),
                AllOf(HasSubstr("bound.yaml:2"), HasSubstr("expect.tractor_rms_mm.m"),
                      HasSubstr("must be a finite number")))
        << bound;
  }
}

TEST(SeedText, AcceptsDecimalDigitsUpTo2To64Minus1) {
  EXPECT_EQ(parseSeed("0", "test"), 0u);
  EXPECT_EQ(parseSeed("007", "test"), 7u);
  EXPECT_EQ(parseSeed("18446744073709551615", "test"), 18446744073709551615ull);
}

TEST(SeedText, RefusesAnythingElseNamingWhereAndTheRule) {
  for (const std::string text : {"", "-1", "+1", "1e3", "1.0", " 1", "1 ", "0x10", "one",
                                 "18446744073709551616", "99999999999999999999"}) {
    try {
      parseSeed(text, "here");
      ADD_FAILURE() << "'" << text << "' accepted";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), AllOf(HasSubstr("here: '" + text + "'"), HasSubstr(kSeedRule)));
    }
  }
}

TEST_F(ScenarioFile, SeedsFollowTheOneRuleInFilesAndOverrides) {
  EXPECT_THAT(loadError("sim.seed: 99999999999999999999\n", "huge.yaml"),
              AllOf(HasSubstr("huge.yaml:1"), HasSubstr("sim.seed"), HasSubstr(kSeedRule)));
  EXPECT_THAT(loadError("sim:\n  seed: 1e3\n", "exponent.yaml"),
              AllOf(HasSubstr("exponent.yaml:2"), HasSubstr(kSeedRule)));
  EXPECT_EQ(loadScenario(write("max.yaml", "sim.seed: 18446744073709551615\n")).sim.seed,
            18446744073709551615ull);
  Scenario s;
  for (const std::string text : {"-1", "99999999999999999999", "1.5", "", "2 # two"}) {
    try {
      applyOverride(s, "sim.seed=" + text, "--set sim.seed");
      ADD_FAILURE() << "'" << text << "' accepted";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), AllOf(HasSubstr("--set sim.seed"), HasSubstr(kSeedRule)));
    }
  }
  EXPECT_EQ(s.sim.seed, Scenario{}.sim.seed);
}

TEST_F(ScenarioFile, TextMustBeUtf8WithoutNul) {
  EXPECT_THAT(loadError("description: \"a\\0b\"\n", "nul.yaml"),
              AllOf(HasSubstr("nul.yaml:1"), HasSubstr("key 'description'"), HasSubstr("NUL")));
  EXPECT_THAT(loadError("name: \"bad\xff\"\n", "byte.yaml"),
              AllOf(HasSubstr("byte.yaml:1"), HasSubstr("key 'name'"),
                    HasSubstr("not valid UTF-8 (byte 0xff at offset 3)")));
  EXPECT_THAT(loadError("description: \"\xc0\xaf\"\n", "overlong.yaml"),
              HasSubstr("not valid UTF-8"));
  EXPECT_THAT(loadError("description: \"\xed\xa0\x80\"\n", "surrogate.yaml"),
              HasSubstr("not valid UTF-8"));
  EXPECT_THAT(loadError("controller.extra: \"a=\xe2\x82\"\n", "cut.yaml"),
              AllOf(HasSubstr("key 'controller.extra'"), HasSubstr("not valid UTF-8")));
  const std::string text = "Sojabohnen \xc3\xa4, \xe5\xa4\xa7\xe8\xb1\x86 \xf0\x9f\x8c\xb1";
  EXPECT_EQ(loadScenario(write("utf8.yaml", "description: \"" + text + "\"\n")).description, text);
  Scenario s;
  EXPECT_THROW(applyOverride(s, "description=a\xff", "--set"), InputError);
}

TEST_F(ScenarioFile, ANameMustBeAPlainFileName) {
  const std::vector<std::string> bad = {
      "a/b", "..", ".", "with space", "''", "caf\xc3\xa9", std::string(101, 'x')};
  for (const std::string& name : bad) {
    EXPECT_THAT(loadError("name: " + name + "\n", "name.yaml"),
                AllOf(HasSubstr("name.yaml:1"), HasSubstr("key 'name'"),
                      HasSubstr("letters, digits, '.', '_' or '-'")))
        << name;
  }
  for (const std::string& name :
       {std::string("line_marker_0.5"), std::string("a-b.c_D9"), std::string(100, 'x')}) {
    EXPECT_EQ(loadScenario(write("name.yaml", "name: " + name + "\n")).name, name);
  }
}

TEST_F(ScenarioFile, AStemThatCannotNameTheScenarioAsksForANameKey) {
  EXPECT_THAT(loadError("sim.seed: 2\n", "my run.yaml"),
              AllOf(HasSubstr("my run.yaml"), HasSubstr("'my run'"), HasSubstr("a space"),
                    HasSubstr("add a `name:` key")));
  EXPECT_EQ(loadScenario(write("my run.yaml", "name: my_run\n")).name, "my_run");
}

TEST_F(ScenarioFile, OnlyARegularFileOfBoundedSizeIsRead) {
  auto message = [](const fs::path& file) -> std::string {
    try {
      loadScenario(file);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_THAT(message(dir_), AllOf(HasSubstr(dir_.string()), HasSubstr("is a directory")));
  EXPECT_THAT(message("/dev/zero"), HasSubstr("/dev/zero: is a character device"));
  EXPECT_THAT(message("/dev/urandom"), HasSubstr("/dev/urandom: is a character device"));
  const fs::path fifo = dir_ / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_THAT(message(fifo), AllOf(HasSubstr("fifo.yaml"), HasSubstr("is a FIFO")));
  // Sparse files: the limit itself is read, one byte more is refused.
  const fs::path at_limit = write("at_limit.yaml", "");
  fs::resize_file(at_limit, kMaxInputFileBytes);
  EXPECT_EQ(readInputFile(at_limit, "a test file").size(), kMaxInputFileBytes);
  const fs::path above = write("above.yaml", "name: x\n");
  fs::resize_file(above, kMaxInputFileBytes + 1);
  EXPECT_THAT(message(above), AllOf(HasSubstr("above.yaml"), HasSubstr("larger than 16 MiB")));
  // The CSV tables a scenario names go through the same reader.
  try {
    readInterpolationTable("/dev/zero", "t_s, target_y_m");
    ADD_FAILURE() << "/dev/zero read as a table";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("character device"), HasSubstr("t_s, target_y_m")));
  }
}

TEST_F(ScenarioFile, ASectionWithoutAMappingSaysSo) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"sim: 5\n", "sim"}, {"tractor: [1, 2]\n", "tractor"}, {"sim:\n", "sim"}};
  for (const auto& [text, section] : cases) {
    EXPECT_THAT(loadError(text, "section.yaml"),
                AllOf(HasSubstr("section.yaml:1"),
                      HasSubstr("'" + section + "' is a section: expected a mapping of its keys"),
                      Not(HasSubstr("unknown key"))))
        << text;
  }
  EXPECT_THAT(loadError("sim: 5\n"), HasSubstr("(e.g. sim: {seed: 1})"));
}

TEST_F(ScenarioFile, AKeyWithoutAValueSaysNoValueGiven) {
  EXPECT_THAT(loadError("tractor.speed_m_s:\n", "empty.yaml"),
              AllOf(HasSubstr("empty.yaml:1"), HasSubstr("tractor.speed_m_s"),
                    HasSubstr("no value given"), HasSubstr("expected a number in [0.1, 3.5] m/s")));
  // The key's own line, not the next key's.
  EXPECT_THAT(loadError("tractor:\n  speed_m_s:\nsim.seed: 1\n", "nested.yaml"),
              AllOf(HasSubstr("nested.yaml:2"), HasSubstr("no value given")));
  for (const std::string key : {"description", "sim.seed", "render.enabled", "field.row_count"}) {
    EXPECT_THAT(loadError(key + ":\n"), AllOf(HasSubstr(key), HasSubstr("no value given"))) << key;
  }
  // An optional key's empty value is null: its default.
  EXPECT_FALSE(loadScenario(write("null.yaml", "sensor.lateral_offset_mm:\n"))
                   .sensor.lateral_offset_mm.has_value());
}

TEST_F(ScenarioFile, AFieldOfAnyLengthUpToTheLimitLoads) {
  // The field is generated in tiles, so its length and grid no longer
  // bound its memory: 5 km at a 1 mm grid loads; 5.1 km is out of range.
  EXPECT_NO_THROW(loadScenario(
      write("long.yaml",
            "field: {grid_mm: 1, length_m: 5000, width_m: 10}\ntractor.run_length_m: 4990\n")));
  EXPECT_THAT(
      loadError("field.length_m: 5100\n", "longer.yaml"),
      AllOf(HasSubstr("longer.yaml"), HasSubstr("field.length_m"), HasSubstr("[5, 5000] m")));
}

TEST_F(ScenarioFile, AReplayedTrackMustStayOnTheFieldAndCoverTheRun) {
  const std::string replay = "driver: {mode: replay, track_csv: track.csv}\n";
  write("track.csv", "distance_m,lateral_offset_m\n-5,0\n10,2.4\n30,0\n");
  EXPECT_THAT(
      loadError(replay, "off.yaml"),
      AllOf(HasSubstr("track.csv"), HasSubstr("driver.track_csv"),
            HasSubstr("lateral_offset_m 2.4 at distance_m 10"), HasSubstr("off the field")));
  write("track.csv", "distance_m,lateral_offset_m\n-5,0\n5,0\n");
  EXPECT_THAT(loadError(replay, "short.yaml"),
              AllOf(HasSubstr("track.csv"), HasSubstr("driver.track_csv"),
                    HasSubstr("measured run is 0 to 20 m"), HasSubstr("tractor.run_length_m")));
  write("track.csv", "distance_m,lateral_offset_m\n1,0\n30,0\n");
  EXPECT_THAT(loadError(replay, "late.yaml"), HasSubstr("must cover it"));
  // Groove: the sensor over the frame centre, so the centre may stray up to
  // width / 2 - 0.7 m = 0.5 m either side.
  const std::string groove = replay + "field.target: groove\n";
  write("track.csv", "distance_m,lateral_offset_m\n0,-0.5\n20,0.5\n");
  EXPECT_NO_THROW(loadScenario(write("edge.yaml", groove)));
  write("track.csv", "distance_m,lateral_offset_m\n0,-0.5\n20,0.51\n");
  EXPECT_THAT(loadError(groove, "beyond.yaml"), HasSubstr("off the field"));
  // Row: the sensor 0.3 m left of the centre, so the track may reach 0.8 m left.
  write("track.csv", "distance_m,lateral_offset_m\n0,-0.2\n20,0.8\n");
  EXPECT_NO_THROW(loadScenario(write("row.yaml", replay)));
}

TEST(ScenarioOverride, GoodAssignmentsSetTheKey) {
  Scenario s;
  applyOverride(s, "tractor.speed_m_s=1.5", "--set");
  EXPECT_NEAR(s.tractor.speed_m_s, 1.5, kExact);
  applyOverride(s, "field.target=groove", "--set");
  EXPECT_EQ(name(s.field.target), "groove");
  applyOverride(s, "controller.moving_average=5", "--set");
  EXPECT_EQ(s.controller.moving_average, 5);
  applyOverride(s, "render.enabled=true", "--set");
  EXPECT_TRUE(s.render.enabled);
  applyOverride(s, "sensor.lateral_offset_mm=120", "--set");
  ASSERT_TRUE(s.sensor.lateral_offset_mm.has_value());
  EXPECT_NEAR(*s.sensor.lateral_offset_mm, 120.0, kExact);
  applyOverride(s, "sensor.lateral_offset_mm=null", "--set");
  EXPECT_FALSE(s.sensor.lateral_offset_mm.has_value());
  // The value may contain '=' (free text passed through to the controller).
  applyOverride(s, "controller.extra=lost_target=hold", "--set");
  EXPECT_EQ(s.controller.extra, "lost_target=hold");
}

TEST(ScenarioOverride, TextIsTakenAsWritten) {
  Scenario s;
  applyOverride(s, "description=c=d # e", "--set");
  EXPECT_EQ(s.description, "c=d # e");
  applyOverride(s, "description='quoted' [1, 2]", "--set");
  EXPECT_EQ(s.description, "'quoted' [1, 2]");
  applyOverride(s, "controller.library=", "--set");
  EXPECT_EQ(s.controller.library, "");
  // A name set on the command line is checked as in a file.
  EXPECT_THROW(applyOverride(s, "name=a/b", "--set name=a/b"), InputError);
  EXPECT_THROW(applyOverride(s, "name=..", "--set name=.."), InputError);
  applyOverride(s, "name=my.run-2", "--set");
  EXPECT_EQ(s.name, "my.run-2");
}

TEST(ScenarioOverride, BadAssignmentsNameTheSourceAndKey) {
  Scenario s;
  auto message = [&](const std::string& assignment) -> std::string {
    try {
      applyOverride(s, assignment, "--set");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_THAT(message("tractor.speed_m_s"),
              AllOf(HasSubstr("--set"), HasSubstr("expected key=value")));
  EXPECT_THAT(message("=1.5"), AllOf(HasSubstr("--set"), HasSubstr("expected key=value")));
  EXPECT_THAT(message("tractor.top_speed=3"),
              AllOf(HasSubstr("--set"), HasSubstr("'tractor.top_speed'")));
  EXPECT_THAT(
      message("tractor.speed_m_s=abc"),
      AllOf(HasSubstr("--set"), HasSubstr("tractor.speed_m_s"), HasSubstr("expected a number")));
  EXPECT_THAT(message("tractor.speed_m_s=9"),
              AllOf(HasSubstr("--set"), HasSubstr("tractor.speed_m_s"), HasSubstr("out of range")));
  EXPECT_THAT(message("tractor.speed_m_s=[1,"),
              AllOf(HasSubstr("--set"), HasSubstr("tractor.speed_m_s"), HasSubstr("cannot parse")));
  EXPECT_THAT(message("field.target=maize"),
              AllOf(HasSubstr("field.target"), HasSubstr("expected one of")));
  EXPECT_THAT(message("controller.moving_average=2.5"),
              AllOf(HasSubstr("controller.moving_average"), HasSubstr("expected an integer")));
  // A failed override leaves the value as it was.
  EXPECT_EQ(s.tractor.speed_m_s, Scenario{}.tractor.speed_m_s);
}

// The JSON pointer of a dotted key: "a.b" -> "/a/b".
nlohmann::json::json_pointer pointer(const std::string& key) {
  std::string p = "/" + key;
  for (char& c : p) c = c == '.' ? '/' : c;
  return nlohmann::json::json_pointer(p);
}

TEST(ScenarioJson, HoldsEveryKeyWithDefaultsFilledIn) {
  const Scenario s;
  const nlohmann::json j = scenarioToJson(s);
  for (const KeySpec& spec : scenarioKeys()) {
    EXPECT_TRUE(j.contains(pointer(spec.key))) << spec.key;
  }
  EXPECT_TRUE(j.contains("expect"));
  // Defaults as declared in scenario.hpp, by hand.
  EXPECT_EQ(j.at(pointer("sim.type")), "field");
  EXPECT_EQ(j.at(pointer("sim.seed")), 1);
  EXPECT_EQ(j.at(pointer("tractor.speed_m_s")), 1.0);
  EXPECT_EQ(j.at(pointer("sensor.mirror_rpm")), 140.0);
  EXPECT_EQ(j.at(pointer("sensor.mirror_faces")), 6);
  EXPECT_EQ(j.at(pointer("controller.deadband_mm")), 10.0);
  EXPECT_EQ(j.at(pointer("hydraulics.v_max_v")), 8.0);
  EXPECT_EQ(j.at(pointer("render.enabled")), false);
  EXPECT_TRUE(j.at(pointer("sensor.lateral_offset_mm")).is_null());  // target-dependent default
  // Nothing but the keys and expect.
  std::size_t leaves = 0;
  const nlohmann::json flat = j.flatten();
  for (const auto& item : flat.items()) {
    if (item.key().rfind("/expect", 0) != 0) ++leaves;
  }
  EXPECT_EQ(leaves, scenarioKeys().size());
}

TEST(ScenarioKinds, EveryChoiceReadsIntoItsKindAndWritesBackAsWritten) {
  const std::vector<std::pair<std::string, metrics::RunKind>> runs = {
      {"sim.type=field", metrics::kFieldRun},
      {"rig.motion=step", metrics::kStepRun},
      {"rig.motion=crank", metrics::kCrankRun},
      {"rig.motion=trajectory", metrics::kTrajectoryRun}};
  Scenario s;
  for (const auto& [assignment, kind] : runs) {
    if (kind != metrics::kFieldRun) applyOverride(s, "sim.type=rig", "--set");
    applyOverride(s, assignment, "--set");
    EXPECT_EQ(s.runKind(), kind) << assignment;
    const std::string key = assignment.substr(0, assignment.find('='));
    EXPECT_EQ(scenarioToJson(s).at(pointer(key)), assignment.substr(key.size() + 1));
  }
  // A field run ignores the rig's motion.
  applyOverride(s, "sim.type=field", "--set");
  EXPECT_EQ(s.runKind(), metrics::kFieldRun);
  for (const std::string& target : kFieldTargetNames) {
    applyOverride(s, "field.target=" + target, "--set");
    EXPECT_EQ(name(s.field.target), target);
    EXPECT_EQ(scenarioToJson(s).at(pointer("field.target")), target);
  }
}

TEST(ScenarioJson, RoundTripsThroughApplyYaml) {
  // What summary.json records, read back as a scenario, is the same scenario.
  Scenario s = defaultScenario();
  applyOverride(s, "tractor.speed_m_s=0.5", "--set");
  applyOverride(s, "sensor.lateral_offset_mm=42", "--set");
  s.expect["tractor_rms_mm"].max = 60;
  const nlohmann::json j = scenarioToJson(s);
  Scenario back;
  applyYaml(back, YAML::Load(j.dump()), "summary.json");
  EXPECT_EQ(scenarioToJson(back), j);
}

TEST(ScenarioKeys, AreUniqueAndFoundByName) {
  std::set<std::string> seen;
  for (const KeySpec& spec : scenarioKeys()) {
    EXPECT_TRUE(seen.insert(spec.key).second) << "duplicate " << spec.key;
    EXPECT_EQ(findKey(spec.key), &spec);
    EXPECT_LE(spec.min, spec.max) << spec.key;
  }
  EXPECT_EQ(findKey("tractor"), nullptr);
  EXPECT_EQ(findKey("tractor.bogus"), nullptr);
}

TEST(ScenarioKeys, DefaultsLieInTheirDeclaredRanges) {
  // Every default, written out and read back through the key table, is
  // accepted: a default outside its own range would make a logged scenario
  // unloadable.
  const nlohmann::json defaults = scenarioToJson(Scenario{});
  for (const KeySpec& spec : scenarioKeys()) {
    Scenario s;
    const nlohmann::json& value = defaults.at(pointer(spec.key));
    const std::string text = value.is_string() ? value.get<std::string>() : value.dump();
    if (value.is_string() && text.empty()) continue;  // an empty path or text: nothing to assign
    EXPECT_NO_THROW(applyOverride(s, std::string(spec.key) + "=" + text, "defaults")) << spec.key;
  }
}

TEST(ScenarioKeys, MarkdownListsEveryKey) {
  const std::string md = keysMarkdown();
  for (const KeySpec& spec : scenarioKeys()) {
    EXPECT_THAT(md, HasSubstr("| `" + std::string(spec.key) + "` | " + spec.unit + " |"))
        << spec.key;
  }
  // A header, the separator and one row per key.
  std::size_t lines = 0;
  for (const char c : md) lines += c == '\n' ? 1 : 0;
  EXPECT_EQ(lines, scenarioKeys().size() + 2);
  EXPECT_THAT(md, HasSubstr("one of 'groove' 'row'"));
  EXPECT_THAT(md, Not(HasSubstr("| |")));  // no column left empty
}

}  // namespace
}  // namespace rowsim::scenario

// Runs a reduced `rowsim validate` and holds rowsim to the thesis's bands:
// every band must pass except the documented deviations.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

namespace {

std::set<std::string> knownDeviations() {
  std::set<std::string> out;
  std::ifstream in(KNOWN_DEVIATIONS);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    out.insert(line);
  }
  return out;
}

// Rows that two seeds cannot decide, though docs/validation.md's ten do.
// Table 6.3's implement rows: seeds 1 and 2 are among the calm ones (the
// ragged groove's shift drifts over 3 m, about 7 independent lengths a
// run, and the weave's lateral speed sets the 1.5 m/s runs' lag), so with
// two seeds the implement RMS is 9.9 / 10.4 / 14.6 mm and the ratio 0.22 /
// 0.20 / 0.22, at or just past the bands' lower edges, where ten seeds give
// 12.1 / 13.2 / 18.5 mm and 0.29 / 0.27 / 0.28 (docs/validation.md).
// Soybean detection at 0.5 m/s: seed 2 reads 27 mm, so two seeds give
// 23.6 mm, past the band's 22.1, where ten give 21.0.
const std::set<std::string> kUndecidedByTwoSeeds = {
    "groove_0.5.implement_rms", "groove_0.5.implement_to_tractor",
    "groove_1.0.implement_rms", "groove_1.0.implement_to_tractor",
    "groove_1.5.implement_rms", "groove_1.5.implement_to_tractor",
    "detection.soybean_0.5"};

// Runs `rowsim validate ARGUMENTS --out OUT` and checks that it ran (exit 0,
// or 1 for a failed band).
void runValidate(const std::string& arguments, const std::string& out) {
  const std::string command =
      std::string(ROWSIM_EXE) + " validate " + arguments + " --out " + out + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  const int status = pclose(pipe);
  ASSERT_TRUE(WIFEXITED(status)) << output;
  ASSERT_LE(WEXITSTATUS(status), 1) << "validate failed to run:\n" << output;
}

TEST(Validation, BandsHoldApartFromDocumentedDeviations) {
  const std::string out = std::string(VALIDATION_OUT);
  // Two seeds keep CI short; the bands apply to the mean, so they are a
  // little noisier than docs/validation.md's ten.
  ASSERT_NO_FATAL_FAILURE(runValidate("--seeds 2 --no-beyond -j 2 --quiet", out));

  std::ifstream in(out + "/validation.json");
  ASSERT_TRUE(in) << "no validation.json";
  const nlohmann::json json = nlohmann::json::parse(in);
  const std::set<std::string> known = knownDeviations();
  int checked = 0;
  for (const auto& row : json["rows"]) {
    // Keyed by the reference row's stable id, not its display text.
    const std::string id = row["id"].get<std::string>();
    const std::string name = id + " (" + row["experiment"].get<std::string>() + " | " +
                             row["quantity"].get<std::string>() + ")";
    const std::string verdict = row["verdict"];
    if (verdict == "report") continue;
    ++checked;
    if (kUndecidedByTwoSeeds.count(id) > 0) {
      std::printf("note: %s is %s with two seeds (checked by the full validate)\n", name.c_str(),
                  verdict.c_str());
      continue;
    }
    if (known.count(id) > 0) {
      if (verdict == "pass")
        std::printf("note: documented deviation now passes: %s\n", name.c_str());
      continue;
    }
    EXPECT_EQ(verdict, "pass") << name << ": thesis " << row["thesis"] << ", rowsim "
                               << row["rowsim"] << ", band " << row["band"];
  }
  EXPECT_GT(checked, 40) << "the validation table lost its rows";

  // The runs whose plots validate shows keep every file; the others keep
  // summary.json alone, all the table reads of them (--all-files: all).
  const std::filesystem::path runs = std::filesystem::path(out) / "runs";
  for (const char* file : {"summary.json", "trace.csv", "faces.csv", "step_response.png"}) {
    EXPECT_TRUE(std::filesystem::exists(runs / "step_60" / "1" / file)) << file;
  }
  for (const char* file : {"summary.json", "trace.csv", "faces.csv", "stations.csv", "psd.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(runs / "soybean_1.0" / "1" / file)) << file;
  }
  for (const char* run : {"step_60/2", "soybean_1.0/2", "crank_D10_0.25/1"}) {
    std::set<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(runs / run)) {
      files.insert(entry.path().filename().string());
    }
    EXPECT_EQ(files, (std::set<std::string>{"summary.json", ".rowsim-output.json"})) << run;
  }
}

// Figure 6.5's score and the requirements' valve row used the default
// valve, whatever valve `--set` gave the runs: both now take the valve the
// runs ran with (30 mm/s per volt: 30 mm/s at the 1 V minimum, 240 at 8 V).
TEST(Validation, ScoresTheValveItsRunsRanWith) {
  const std::string out = std::string(VALIDATION_OUT) + "_valve";
  ASSERT_NO_FATAL_FAILURE(runValidate(
      "--seeds 1 --no-beyond -j 2 --quiet --set hydraulics.speed_per_volt_mm_s=30", out));
  std::ifstream in(out + "/validation.md");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("score = time + error / 30 mm/s"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("240 mm/s at 8 V"), std::string::npos) << text.str();
}

}  // namespace

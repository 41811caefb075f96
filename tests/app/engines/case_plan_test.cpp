// Tests of sim/app/engines/case_plan: the plan a Slurm job array's tasks run, its
// tasks' share of the cases, and the results a collector reads back.

#include "sim/app/engines/case_plan.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/core/input_error.hpp"
#include "tests/support/temp_folder_test.hpp"

namespace rowsim::app {
namespace {

namespace fs = std::filesystem;

class CasePlanTest : public test::TempFolderTest {
 protected:
  CasePlan plan(std::size_t count, std::size_t per_task) const {
    CasePlan p;
    p.rowsim = "/usr/bin/rowsim";
    p.working_dir = dir_;
    for (std::size_t i = 0; i < count; ++i) {
      p.cases.push_back({"case " + std::to_string(i),
                         dir_ / "base.yaml",
                         {"sim.seed=" + std::to_string(i)},
                         dir_ / "cases" / std::to_string(i)});
    }
    p.cases_per_task = per_task;
    p.about = {{"name", "test"}};
    return p;
  }
};

TEST_F(CasePlanTest, TasksShareTheCasesInOrder) {
  EXPECT_EQ(casesPerTask(10, 1000), 1u);
  EXPECT_EQ(casesPerTask(1000, 1000), 1u);
  EXPECT_EQ(casesPerTask(1001, 1000), 2u);
  EXPECT_EQ(casesPerTask(5000, 1000), 5u);
  const CasePlan p = plan(7, 3);
  EXPECT_EQ(p.taskCount(), 3u);
  EXPECT_EQ(p.casesOfTask(0), (std::pair<std::size_t, std::size_t>{0, 3}));
  EXPECT_EQ(p.casesOfTask(2), (std::pair<std::size_t, std::size_t>{6, 7}));
  EXPECT_EQ(p.taskOfCase(5), 1u);
}

TEST_F(CasePlanTest, APlanReadsBackAsWritten) {
  CasePlan p = plan(3, 2);
  p.cases[0].report = true;
  p.cases[2].summary_only = true;  // a Slurm task writes what the local runner would
  writeCasePlan(p, dir_);
  const CasePlan q = readCasePlan(dir_);
  EXPECT_EQ(q.rowsim, p.rowsim);
  EXPECT_EQ(q.working_dir, p.working_dir);
  EXPECT_EQ(q.cases_per_task, 2u);
  ASSERT_EQ(q.cases.size(), 3u);
  EXPECT_EQ(q.cases[1].label, "case 1");
  EXPECT_EQ(q.cases[1].sets, std::vector<std::string>{"sim.seed=1"});
  EXPECT_EQ(q.cases[2].out, p.cases[2].out);
  EXPECT_TRUE(q.cases[0].report);
  EXPECT_FALSE(q.cases[1].report);
  EXPECT_FALSE(q.cases[1].summary_only);
  EXPECT_TRUE(q.cases[2].summary_only);
  EXPECT_EQ(q.about["name"], "test");
  EXPECT_THROW(readCasePlan(dir_ / "elsewhere"), InputError);
}

TEST_F(CasePlanTest, ACaseWithoutAResultIsReportedAsNotFinished) {
  const CasePlan p = plan(2, 1);
  fs::create_directories(p.cases[0].out);
  std::ofstream(p.cases[0].out / "summary.json") << R"({"metrics": {"gain_db": -1.5}})";
  std::ofstream(resultFileOf(p.cases[0])) << R"({"exit_code": 0, "log": ""})";
  const std::vector<CaseResult> results = plannedResults(p);
  EXPECT_EQ(results[0].exit_code, 0);
  EXPECT_EQ(results[0].summary["metrics"]["gain_db"], -1.5);
  EXPECT_EQ(results[1].exit_code, -1);
  EXPECT_TRUE(results[1].summary.is_null());
  EXPECT_NE(results[1].log.find("did not finish"), std::string::npos);
  forgetResults(p, {0});
  EXPECT_EQ(plannedResults(p)[0].exit_code, -1);
}

// `cp -a Z U2; rowsim sweep --resubmit-failed U2` must write into U2, never
// into Z: a plan read from a copy of its folder has its cases moved along.
TEST_F(CasePlanTest, APlanReadFromACopyOfItsFolderWritesIntoTheCopy) {
  CasePlan p = plan(2, 1);
  p.folder = dir_ / "Z";
  for (std::size_t i = 0; i < p.cases.size(); ++i) {
    p.cases[i].out = p.folder / "cases" / ("00" + std::to_string(i));
  }
  writeCasePlan(p, p.folder);
  fs::copy(dir_ / "Z", dir_ / "U2", fs::copy_options::recursive);
  const CasePlan copy = readCasePlan(dir_ / "U2");
  EXPECT_EQ(copy.folder, dir_ / "U2");
  EXPECT_EQ(copy.cases[1].out, dir_ / "U2" / "cases" / "001");
  EXPECT_EQ(resultFileOf(copy.cases[1]).parent_path(), dir_ / "U2" / "cases");
  EXPECT_EQ(readCasePlan(dir_ / "Z").cases[1].out, dir_ / "Z" / "cases" / "001");  // the original
}

TEST_F(CasePlanTest, ACopiedPlanWhoseCasesLieOutsideItsFolderIsRefused) {
  CasePlan p = plan(1, 1);  // its case writes to dir_/cases/0, outside dir_/Z
  p.folder = dir_ / "Z";
  writeCasePlan(p, p.folder);
  fs::copy(dir_ / "Z", dir_ / "U2", fs::copy_options::recursive);
  try {
    readCasePlan(dir_ / "U2");
    FAIL() << "a copied plan that would write outside the copy was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outside it"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rowsim::app

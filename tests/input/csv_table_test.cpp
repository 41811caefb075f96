// Tests of sim/input/csv_table: two-column CSV tables (a replayed tractor
// track, a rig trajectory): header, comments, interpolation, and errors that
// name the file and line.

#include "sim/input/csv_table.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/core/input_error.hpp"
#include "tests/support/temp_folder_test.hpp"

namespace rowsim {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

// Linear interpolation of values of order 1: rounding only.
constexpr double kExact = 1e-15;

class CsvTable : public test::TempFolderTest {
 protected:
  std::string error(const std::string& name, const std::string& text) const {
    try {
      readInterpolationTable(write(name, text), "t_s, target_y_m");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(CsvTable, ReadsRowsWithAHeaderCommentsAndBlankLines) {
  const InterpolationTable table = readInterpolationTable(write("track.csv",
                                                                "t_s,target_y_m\n"
                                                                "0, 0.0\n"
                                                                "\n"
                                                                "# the plate is pulled\n"
                                                                "1.0,0.06   # step\n"
                                                                " 2.5 , -0.02\r\n"),
                                                          "t_s, target_y_m");
  ASSERT_EQ(table.x.size(), 3u);
  EXPECT_EQ(table.x[0], 0.0);
  EXPECT_EQ(table.x[1], 1.0);
  EXPECT_EQ(table.x[2], 2.5);
  EXPECT_EQ(table.y[0], 0.0);
  EXPECT_EQ(table.y[1], 0.06);
  EXPECT_EQ(table.y[2], -0.02);
}

TEST_F(CsvTable, ReadsAFileWithoutAHeader) {
  const InterpolationTable table =
      readInterpolationTable(write("plain.csv", "0,1\n1,2\n"), "t_s, target_y_m");
  ASSERT_EQ(table.x.size(), 2u);
}

TEST_F(CsvTable, AllowsAHeaderAfterLeadingComments) {
  // "A header line is allowed; '#' starts a comment": a file that opens
  // with a comment line says what it is and then names its columns.
  const InterpolationTable table =
      readInterpolationTable(write("commented.csv",
                                   "# recorded 2009-06-01, soybean field\n"
                                   "distance_m,lateral_offset_m\n"
                                   "0,0\n"
                                   "1,0.01\n"),
                             "distance_m, lateral_offset_m");
  EXPECT_EQ(table.x.size(), 2u);
}

TEST_F(CsvTable, InterpolatesLinearlyAndHoldsTheEnds) {
  const InterpolationTable table =
      readInterpolationTable(write("t.csv", "0,0\n1,2\n3,-2\n"), "t_s, target_y_m");
  EXPECT_NEAR(table.at(0.5), 1.0, kExact);
  EXPECT_NEAR(table.at(1.0), 2.0, kExact);
  EXPECT_NEAR(table.at(2.0), 0.0, kExact);
  EXPECT_NEAR(table.at(2.5), -1.0, kExact);
  EXPECT_EQ(table.at(-1.0), 0.0);
  EXPECT_EQ(table.at(10.0), -2.0);
}

TEST_F(CsvTable, MalformedNumberNamesFileAndLine) {
  EXPECT_THAT(error("bad.csv", "t_s,y\n0,0\n1,abc\n2,3\n"),
              AllOf(HasSubstr("bad.csv:3"), HasSubstr("1,abc"), HasSubstr("t_s, target_y_m")));
  // Trailing text after a number is not a number either.
  EXPECT_THAT(error("trailing.csv", "0,0\n1,2m\n"), HasSubstr("trailing.csv:2"));
  // A second header-like line is not a header.
  EXPECT_THAT(error("twice.csv", "t,y\nt,y\n0,0\n1,1\n"), HasSubstr("twice.csv:2"));
}

TEST_F(CsvTable, MissingCommaNamesFileAndLine) {
  EXPECT_THAT(error("comma.csv", "0,0\n1 2\n"),
              AllOf(HasSubstr("comma.csv:2"), HasSubstr("expected two comma-separated columns")));
}

TEST_F(CsvTable, FirstColumnMustIncreaseStrictly) {
  EXPECT_THAT(error("order.csv", "0,0\n1,1\n1,2\n"),
              AllOf(HasSubstr("order.csv:3"), HasSubstr("increase")));
  EXPECT_THAT(error("back.csv", "0,0\n2,1\n1,2\n"), HasSubstr("back.csv:3"));
}

TEST_F(CsvTable, FewerThanTwoRowsIsAnError) {
  EXPECT_THAT(error("one.csv", "t_s,y\n0,0\n"),
              AllOf(HasSubstr("one.csv"), HasSubstr("at least two rows")));
  EXPECT_THAT(error("none.csv", ""), HasSubstr("none.csv"));
}

TEST_F(CsvTable, MissingFileNamesTheFileAndColumns) {
  try {
    readInterpolationTable(dir_ / "absent.csv", "t_s, target_y_m");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                AllOf(HasSubstr("absent.csv"), HasSubstr("expected columns: t_s, target_y_m")));
  }
}

}  // namespace
}  // namespace rowsim

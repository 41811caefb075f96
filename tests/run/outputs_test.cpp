// A run's CSV files write every number as printf's %.9g writes it, byte for
// byte: the special values (NaN of either sign, infinities, -0, subnormals)
// and a spread of ordinary ones.

#include "sim/run/outputs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "tests/support/temp_folder_test.hpp"

namespace rowsim::run {
namespace {

std::string printfText(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

class RunOutputs : public test::TempFolderTest {};

TEST_F(RunOutputs, NumbersAreWrittenAsPrintfWritesThem) {
  std::vector<double> values = {0.0,
                                -0.0,
                                std::numeric_limits<double>::quiet_NaN(),
                                -std::numeric_limits<double>::quiet_NaN(),
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(),
                                1e-5,
                                1e-4,
                                123456789.5,
                                999999999.5,
                                1e9,
                                0.1 + 0.2};
  std::mt19937_64 random(1);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 3000; ++i) {
    values.push_back(std::ldexp(unit(random), static_cast<int>(random() % 120) - 60));
  }
  std::vector<StationRow> stations;
  std::string expected = "distance_m,tractor_offset_m,implement_offset_m\n";
  for (std::size_t i = 0; i + 2 < values.size(); i += 3) {
    stations.push_back({values[i], 0.0, values[i + 1], values[i + 2]});
    expected += printfText(values[i]) + "," + printfText(values[i + 1]) + "," +
                printfText(values[i + 2]) + "\n";
  }
  const std::filesystem::path file = dir_ / "stations.csv";
  writeStationsCsv(stations, file);
  std::ifstream in(file, std::ios::binary);
  const std::string written{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_EQ(written, expected);
}

}  // namespace
}  // namespace rowsim::run

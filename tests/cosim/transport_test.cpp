// Whole runs through every transport: summary.json says which ran and who
// answered; the C client (rowguide through the protocol) gives the same
// bytes; the Python reference controller, written from the protocol and
// the algorithm's description alone, agrees with rowguide in closed loop,
// over stdin/stdout and over TCP; a slow controller is legal in lockstep;
// --realtime paces the run and reports late replies.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "run_comparison.hpp"
#include "sim/process/child_process.hpp"

namespace rowsim::test {
namespace {

const std::string kShortField = "run --set tractor.run_length_m=4 --seed 7 --quiet --no-report";

std::string pythonClient() {
  return "python3 " + std::string(ROWSIM_SOURCE_DIR) +
         "/controller/clients/python/rowguide_client.py";
}

std::string scenarioFile(const std::string& name) {
  return std::string(ROWSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

// One column of a CSV file as numbers.
std::vector<double> column(const std::filesystem::path& file, const std::string& name) {
  std::istringstream lines(readFile(file));
  std::string line;
  std::getline(lines, line);
  std::vector<std::string> header;
  std::istringstream cells(line);
  for (std::string cell; std::getline(cells, cell, ',');) header.push_back(cell);
  const auto index = std::find(header.begin(), header.end(), name) - header.begin();
  EXPECT_LT(static_cast<std::size_t>(index), header.size()) << name << " in " << file;
  std::vector<double> values;
  while (std::getline(lines, line)) {
    std::istringstream row(line);
    std::string cell;
    for (long i = 0; i <= index; ++i) std::getline(row, cell, ',');
    values.push_back(cell.empty() ? NAN : std::stod(cell));
  }
  return values;
}

// The Python reference against rowguide. Two implementations may differ in
// the last bits of a floating-point result, and a face whose detection then
// flips lets the closed loop wander apart. Stated tolerance: the position
// metrics within 0.5 mm, the found fraction within 0.01, and at least 95 %
// of the faces with the same voltage to 1e-9 V. (On x86-64 with glibc the
// two agree bit for bit, which the test reports.)
void expectAgreesWithRowguide(const std::filesystem::path& rowguide,
                              const std::filesystem::path& python) {
  const nlohmann::json a = readJson(rowguide / "summary.json")["metrics"];
  const nlohmann::json b = readJson(python / "summary.json")["metrics"];
  for (const char* metric :
       {"implement_rms_mm", "implement_max_mm", "tractor_rms_mm", "detection_rms_mm"}) {
    EXPECT_NEAR(b[metric].get<double>(), a[metric].get<double>(), 0.5) << metric;
  }
  EXPECT_NEAR(b["detection_found_fraction"].get<double>(),
              a["detection_found_fraction"].get<double>(), 0.01);
  const std::vector<double> va = column(rowguide / "faces.csv", "voltage_v");
  const std::vector<double> vb = column(python / "faces.csv", "voltage_v");
  ASSERT_EQ(va.size(), vb.size());
  std::size_t same = 0;
  for (std::size_t i = 0; i < va.size(); ++i) same += std::abs(va[i] - vb[i]) <= 1e-9 ? 1 : 0;
  EXPECT_GE(static_cast<double>(same), 0.95 * static_cast<double>(va.size()));
  const bool identical = readFile(rowguide / "faces.csv") == readFile(python / "faces.csv") &&
                         readFile(rowguide / "trace.csv") == readFile(python / "trace.csv");
  std::printf(
      "python reference vs rowguide: %zu of %zu faces agree to 1e-9 V; faces.csv and "
      "trace.csv %s\n",
      same, va.size(), identical ? "identical, bit for bit" : "differ");
}

TEST(CosimTransports, SummaryRecordsTheTransportAndTheHandshake) {
  const auto in_process = freshDir("summary_in_process");
  const auto isolated = freshDir("summary_isolate");
  const auto executed = freshDir("summary_exec");
  ASSERT_EQ(runRowsim(kShortField + " --out " + in_process.string()).exit_code, 0);
  ASSERT_EQ(runRowsim(kShortField + " --controller isolate:" + ROWGUIDE_SHARED + " --out " +
                      isolated.string())
                .exit_code,
            0);
  ASSERT_EQ(runRowsim(kShortField + " --controller " + quoted("exec:" + pythonClient()) +
                      " --out " + executed.string())
                .exit_code,
            0);
  const nlohmann::json a = readJson(in_process / "summary.json")["controller"];
  EXPECT_EQ(a["transport"], "in-process");
  EXPECT_EQ(a["library"], "built-in rowguide");
  EXPECT_EQ(a["abi_version"], 1);
  EXPECT_GT(a["timing"]["faces"].get<int>(), 50);
  EXPECT_EQ(a["timing"]["late_faces"], 0);
  EXPECT_EQ(a["realtime"], false);
  const nlohmann::json b = readJson(isolated / "summary.json")["controller"];
  EXPECT_EQ(b["transport"], "isolate");
  EXPECT_EQ(b["library"], ROWGUIDE_SHARED);
  EXPECT_EQ(b["protocol_version"], 1);
  EXPECT_EQ(b["name"], std::string("rowguide-host 1.0.0: ") + ROWGUIDE_SHARED);
  EXPECT_EQ(b["config"], a["config"]);
  EXPECT_EQ(b["timing"]["faces"], a["timing"]["faces"]);
  const nlohmann::json c = readJson(executed / "summary.json")["controller"];
  EXPECT_EQ(c["transport"], "exec");
  EXPECT_EQ(c["command"], pythonClient());
  EXPECT_EQ(c["argv"].size(), 2u);
  EXPECT_EQ(c["protocol_version"], 1);
  EXPECT_EQ(c["name"].get<std::string>().rfind("rowguide reference controller (Python ", 0), 0u);
  expectSameRun(in_process, isolated);
}

TEST(CosimTransports, TheCClientGivesTheSameRun) {
  const auto in_process = freshDir("c_client_reference");
  const auto client = freshDir("c_client");
  ASSERT_EQ(runRowsim(kShortField + " --out " + in_process.string()).exit_code, 0);
  const CommandResult r = runRowsim(kShortField + " --controller exec:" + ROWGUIDE_C_CLIENT +
                                    " --out " + client.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expectSameRun(in_process, client);
}

TEST(CosimTransports, ThePythonReferenceAgreesWithRowguideOnSoybeanRows) {
  const auto rowguide = freshDir("python_soybean_rowguide");
  const auto python = freshDir("python_soybean_python");
  const std::string run = "run " + scenarioFile("field/soybean_1.0") + " --quiet --no-report";
  ASSERT_EQ(runRowsim(run + " --out " + rowguide.string()).exit_code, 0);
  const CommandResult r = runRowsim(run + " --controller " + quoted("exec:" + pythonClient()) +
                                    " --out " + python.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expectAgreesWithRowguide(rowguide, python);
}

TEST(CosimTransports, ThePythonReferenceAgreesWithRowguideOnTheGroove) {
  const auto rowguide = freshDir("python_groove_rowguide");
  const auto python = freshDir("python_groove_python");
  const std::string run = "run " + scenarioFile("field/line_marker_1.0") + " --quiet --no-report";
  ASSERT_EQ(runRowsim(run + " --out " + rowguide.string()).exit_code, 0);
  const CommandResult r = runRowsim(run + " --controller " + quoted("exec:" + pythonClient()) +
                                    " --out " + python.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expectAgreesWithRowguide(rowguide, python);
}

// The test starts the controller listening on 127.0.0.1 (port 0: the
// system picks one, the controller prints it), then rowsim connects.
TEST(CosimTransports, AControllerListeningOnTcpIsReachedWithConnect) {
  ChildProcess controller(
      {"python3", std::string(ROWSIM_SOURCE_DIR) + "/controller/clients/python/rowguide_client.py",
       "--listen", "127.0.0.1:0"},
      "[tcp controller] ");
  std::string line;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (line.find('\n') == std::string::npos) {
    std::uint8_t buffer[128];
    const ReadResult r = controller.readSome(buffer, sizeof buffer, deadline);
    ASSERT_EQ(r.status, StreamStatus::kOk) << "the controller did not say where it listens";
    line.append(reinterpret_cast<char*>(buffer), r.bytes);
  }
  const std::string prefix = "listening on 127.0.0.1:";
  ASSERT_EQ(line.rfind(prefix, 0), 0u) << line;
  const std::string port = line.substr(prefix.size(), line.find('\n') - prefix.size());

  const auto rowguide = freshDir("tcp_rowguide");
  const auto tcp = freshDir("tcp_python");
  ASSERT_EQ(runRowsim(kShortField + " --out " + rowguide.string()).exit_code, 0);
  const CommandResult r =
      runRowsim(kShortField + " --controller connect:127.0.0.1:" + port + " --out " + tcp.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json summary = readJson(tcp / "summary.json")["controller"];
  EXPECT_EQ(summary["transport"], "connect");
  EXPECT_EQ(summary["address"], "127.0.0.1:" + port);
  EXPECT_EQ(summary["protocol_version"], 1);
  expectAgreesWithRowguide(rowguide, tcp);
  controller.close(std::chrono::milliseconds(5000));
  ASSERT_TRUE(controller.poll());
  EXPECT_EQ(controller.poll()->describe(), "exited with status 0") << "it served one run and ended";
}

std::string rigStep() {
  return "run " + scenarioFile("indoor/step_base") +
         " --set rig.duration_s=1.5 --quiet --no-report";
}

TEST(CosimTransports, ASlowControllerIsLegalInLockstep) {
  const auto out = freshDir("slow_lockstep");
  const std::string slow =
      "exec:python3 " + std::string(COSIM_TEST_DIR) + "/fault_controller.py --fault slow";
  const CommandResult r =
      runRowsim(rigStep() + " --set controller.reply_timeout_s=1 --controller " + quoted(slow) +
                " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json timing = readJson(out / "summary.json")["controller"]["timing"];
  EXPECT_EQ(timing["late_faces"], timing["faces"]) << "0.1 s per reply, over the 71 ms face period";
  EXPECT_GE(timing["round_trip_mean_us"].get<double>(), 1e5);
  EXPECT_EQ(r.output.find("over its budget"), std::string::npos)
      << "reported live only in realtime";
}

TEST(CosimTransports, RealtimePacesTheRunToTheWallClockAndReportsLateReplies) {
  const auto paced = freshDir("realtime_paced");
  const CommandResult r = runRowsim(rigStep() + " --realtime --out " + paced.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json summary = readJson(paced / "summary.json");
  EXPECT_EQ(summary["controller"]["realtime"], true);
  EXPECT_EQ(summary["scenario"]["sim"]["realtime"], true);
  // Paced from the first face on: the 1.5 s run takes about 1.5 s of wall time.
  EXPECT_GT(summary["metrics"]["wall_time_s"].get<double>(), 1.2);
  EXPECT_LT(summary["metrics"]["real_time_factor"].get<double>(), 1.25);

  const auto late = freshDir("realtime_late");
  const std::string slow =
      "exec:python3 " + std::string(COSIM_TEST_DIR) + "/fault_controller.py --fault slow";
  const CommandResult s =
      runRowsim(rigStep() + " --realtime --controller " + quoted(slow) + " --out " + late.string());
  ASSERT_EQ(s.exit_code, 0) << s.output;
  EXPECT_NE(
      s.output.find("rowsim: realtime: controller 'exec:" + slow.substr(5) + "' at face 0 (t = "),
      std::string::npos)
      << s.output;
  EXPECT_NE(s.output.find("over its budget of 71.4 ms (the face period)"), std::string::npos);
  const nlohmann::json timing = readJson(late / "summary.json")["controller"]["timing"];
  EXPECT_GT(timing["late_faces"].get<int>(), 10);
  EXPECT_EQ(timing["late"].size(), timing["late_faces"].get<std::size_t>());
  EXPECT_GE(timing["late"][0]["round_trip_us"].get<double>(), 1e5);
}

}  // namespace
}  // namespace rowsim::test

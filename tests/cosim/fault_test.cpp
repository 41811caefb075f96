// A controller behind isolate: or exec: that crashes, hangs, exits, closes
// its pipe, sends garbage, an out-of-order, short or non-finite reply, or
// speaks another protocol version ends the run with exit 2 and one message
// naming the controller, the face and what happened; no output folder
// appears, and the child is gone (killed and reaped, never orphaned), also
// when rowsim itself is interrupted.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "run_comparison.hpp"
#include "sim/process/child_process.hpp"

namespace rowsim::test {
namespace {

// A rig step of 1.5 s (21 faces) without expectations: quick, and the
// faults strike at face 3, 0.24 s in. Replies are due within 1 s.
std::string shortRun() {
  return "run " + std::string(ROWSIM_SOURCE_DIR) +
         "/scenarios/indoor/step_base.yaml --set rig.duration_s=1.5 "
         "--set controller.reply_timeout_s=1 --quiet --no-report";
}

std::string plugin(const std::string& fault) {
  return std::string(FAULT_PLUGIN_DIR) + "/libfault_plugin_" + fault + ".so";
}

std::string script(const std::string& fault, const std::string& pid_file = "") {
  return "python3 " + std::string(COSIM_TEST_DIR) + "/fault_controller.py --fault " + fault +
         (pid_file.empty() ? "" : " --pid-file " + pid_file);
}

bool processExists(pid_t pid) { return ::kill(pid, 0) == 0 || errno != ESRCH; }

struct Fault {
  const char* name;
  std::string controller;             // --controller
  std::vector<std::string> expected;  // in the output, in this order
};

// How rowguide-host ends when its plugin dereferences null: by SIGSEGV, or,
// in a sanitizer build, by AddressSanitizer's report and its exit status 1.
#ifdef ROWSIM_SANITIZED
constexpr const char* kSegfaultEnd = "the process exited with status 1";
#else
constexpr const char* kSegfaultEnd = "the process was killed by signal 11 (Segmentation fault)";
#endif

std::vector<Fault> faults() {
  const std::string face3 = "at face 3 (t = 0.315902 s): ";
  return {
      {"plugin_segfault",
       "isolate:" + plugin("segfault"),
       {"controller 'isolate:" + plugin("segfault") + "' " + face3 +
        "ended the stream before it replied: " + kSegfaultEnd}},
      {"plugin_abort",
       "isolate:" + plugin("abort"),
       {face3 +
        "ended the stream before it replied: the process was killed by signal 6 (Aborted)"}},
      {"plugin_hang",
       "isolate:" + plugin("hang"),
       {face3 + "no reply within 1 s (controller.reply_timeout_s)"}},
      {"plugin_exit",
       "isolate:" + plugin("exit"),
       {face3 + "ended the stream before it replied: the process exited with status 0"}},
      {"plugin_nan",
       "isolate:" + plugin("nan"),
       {face3 + "sent a non-finite value: voltage_v = nan"}},
      {"script_crash",
       "exec:" + script("crash"),
       {"[controller] RuntimeError: the fault controller crashes at face 3 on purpose",
        "controller 'exec:" + script("crash") + "' " + face3 +
            "ended the stream before it replied: the process exited with status 1"}},
      {"script_hang",
       "exec:" + script("hang"),
       {face3 + "no reply within 1 s (controller.reply_timeout_s)"}},
      {"script_exit",
       "exec:" + script("exit"),
       {face3 + "ended the stream before it replied: the process exited with status 0"}},
      {"script_close",
       "exec:" + script("close"),
       {face3 + "ended the stream before it replied: the process closed its stdout and is still "
                "running"}},
      {"script_garbage",
       "exec:" + script("garbage"),
       {face3 + "sent a malformed message: a frame length of 1936287860 bytes exceeds the limit of "
                "67108864 (not a protocol message?)"}},
      {"script_out_of_order",
       "exec:" + script("out_of_order"),
       {face3 + "sent a reply out of order: the command for face 4 where face 3's was due"}},
      {"script_nan", "exec:" + script("nan"), {face3 + "sent a non-finite value: voltage_v = nan"}},
      {"script_short",
       "exec:" + script("short"),
       {face3 + "sent a malformed message: command: the payload of 20 bytes ends before its "
                "fields do"}},
      {"script_bad_version",
       "exec:" + script("bad_version"),
       {"during the handshake: sent a malformed message: welcome: protocol version 2 is not "
        "supported; this side speaks version 1"}},
      {"script_refuses",
       "exec:" + script("refuse"),
       {"during the handshake: reported an error: this controller refuses every configuration"}},
      {"not_a_protocol_peer",
       "exec:cat",
       {"controller 'exec:cat' during the handshake: sent a malformed message: expected a welcome "
        "message, got a hello message"}},
      {"refused_configuration",
       "isolate:",
       {"controller 'isolate:built-in rowguide' during the handshake: reported an error: the "
        "controller refused its configuration '",
        "': unknown key 'bogus'"}},
      {"missing_plugin",
       "isolate:/nonexistent/libcontroller.so",
       {"rowsim: /nonexistent/libcontroller.so: controller plugin not found"}},
      {"missing_program",
       "exec:rowsim-no-such-controller --flag",
       {"rowsim: controller 'exec:rowsim-no-such-controller --flag': cannot start "
        "'rowsim-no-such-controller': no executable of that name on PATH"}},
      {"unterminated_quote",
       "exec:python3 'client.py",
       {"controller.command: unterminated single quote in 'python3 'client.py'"}},
      {"bad_address", "connect:127.0.0.1", {"controller.address: '127.0.0.1': expected HOST:PORT"}},
  };
}

// Names the case in test listings.
void PrintTo(const Fault& fault, std::ostream* out) { *out << fault.name; }

class FaultTest : public ::testing::TestWithParam<Fault> {};

TEST_P(FaultTest, EndsTheRunWithExit2AndAMessageNamingIt) {
  const Fault& fault = GetParam();
  const auto out = freshDir(std::string("fault_") + fault.name);
  const std::string extra =
      std::string(fault.name) == "refused_configuration" ? " --set controller.extra=bogus=1" : "";
  const auto started = std::chrono::steady_clock::now();
  const CommandResult r = runRowsim(shortRun() + extra + " --controller " +
                                    quoted(fault.controller) + " --out " + out.string());
  const double took_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_EQ(r.exit_code, 2) << r.output;
  std::size_t at = 0;
  for (const std::string& part : fault.expected) {
    const std::size_t found = r.output.find(part, at);
    EXPECT_NE(found, std::string::npos) << "missing: " << part << "\nin:\n" << r.output;
    if (found != std::string::npos) at = found + part.size();
  }
  EXPECT_FALSE(std::filesystem::exists(out)) << "a failed run leaves no output folder";
  EXPECT_LT(took_s, 20.0) << "bounded by the 1 s reply timeout, not by the fault";
}

INSTANTIATE_TEST_SUITE_P(Cosim, FaultTest, ::testing::ValuesIn(faults()),
                         [](const auto& info) { return std::string(info.param.name); });

// The child's process id, written by fault_controller.py --pid-file.
pid_t readPid(const std::filesystem::path& file) {
  std::ifstream in(file);
  pid_t pid = 0;
  in >> pid;
  return pid;
}

TEST(CosimFaults, AChildThatIsStillRunningIsKilledAndReaped) {
  for (const char* fault : {"hang", "close"}) {
    const auto out = freshDir(std::string("reaped_") + fault);
    const auto pid_file = freshDir(std::string("reaped_") + fault + ".pid");
    const CommandResult r =
        runRowsim(shortRun() + " --controller " +
                  quoted("exec:" + script(fault, pid_file.string())) + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    const pid_t pid = readPid(pid_file);
    ASSERT_GT(pid, 0) << fault;
    EXPECT_FALSE(processExists(pid)) << fault << ": the controller process " << pid << " lives on";
  }
}

// SIGINT and SIGTERM to rowsim while its controller hangs: rowsim ends
// with 128 + the signal within a wait slice, the controller with it.
TEST(CosimFaults, AnInterruptedRunEndsItsControllerToo) {
  for (const int signal_number : {SIGINT, SIGTERM}) {
    const std::string tag = signal_number == SIGINT ? "sigint" : "sigterm";
    const auto out = freshDir("interrupted_" + tag);
    const auto pid_file = freshDir("interrupted_" + tag + ".pid");
    std::vector<std::string> argv{
        ROWSIM_EXE,
        "run",
        std::string(ROWSIM_SOURCE_DIR) + "/scenarios/indoor/step_base.yaml",
        "--quiet",
        "--no-report",
        "--set",
        "controller.reply_timeout_s=60",
        "--controller",
        "exec:" + script("hang", pid_file.string()),
        "--out",
        out.string()};
    ChildProcess rowsim(argv, "[rowsim] ");
    // Wait until the controller runs and rowsim waits for its reply at face 3.
    for (int i = 0; i < 200 && readPid(pid_file) <= 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    const pid_t controller = readPid(pid_file);
    ASSERT_GT(controller, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    const auto sent = std::chrono::steady_clock::now();
    ::kill(rowsim.pid(), signal_number);
    std::uint8_t byte;
    while (rowsim.readSome(&byte, 1, sent + std::chrono::seconds(10)).status == StreamStatus::kOk) {
    }
    rowsim.close(std::chrono::milliseconds(10000));
    const double took_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
    ASSERT_TRUE(rowsim.poll());
    EXPECT_EQ(rowsim.poll()->describe(),
              "exited with status " + std::to_string(128 + signal_number));
    EXPECT_LT(took_s, 3.0);
    EXPECT_FALSE(processExists(controller)) << tag;
    EXPECT_FALSE(std::filesystem::exists(out)) << tag;
  }
}

}  // namespace
}  // namespace rowsim::test

#include "sim/app/engines/case_runner.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "sim/app/engines/case_inputs.hpp"
#include "sim/app/files/output_folder.hpp"
#include "sim/app/pipeline/run_pipeline.hpp"
#include "sim/os/forked_copy.hpp"
#include "sim/os/interrupt.hpp"
#include "sim/os/interruptible_wait.hpp"
#include "sim/os/malloc_tunables.hpp"

#ifdef ROWSIM_SANITIZED
#include <sanitizer/lsan_interface.h>
#endif

namespace rowsim::app {
std::filesystem::path selfExecutable() {
  std::error_code ec;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the rowsim executable: " + ec.message());
  return path;
}

namespace {

// What a forked copy of the runner enters (startCasesThrough); null: none.
CommandLine g_command_line = nullptr;

// Whether the next case starts as a forked copy of this process (else it
// execs rowsim): a command line is registered, nothing runs beside this
// thread, and ROWSIM_CASE_START does not ask for exec.
bool startsAsForkedCopy() {
  if (g_command_line == nullptr) return false;
  const char* start = std::getenv("ROWSIM_CASE_START");
  if (start != nullptr && std::string(start) == "exec") return false;
  return isSingleThreaded();
}

// In the forked copy: the case's command line, then its end, as main's
// would be (standard output flushed by the command line, every other stream
// here) without the runner's own exit handlers and destructors.
[[noreturn]] void runForkedCase(std::vector<char*>& argv) {
  closeCloseOnExecDescriptors();
  const int code = g_command_line(static_cast<int>(argv.size()) - 1, argv.data());
  std::fflush(nullptr);
#ifdef ROWSIM_SANITIZED
  __lsan_do_leak_check();  // as at an exec'd run's exit: a leak fails the case
#endif
  ::_exit(code);
}

// threads: what the case may use (rowsim run --threads).
pid_t launch(const std::filesystem::path& exe, const Case& c, const std::filesystem::path& log,
             int threads) {
  std::vector<std::string> args{
      exe.string(),   "run",     c.scenario.string(), "--out",
      c.out.string(), "--quiet", "--threads",         std::to_string(threads)};
  if (!c.report) args.push_back("--no-report");
  if (c.summary_only) args.push_back("--summary-only");
  if (!c.origin.empty()) {
    args.push_back("--scenario-origin");
    args.push_back(c.origin.string());
  }
  for (const auto& s : c.sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const bool forked_copy = startsAsForkedCopy();
  // An exec'd case: with rowsim's malloc tunables in place, so it starts
  // once. A forked copy inherits this process's environment and tunables.
  std::vector<std::string> environment;
  std::vector<char*> envp;
  if (forked_copy) {
    std::cout.flush();
    std::fflush(nullptr);  // nothing buffered is written twice
  } else {
    environment = environmentForRowsimChild();
    for (auto& e : environment) envp.push_back(e.data());
    envp.push_back(nullptr);
  }
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    // Its own process group: a terminal's Ctrl-C reaches the sweep alone,
    // which forwards it to each case and its children (ffmpeg, gnuplot).
    ::setpgid(0, 0);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDERR_FILENO);
      ::dup2(fd, STDOUT_FILENO);
      ::close(fd);
    }
    if (forked_copy) runForkedCase(argv);
    ::execve(argv[0], argv.data(), envp.data());
    // Into the case's log (async-signal-safe calls only, after fork).
    const char* reason = std::strerror(errno);
    const char* lead = "cannot start ";
    [[maybe_unused]] ssize_t w = ::write(STDERR_FILENO, lead, std::strlen(lead));
    w = ::write(STDERR_FILENO, argv[0], std::strlen(argv[0]));
    w = ::write(STDERR_FILENO, ": ", 2);
    w = ::write(STDERR_FILENO, reason, std::strlen(reason));
    w = ::write(STDERR_FILENO, "\n", 1);
    _exit(127);
  }
  ::setpgid(pid, pid);  // also here, so the group exists before any signal is forwarded
  return pid;
}

// Forwards a signal to every running case's process group, waits for them
// (killing those still alive after a grace period) and reaps them; their
// partial folders lie inside the caller's staging folder.
void stopCases(const std::map<pid_t, std::size_t>& running, int signal_number) {
  for (const auto& [pid, index] : running) ::kill(-pid, signal_number);
  constexpr auto kGrace = std::chrono::seconds(10);  // a case stops within one step
  const auto deadline = std::chrono::steady_clock::now() + kGrace;
  std::size_t left = running.size();
  while (left > 0) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      if (running.count(pid)) --left;
      continue;
    }
    if (pid < 0 && errno == ECHILD) break;
    if (std::chrono::steady_clock::now() > deadline) {
      for (const auto& [p, index] : running) ::kill(-p, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// The running cases' pidfds, each readable once its case has ended: the
// runner sleeps until a case ends instead of polling (a core idle for half
// a polling interval after every case).
class CaseEndings {
 public:
  CaseEndings() = default;
  ~CaseEndings() {
    for (const auto& [pid, fd] : fds_) ::close(fd);
  }
  CaseEndings(const CaseEndings&) = delete;
  CaseEndings& operator=(const CaseEndings&) = delete;

  // A kernel without pidfds (before Linux 5.3) leaves the case to the poll.
  void watch(pid_t pid) {
    // Through syscall(2): glibc 2.36's <sys/pidfd.h> declares pidfd_open
    // without C linkage, so C++ cannot link it.
    const int fd = static_cast<int>(::syscall(SYS_pidfd_open, pid, 0));
    if (fd >= 0) fds_[pid] = fd;
  }
  void forget(pid_t pid) {
    if (const auto it = fds_.find(pid); it != fds_.end()) {
      ::close(it->second);
      fds_.erase(it);
    }
  }
  // Returns when a watched case has ended, a signal came (EINTR: no
  // SA_RESTART on SIGINT, SIGTERM, SIGHUP), or `slice` passed.
  void waitForOne(std::chrono::milliseconds slice) const {
    std::vector<pollfd> polled;
    for (const auto& [pid, fd] : fds_) polled.push_back({fd, POLLIN, 0});
    ::poll(polled.data(), polled.size(), static_cast<int>(slice.count()));
  }
  // Whether every running case is watched (else the runner polls often).
  bool watchesAll(std::size_t running) const { return fds_.size() == running; }

 private:
  std::map<pid_t, int> fds_;
};

std::string describeExit(int status) {
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + strsignal(WTERMSIG(status));
  return "exit code " + std::to_string(WEXITSTATUS(status));
}

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

void startCasesThrough(CommandLine command_line) { g_command_line = command_line; }

CaseResult finishedCase(const Case& c, int exit_code, std::string log) {
  CaseResult r;
  r.exit_code = exit_code;
  r.log = std::move(log);
  const auto summary = c.out / "summary.json";
  if (r.exit_code >= 0 && r.exit_code <= 1 && std::filesystem::exists(summary)) {
    r.summary = nlohmann::json::parse(readFile(summary), nullptr, false);
  }
  return r;
}

int caseThreads(int jobs) { return jobs > 1 ? 1 : defaultRunThreads(); }

std::vector<CaseResult> runCases(const std::vector<Case>& cases, int jobs, int threads,
                                 bool quiet) {
  const std::filesystem::path exe = selfExecutable();
  if (startsAsForkedCopy()) readCaseInputs(cases);
  std::vector<CaseResult> results(cases.size());
  std::map<pid_t, std::size_t> running;
  CaseEndings endings;
  std::size_t next = 0;
  std::size_t done = 0;
  const bool show = !quiet && ::isatty(STDERR_FILENO) == 1;
  auto logOf = [&](std::size_t i) {
    return cases[i].out.parent_path() / ("." + cases[i].out.filename().string() + ".log");
  };
  // Starts cases until `jobs` run.
  const auto fill = [&] {
    while (next < cases.size() && static_cast<int>(running.size()) < std::max(jobs, 1)) {
      std::filesystem::create_directories(cases[next].out.parent_path());
      const pid_t pid = launch(exe, cases[next], logOf(next), threads);
      running[pid] = next;
      endings.watch(pid);
      ++next;
    }
  };
  while (done < cases.size()) {
    if (const int signal_number = interruptSignal()) {
      stopCases(running, signal_number);
      throw Interrupted(signal_number);
    }
    fill();
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid == 0 || (pid < 0 && errno == EINTR)) {
      // A signal is noticed within a slice: 100 ms while every case's end
      // wakes the wait, else 10 ms.
      endings.waitForOne(endings.watchesAll(running.size()) ? kWaitSlice
                                                            : std::chrono::milliseconds(10));
      continue;
    }
    if (pid < 0) throw std::runtime_error(std::string("waitpid failed: ") + std::strerror(errno));
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t i = it->second;
    running.erase(it);
    endings.forget(pid);
    // The next case starts before this one's results are read: its CPU
    // would otherwise wait on the runner's reading (a few ms a case).
    if (interruptSignal() == 0) fill();
    std::string log = readFile(logOf(i));
    if (log.find_first_not_of(" \n") == std::string::npos) {
      log = "the case printed nothing and ended with " + describeExit(status) + "\n";
    }
    std::filesystem::remove(logOf(i));
    OutputFolder::removeStalePartials(cases[i].out);  // a crashed case's staging folder
    CaseResult& r = results[i];
    r = finishedCase(cases[i], WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status),
                     std::move(log));
    ++done;
    if (show) {
      std::fprintf(stderr, "[%zu/%zu] %s %s\n", done, cases.size(), cases[i].label.c_str(),
                   r.exit_code == 0 ? "ok" : (r.exit_code == 1 ? "expectation failed" : "FAILED"));
    }
  }
  return results;
}

}  // namespace rowsim::app

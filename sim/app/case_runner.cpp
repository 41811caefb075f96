#include "sim/app/case_runner.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace rowsim::app {
namespace {

std::filesystem::path selfExecutable() {
  std::error_code ec;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the rowsim executable: " + ec.message());
  return path;
}

pid_t launch(const std::filesystem::path& exe, const Case& c, const std::filesystem::path& log) {
  std::vector<std::string> args{exe.string(), "run", c.scenario.string(), "--out", c.out.string(),
                                "--quiet"};
  if (!c.report) args.push_back("--no-report");
  for (const auto& s : c.sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDERR_FILENO);
      ::dup2(fd, STDOUT_FILENO);
      ::close(fd);
    }
    ::execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::vector<CaseResult> runCases(const std::vector<Case>& cases, int jobs, bool quiet) {
  const std::filesystem::path exe = selfExecutable();
  std::vector<CaseResult> results(cases.size());
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  std::size_t done = 0;
  const bool show = !quiet && ::isatty(STDERR_FILENO) == 1;
  auto logOf = [&](std::size_t i) {
    return cases[i].out.parent_path() / ("." + cases[i].out.filename().string() + ".log");
  };
  while (done < cases.size()) {
    while (next < cases.size() && static_cast<int>(running.size()) < std::max(jobs, 1)) {
      std::filesystem::create_directories(cases[next].out.parent_path());
      running[launch(exe, cases[next], logOf(next))] = next;
      ++next;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) throw std::runtime_error("waitpid failed");
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t i = it->second;
    running.erase(it);
    CaseResult& r = results[i];
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.log = readFile(logOf(i));
    std::filesystem::remove(logOf(i));
    const auto summary = cases[i].out / "summary.json";
    if (r.exit_code <= 1 && std::filesystem::exists(summary)) {
      r.summary = nlohmann::json::parse(readFile(summary), nullptr, false);
    }
    ++done;
    if (show) {
      std::fprintf(stderr, "[%zu/%zu] %s %s\n", done, cases.size(), cases[i].label.c_str(),
                   r.exit_code == 0 ? "ok" : (r.exit_code == 1 ? "expectation failed" : "FAILED"));
    }
  }
  return results;
}

}  // namespace rowsim::app

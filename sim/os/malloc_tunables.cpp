#include "sim/os/malloc_tunables.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

extern char** environ;

namespace rowsim {
namespace {

// Set only from rowsim's first start to its second: "unset", or "set:"
// followed by the caller's GLIBC_TUNABLES.
constexpr const char* kCallerTunablesVariable = "ROWSIM_CALLER_GLIBC_TUNABLES";
// The same for the caller's LD_BIND_NOW: the second start binds every
// symbol of every library at once (0.5 ms), so that a study's forked cases
// find them bound instead of each looking them up again.
constexpr const char* kCallerBindNowVariable = "ROWSIM_CALLER_LD_BIND_NOW";
constexpr const char* kUnsetMark = "unset";
constexpr const char* kSetMark = "set:";

// A sanitizer build allocates with the sanitizers' allocator, not glibc's.
#ifdef ROWSIM_SANITIZED
constexpr bool kMallocIsGlibcs = false;
#else
constexpr bool kMallocIsGlibcs = true;
#endif

// GLIBC_TUNABLES as this process started with it ("" when unset).
std::string& tunablesAtStart() {
  static std::string tunables;
  return tunables;
}

std::string callerMark(const char* value) {
  return value != nullptr ? std::string(kSetMark) + value : kUnsetMark;
}

void restoreCallerVariable(const char* name, const std::string& mark) {
  if (mark.rfind(kSetMark, 0) == 0) {
    ::setenv(name, mark.substr(std::strlen(kSetMark)).c_str(), 1);
  } else {
    ::unsetenv(name);
  }
}

// In the second start: the caller's LD_BIND_NOW back, where the first start
// set it.
void restoreCallerBindNow() {
  if (const char* mark = std::getenv(kCallerBindNowVariable)) {
    const std::string caller_mark = mark;
    ::unsetenv(kCallerBindNowVariable);
    restoreCallerVariable("LD_BIND_NOW", caller_mark);
  }
}

}  // namespace

std::optional<std::string> tunablesToStartWith(const char* caller_tunables) {
  if (caller_tunables == nullptr || *caller_tunables == '\0') return kRowsimMallocTunables;
  if (std::strstr(caller_tunables, "glibc.malloc.") != nullptr) return std::nullopt;
  return std::string(caller_tunables) + ":" + kRowsimMallocTunables;
}

bool commandStartsAgain(int argc, const char* const* argv) {
  if (argc < 2) return true;  // `rowsim` alone runs the built-in default
  const std::string command = argv[1];
  return command == "run" || command == "bench" || command == "sweep-case" || command == "sweep" ||
         command == "validate" || command == "tune";
}

std::string cannotStartAgain() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("TracerPid:", 0) == 0 && std::atol(line.c_str() + 10) != 0) {
      return "a debugger or tracer is attached";
    }
  }
  const char* preload = std::getenv("LD_PRELOAD");
  if (preload != nullptr && std::strstr(preload, "vgpreload") != nullptr) return "valgrind runs it";
  std::error_code error;
  const std::string exe = std::filesystem::read_symlink("/proc/self/exe", error).filename();
  if (error) return "no /proc/self/exe";
  if (exe.rfind("ld-linux", 0) == 0 || exe.rfind("ld.so", 0) == 0) {
    return "the dynamic loader runs it as a program";
  }
  return {};
}

void startWithMallocTunables(int argc, char** argv) {
  if (!kMallocIsGlibcs) return;
  const char* caller = std::getenv("GLIBC_TUNABLES");
  tunablesAtStart() = caller != nullptr ? caller : "";
  if (const char* mark = std::getenv(kCallerTunablesVariable)) {
    // The second start, or a case started with the tunables: glibc has
    // read them; the children get the caller's environment.
    const std::string caller_mark = mark;
    ::unsetenv(kCallerTunablesVariable);
    restoreCallerVariable("GLIBC_TUNABLES", caller_mark);
    restoreCallerBindNow();
    return;
  }
  if (!commandStartsAgain(argc, argv) || !cannotStartAgain().empty()) return;
  const std::optional<std::string> tuned = tunablesToStartWith(caller);
  if (!tuned) return;
  const std::string caller_mark = callerMark(caller);
  ::setenv(kCallerTunablesVariable, caller_mark.c_str(), 1);
  ::setenv("GLIBC_TUNABLES", tuned->c_str(), 1);
  ::setenv(kCallerBindNowVariable, callerMark(std::getenv("LD_BIND_NOW")).c_str(), 1);
  ::setenv("LD_BIND_NOW", "1", 1);
  ::execv("/proc/self/exe", argv);
  // No /proc, or the program is gone: carry on with glibc's defaults.
  ::unsetenv(kCallerTunablesVariable);
  restoreCallerVariable("GLIBC_TUNABLES", caller_mark);
  restoreCallerBindNow();
}

std::vector<std::string> environmentForRowsimChild() {
  std::vector<std::string> environment;
  const char* caller = std::getenv("GLIBC_TUNABLES");
  const std::optional<std::string> tuned =
      kMallocIsGlibcs ? tunablesToStartWith(caller) : std::nullopt;
  for (char** variable = environ; *variable != nullptr; ++variable) {
    const std::string entry = *variable;
    if (tuned && (entry.rfind("GLIBC_TUNABLES=", 0) == 0 ||
                  entry.rfind(std::string(kCallerTunablesVariable) + "=", 0) == 0)) {
      continue;
    }
    environment.push_back(entry);
  }
  if (!tuned) return environment;
  environment.push_back("GLIBC_TUNABLES=" + *tuned);
  environment.push_back(std::string(kCallerTunablesVariable) + "=" + callerMark(caller));
  return environment;
}

std::string mallocTunablesInEffect() {
  if (!kMallocIsGlibcs) return "none (a sanitizer build: the sanitizers' allocator)";
  if (tunablesAtStart().empty()) return "none (glibc's defaults)";
  return tunablesAtStart();
}

}  // namespace rowsim

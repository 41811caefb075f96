#include "sim/core/malloc_tunables.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace rowsim {
namespace {

// Set only from rowsim's first start to its second: "unset", or "set:"
// followed by the caller's GLIBC_TUNABLES.
constexpr const char* kCallerTunablesVariable = "ROWSIM_CALLER_GLIBC_TUNABLES";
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

void restoreCallerTunables(const std::string& mark) {
  if (mark.rfind(kSetMark, 0) == 0) {
    ::setenv("GLIBC_TUNABLES", mark.substr(std::strlen(kSetMark)).c_str(), 1);
  } else {
    ::unsetenv("GLIBC_TUNABLES");
  }
}

}  // namespace

std::optional<std::string> tunablesToStartWith(const char* caller_tunables) {
  if (caller_tunables == nullptr || *caller_tunables == '\0') return kRowsimMallocTunables;
  if (std::strstr(caller_tunables, "glibc.malloc.") != nullptr) return std::nullopt;
  return std::string(caller_tunables) + ":" + kRowsimMallocTunables;
}

void startWithMallocTunables(char** argv) {
  if (!kMallocIsGlibcs) return;
  const char* caller = std::getenv("GLIBC_TUNABLES");
  tunablesAtStart() = caller != nullptr ? caller : "";
  if (const char* mark = std::getenv(kCallerTunablesVariable)) {
    // The second start: glibc has read the tunables; the children get the
    // caller's environment.
    const std::string caller_mark = mark;
    ::unsetenv(kCallerTunablesVariable);
    restoreCallerTunables(caller_mark);
    return;
  }
  const std::optional<std::string> tuned = tunablesToStartWith(caller);
  if (!tuned) return;
  const std::string caller_mark = caller != nullptr ? std::string(kSetMark) + caller : kUnsetMark;
  ::setenv(kCallerTunablesVariable, caller_mark.c_str(), 1);
  ::setenv("GLIBC_TUNABLES", tuned->c_str(), 1);
  ::execv("/proc/self/exe", argv);
  // No /proc, or the program is gone: carry on with glibc's defaults.
  ::unsetenv(kCallerTunablesVariable);
  restoreCallerTunables(caller_mark);
}

std::string mallocTunablesInEffect() {
  if (!kMallocIsGlibcs) return "none (a sanitizer build: the sanitizers' allocator)";
  if (tunablesAtStart().empty()) return "none (glibc's defaults)";
  return tunablesAtStart();
}

}  // namespace rowsim

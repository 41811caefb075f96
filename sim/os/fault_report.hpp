#pragma once
// Last words for the ends no exception can catch. A crash (SIGSEGV, SIGBUS,
// SIGFPE, SIGILL, SIGABRT) prints one line naming what was running, then
// dies by the same signal; an exit() called while a run's results are still
// pending (by a controller plugin, say) prints one line and exits 2 instead
// of letting rowsim end "successfully" without results. The output folder
// is left staged, so nothing that looks complete remains.

#include <string>

namespace rowsim {

// Installs the crash handlers and the exit guard (once).
void installFaultReporters();

// Names what runs while it lives, e.g. "controller plugin lib.so (rg_step,
// face 12)"; the crash and exit reports quote it. Not nested: the innermost
// context replaces the outer one until it ends.
class FaultContext {
 public:
  explicit FaultContext(const std::string& what);
  ~FaultContext();
  FaultContext(const FaultContext&) = delete;
  FaultContext& operator=(const FaultContext&) = delete;
};

// While one lives, exit() means the results were never written.
class PendingResults {
 public:
  explicit PendingResults(const std::string& what);  // e.g. "run soybean_1.0"
  ~PendingResults();
  // The results are written (committed): from here on an exit or a crash
  // (a plugin's destructor) no longer means they are missing.
  void written();
  PendingResults(const PendingResults&) = delete;
  PendingResults& operator=(const PendingResults&) = delete;
};

}  // namespace rowsim

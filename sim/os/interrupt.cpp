#include "sim/os/interrupt.hpp"

#include <signal.h>

#include <atomic>
#include <cstring>

namespace rowsim {
namespace {

std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs a lock-free flag");

extern "C" void recordSignal(int signal_number) {
  int none = 0;
  g_signal.compare_exchange_strong(none, signal_number);
}

}  // namespace

Interrupted::Interrupted(int signal_number)
    : std::runtime_error(std::string("interrupted by ") + (signal_number == SIGINT    ? "SIGINT"
                                                           : signal_number == SIGTERM ? "SIGTERM"
                                                           : signal_number == SIGHUP
                                                               ? "SIGHUP"
                                                               : strsignal(signal_number))),
      signal_(signal_number) {}

void installInterruptHandlers() {
  static const bool installed = [] {
    struct sigaction action {};
    action.sa_handler = recordSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;  // no SA_RESTART: a blocking read returns EINTR and sees the flag
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    // A closed terminal or ssh session ends a run as SIGTERM does (its
    // staging folder removed, its cases stopped), unless the caller chose
    // to ignore hang-ups (nohup): that choice stays.
    struct sigaction hangup {};
    if (sigaction(SIGHUP, nullptr, &hangup) == 0 && hangup.sa_handler != SIG_IGN) {
      sigaction(SIGHUP, &action, nullptr);
    }
    return true;
  }();
  (void)installed;
}

int interruptSignal() { return g_signal.load(std::memory_order_relaxed); }

void throwIfInterrupted() {
  if (const int s = interruptSignal()) throw Interrupted(s);
}

}  // namespace rowsim

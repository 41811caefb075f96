#include "sim/os/fault_report.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace rowsim {
namespace {

// Fixed buffers, so that the handlers only read memory and call write(2).
constexpr std::size_t kTextSize = 512;
char g_context[kTextSize] = {0};
char g_pending[kTextSize] = {0};
std::atomic<bool> g_has_context{false};
std::atomic<bool> g_has_pending{false};

void copyText(char* buffer, const std::string& text) {
  const std::size_t n = std::min(text.size(), kTextSize - 1);
  std::memcpy(buffer, text.data(), n);
  buffer[n] = '\0';
}

void say(const char* text) {
  const std::size_t n = std::strlen(text);
  ssize_t ignored = ::write(STDERR_FILENO, text, n);
  (void)ignored;
}

extern "C" void reportCrash(int signal_number) {
  say("rowsim: crashed with ");
  say(signal_number == SIGSEGV  ? "SIGSEGV"
      : signal_number == SIGBUS ? "SIGBUS"
      : signal_number == SIGFPE ? "SIGFPE"
      : signal_number == SIGILL ? "SIGILL"
                                : "SIGABRT");
  if (g_has_context.load()) {
    say(" inside ");
    say(g_context);
  }
  if (g_has_pending.load()) {
    say(" during ");
    say(g_pending);
    say("; no results were written");
  }
  say("\n");
  // SA_RESETHAND restored the default action: die by the same signal.
  ::raise(signal_number);
}

extern "C" void guardExit() {
  if (!g_has_pending.load()) return;
  say("rowsim: exit() was called");
  if (g_has_context.load()) {
    say(" inside ");
    say(g_context);
  }
  say(" during ");
  say(g_pending);
  say(", before its results were written; no results\n");
  ::_exit(2);
}

}  // namespace

void installFaultReporters() {
  static const bool installed = [] {
    std::atexit(guardExit);
    std::at_quick_exit(guardExit);
#if !defined(ROWSIM_SANITIZED)
    // Under AddressSanitizer its own reports are better; elsewhere a crash
    // gets one line. The alternate stack lets a stack overflow report too.
    static char alternate_stack[64 * 1024];
    stack_t stack{};
    stack.ss_sp = alternate_stack;
    stack.ss_size = sizeof alternate_stack;
    sigaltstack(&stack, nullptr);
    struct sigaction action {};
    action.sa_handler = reportCrash;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND | SA_ONSTACK;
    for (int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) sigaction(s, &action, nullptr);
#endif
    return true;
  }();
  (void)installed;
}

FaultContext::FaultContext(const std::string& what) {
  g_has_context.store(false);
  copyText(g_context, what);
  g_has_context.store(true);
}

FaultContext::~FaultContext() { g_has_context.store(false); }

PendingResults::PendingResults(const std::string& what) {
  copyText(g_pending, what);
  g_has_pending.store(true);
}

PendingResults::~PendingResults() { g_has_pending.store(false); }

void PendingResults::written() { g_has_pending.store(false); }

}  // namespace rowsim

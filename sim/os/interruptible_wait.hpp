#pragma once
// Blocking waits that SIGINT/SIGTERM end promptly: they block in slices of
// at most kWaitSlice and call throwIfInterrupted() before each, and treat
// EINTR as "look at the flag and go on".

#include <chrono>

namespace rowsim {

using Deadline = std::chrono::steady_clock::time_point;

// The longest a wait blocks before it looks at the interrupt flag.
inline constexpr std::chrono::milliseconds kWaitSlice{100};

// Waits until `fd` is ready for the poll(2) `events`: true, or false when
// the deadline passes first. Throws Interrupted, or std::runtime_error if
// poll fails.
bool waitForFd(int fd, short events, Deadline deadline);

// Sleeps until the deadline. Throws Interrupted.
void sleepUntil(Deadline deadline);

}  // namespace rowsim

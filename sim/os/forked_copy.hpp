#pragma once
// A forked copy of this process that goes on as a new program would after
// exec: what it may do, and what exec would have done for it.

namespace rowsim {

// Whether this process runs one thread alone (/proc/self/task): only then
// may a forked copy go on running rowsim's code, since a fork copies the
// calling thread only, and a lock another thread held stays held forever
// in the copy. False where it cannot tell.
bool isSingleThreaded();

// In a forked copy: closes each file descriptor marked close-on-exec, as
// exec would have, so that the copy holds nothing of its parent's it was
// never meant to inherit (pidfds, the ends of its parent's pipes).
// Descriptors without the mark stay open, as across exec.
void closeCloseOnExecDescriptors();

}  // namespace rowsim

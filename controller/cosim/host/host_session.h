// One co-simulation session of rowguide-host: the handshake, a command for
// every scan, the goodbye, with the controller library doing the work.
#ifndef ROWGUIDE_HOST_HOST_SESSION_H
#define ROWGUIDE_HOST_HOST_SESSION_H

#include <string>

#include "controller_library.h"
#include "fd_channel.h"

namespace rowguide::host {

// Serves one simulator on `channel` until its goodbye (exit status 0) or
// the end of its input (0: the simulator went away, nothing to report).
// Anything the simulator must know (an unusable library, a refused
// configuration, a malformed message, a failed rg_step) is sent as an
// ERROR message and the session ends with status 1. `host_name` opens
// the name the WELCOME gives.
int serve_session(FdChannel& channel, const ControllerLibrary& library,
                  const std::string& host_name);

}  // namespace rowguide::host

#endif  // ROWGUIDE_HOST_HOST_SESSION_H

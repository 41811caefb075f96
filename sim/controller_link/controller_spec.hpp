#pragma once
// `--controller SPEC`: which controller, and how rowsim reaches it.
//   LIB.so              in-process: the library loaded into rowsim (dlopen)
//   isolate:LIB.so      the library hosted in a rowguide-host child process
//   isolate:            the built-in rowguide in a rowguide-host child
//   exec:COMMAND        COMMAND started by rowsim, protocol on its stdin/stdout
//   connect:HOST:PORT   a controller already listening on TCP
// A spec sets the scenario's keys controller.transport and controller.library,
// controller.command or controller.address (docs/cosim-protocol.md).

#include <string>

#include "sim/scenario/scenario.hpp"

namespace rowsim::controller_link {

// Applies a spec to the controller keys; library paths become absolute
// (relative to the working directory). Throws InputError naming --controller.
void applyControllerSpec(scenario::ControllerParams& controller, const std::string& spec);

// The controller as a spec names it, for messages: "built-in rowguide",
// "/abs/lib.so", "isolate:/abs/lib.so", "exec:python3 client.py", ...
std::string controllerName(const scenario::ControllerParams& controller);

}  // namespace rowsim::controller_link

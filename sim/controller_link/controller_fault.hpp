#pragma once
// A controller that broke a run: its process crashed, exited or closed the
// stream, it sent a malformed, out-of-order or non-finite reply, reported an
// error, or took longer than controller.reply_timeout_s. The message names
// the controller, when (the handshake, the face and its time, the goodbye)
// and what happened; rowsim exits 2 with it and writes no results.

#include <stdexcept>
#include <string>

namespace rowsim::controller_link {

class ControllerFault : public std::runtime_error {
 public:
  // controller: as --controller names it; when: e.g. "at face 12 (t = 0.8571 s)".
  ControllerFault(const std::string& controller, const std::string& when, const std::string& what)
      : std::runtime_error("controller '" + controller + "' " + when + ": " + what) {}
};

}  // namespace rowsim::controller_link

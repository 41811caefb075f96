#pragma once
// The version rowsim writes into what it makes (summary.json's
// rowsim_version, an output folder's proof file) and prints for --version.

#include <string>

namespace rowsim::app {

// "0.1.0+<git describe>" as the build found it.
std::string rowsimVersion();

}  // namespace rowsim::app

#include "sim/app/files/version.hpp"

#ifndef ROWSIM_VERSION
#error "ROWSIM_VERSION must be defined by the build"
#endif

namespace rowsim::app {

std::string rowsimVersion() { return ROWSIM_VERSION; }

}  // namespace rowsim::app

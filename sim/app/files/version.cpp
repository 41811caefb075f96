#include "sim/app/files/version.hpp"

#include "rowsim_version.hpp"  // generated at build time: ROWSIM_VERSION

namespace rowsim::app {

std::string rowsimVersion() { return ROWSIM_VERSION; }

}  // namespace rowsim::app

#pragma once
// The controller link a scenario asks for (controller.transport and
// controller.library / command / address, reply timeout, sim.realtime).

#include <memory>
#include <string>

#include "sim/controller_link/controller_link.hpp"
#include "sim/scenario/scenario.hpp"

namespace rowsim::controller_link {

// The link settings the scenario gives any controller: its name, the face
// period, the timeouts, sim.realtime.
LinkSettings linkSettings(const scenario::Scenario& s);

// Loads, starts or connects to the controller and, for the wire transports,
// completes the handshake. `config` is the rowguide.h configuration string.
// Throws InputError for keys that do not fit together or a controller that
// cannot be started, ControllerFault for a failed connection or handshake.
std::unique_ptr<ControllerLink> makeControllerLink(const scenario::Scenario& s,
                                                   const std::string& config);

}  // namespace rowsim::controller_link

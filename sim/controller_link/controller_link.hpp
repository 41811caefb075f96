#pragma once
// The simulator's door to a controller, whatever carries the faces: the
// library in rowsim's own process (InProcessLink), or the co-simulation
// protocol to another process (WireLink over a child's pipes or TCP). The
// simulation waits for every reply (lockstep): simulated time never passes a
// face whose command is missing. Every exchange is timed; with `realtime`
// each face waits first until the wall clock has reached its time.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "rowguide/rowguide.h"
#include "sim/controller_link/round_trip_statistics.hpp"
#include "sim/process/realtime_pacer.hpp"

namespace rowsim::controller_link {

struct LinkSettings {
  std::string name;               // the controller as --controller names it, for messages
  double face_period_s = 0;       // time between two faces: a reply's budget [s]
  double reply_timeout_s = 5;     // wall time a wire controller has for any reply [s]
  double startup_timeout_s = 10;  // ... to start (connect) and answer the hello [s]
  bool realtime = false;          // pace simulated time to the wall clock
};

class ControllerLink {
 public:
  explicit ControllerLink(LinkSettings settings);
  virtual ~ControllerLink() = default;
  ControllerLink(const ControllerLink&) = delete;
  ControllerLink& operator=(const ControllerLink&) = delete;

  // One face's scan in, its valve command out. Throws ControllerFault (or
  // std::runtime_error from a plugin) when the controller fails.
  rg_command step(const rg_scan& scan);
  // Ends the session in order after the last face (the protocol's goodbye);
  // once only, later calls do nothing. Throws ControllerFault.
  void finish();

  const std::string& name() const { return settings_.name; }
  // What summary.json records under "controller": the transport and what
  // identifies the controller (library, command, address, the handshake's
  // version and name), and "timing" (RoundTripStatistics::toJson).
  nlohmann::json summary() const;
  const RoundTripStatistics& roundTrips() const { return round_trips_; }

 protected:
  // One face: `face` counts the faces of the run from 0.
  virtual rg_command exchange(const rg_scan& scan, std::uint64_t face) = 0;
  virtual void goodbye(std::uint64_t faces) = 0;
  virtual nlohmann::json identity() const = 0;
  const LinkSettings& settings() const { return settings_; }

 private:
  LinkSettings settings_;
  RoundTripStatistics round_trips_;
  RealtimePacer pacer_;
  std::uint64_t faces_ = 0;
  bool finished_ = false;
};

}  // namespace rowsim::controller_link

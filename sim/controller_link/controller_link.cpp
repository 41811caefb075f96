#include "sim/controller_link/controller_link.hpp"

#include <chrono>
#include <cstdio>

namespace rowsim::controller_link {

ControllerLink::ControllerLink(LinkSettings settings)
    : settings_(std::move(settings)), round_trips_(settings_.face_period_s) {}

rg_command ControllerLink::step(const rg_scan& scan) {
  if (settings_.realtime) pacer_.waitUntil(scan.t_s);
  const auto start = std::chrono::steady_clock::now();
  const rg_command command = exchange(scan, faces_);
  const double round_trip_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (round_trips_.record(faces_, scan.t_s, round_trip_s) && settings_.realtime) {
    // Hardware in the loop: the operator wants to see a missed deadline as it happens.
    std::fprintf(stderr,
                 "rowsim: realtime: controller '%s' at face %llu (t = %.4f s) replied after "
                 "%.1f ms, over its budget of %.1f ms (the face period)\n",
                 settings_.name.c_str(), static_cast<unsigned long long>(faces_), scan.t_s,
                 1e3 * round_trip_s, 1e3 * settings_.face_period_s);
  }
  ++faces_;
  return command;
}

void ControllerLink::finish() {
  if (finished_) return;
  finished_ = true;
  goodbye(faces_);
}

nlohmann::json ControllerLink::summary() const {
  nlohmann::json out = identity();
  out["realtime"] = settings_.realtime;
  out["timing"] = round_trips_.toJson();
  return out;
}

}  // namespace rowsim::controller_link

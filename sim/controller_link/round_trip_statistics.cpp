#include "sim/controller_link/round_trip_statistics.hpp"

#include <algorithm>

namespace rowsim::controller_link {

bool RoundTripStatistics::record(std::uint64_t face, double t_s, double round_trip_s) {
  ++faces_;
  sum_s_ += round_trip_s;
  max_s_ = std::max(max_s_, round_trip_s);
  if (round_trip_s <= budget_s_) return false;
  late_.push_back({face, t_s, round_trip_s});
  return true;
}

nlohmann::json RoundTripStatistics::toJson() const {
  constexpr double kUsPerS = 1e6;
  nlohmann::json late = nlohmann::json::array();
  for (const LateReply& r : late_) {
    late.push_back({{"face", r.face}, {"t_s", r.t_s}, {"round_trip_us", r.round_trip_s * kUsPerS}});
  }
  return {{"faces", faces_},
          {"budget_us", budget_s_ * kUsPerS},
          {"round_trip_mean_us", mean_s() * kUsPerS},
          {"round_trip_max_us", max_s_ * kUsPerS},
          {"late_faces", late_.size()},
          {"late", late}};
}

}  // namespace rowsim::controller_link

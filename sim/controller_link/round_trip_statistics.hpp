#pragma once
// Wall time of every face's exchange with the controller, from handing the
// scan over to holding the command: mean, worst, and every face whose reply
// came later than the budget (the face period, the time until the next
// face). Timing only: none of it feeds back into the simulation.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

namespace rowsim::controller_link {

struct LateReply {
  std::uint64_t face = 0;   // face number in the run, from 0
  double t_s = 0;           // simulated time of the face's hand-over [s]
  double round_trip_s = 0;  // wall time the reply took [s]
};

class RoundTripStatistics {
 public:
  explicit RoundTripStatistics(double budget_s) : budget_s_(budget_s) {}

  // Records one exchange; true when it was later than the budget.
  bool record(std::uint64_t face, double t_s, double round_trip_s);

  std::uint64_t faces() const { return faces_; }
  double budget_s() const { return budget_s_; }
  double mean_s() const { return faces_ > 0 ? sum_s_ / static_cast<double>(faces_) : 0.0; }
  double max_s() const { return max_s_; }
  const std::vector<LateReply>& late() const { return late_; }

  // {faces, budget_us, round_trip_mean_us, round_trip_max_us, late_faces,
  //  late: [{face, t_s, round_trip_us}, ...]} [us: microseconds of wall time]
  nlohmann::json toJson() const;

 private:
  double budget_s_;
  std::uint64_t faces_ = 0;
  double sum_s_ = 0;
  double max_s_ = 0;
  std::vector<LateReply> late_;
};

}  // namespace rowsim::controller_link

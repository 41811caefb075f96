// Step 3: moving average of the latest N positions.
#include "moving_average.h"

#include <stdexcept>

#include "check.h"

namespace rowguide {
namespace {

// Means of a few exact binary fractions: only rounding in the last bit.
constexpr double kRounding_m = 1e-15;

void averages_what_has_arrived_until_full(check::Checker& t) {
  MovingAverage average(3);
  CHECK(t, average.empty());
  average.push(0.3);
  CHECK_NEAR(t, average.mean(), 0.3, kRounding_m);
  average.push(0.6);
  CHECK_NEAR(t, average.mean(), 0.45, kRounding_m);
  average.push(0.9);
  CHECK_NEAR(t, average.mean(), 0.6, kRounding_m);
  CHECK(t, average.size() == 3);
}

void oldest_value_drops_out(check::Checker& t) {
  MovingAverage average(3);
  for (double value : {1.0, 2.0, 3.0, 4.0, 5.0}) average.push(value);
  CHECK(t, average.size() == 3);
  CHECK_NEAR(t, average.mean(), 4.0, kRounding_m);  // (3 + 4 + 5) / 3
}

void step_takes_n_pushes_to_pass(check::Checker& t) {
  // After a step from 0 to s the mean is k s / N after k pushes.
  for (std::size_t length = 1; length <= MovingAverage::kMaxLength; ++length) {
    MovingAverage average(length);
    for (std::size_t i = 0; i < length; ++i) average.push(0.0);
    for (std::size_t k = 1; k <= length; ++k) {
      average.push(0.06);
      CHECK_NEAR(t, average.mean(), 0.06 * k / length, kRounding_m);
    }
  }
}

void length_outside_one_to_nine_is_refused(check::Checker& t) {
  for (std::size_t length : {std::size_t{0}, std::size_t{10}}) {
    bool refused = false;
    try {
      MovingAverage average(length);
    } catch (const std::invalid_argument&) {
      refused = true;
    }
    CHECK(t, refused);
  }
}

void copies_carry_the_state(check::Checker& t) {
  MovingAverage average(2);
  average.push(1.0);
  const MovingAverage saved = average;
  average.push(3.0);
  MovingAverage restored = saved;
  restored.push(3.0);
  CHECK(t, restored.mean() == average.mean());
}

}  // namespace
}  // namespace rowguide

int main() {
  using namespace rowguide;
  check::Suite suite;
  suite.run("averages what has arrived until full", averages_what_has_arrived_until_full);
  suite.run("oldest value drops out", oldest_value_drops_out);
  suite.run("step takes N pushes to pass", step_takes_n_pushes_to_pass);
  suite.run("length outside 1..9 is refused", length_outside_one_to_nine_is_refused);
  suite.run("copies carry the state", copies_carry_the_state);
  return suite.finish();
}

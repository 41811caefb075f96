// Step 3: the mean of the latest N detected target positions.
#ifndef ROWGUIDE_MOVING_AVERAGE_H
#define ROWGUIDE_MOVING_AVERAGE_H

#include <array>
#include <cstddef>

namespace rowguide {

// A fixed-capacity ring of the latest `length` values. Until `length` values
// have arrived the mean is over those that have, so the first face already
// gives a position. Plain value type: copying it saves and restores state.
class MovingAverage {
 public:
  static constexpr std::size_t kMaxLength = 9;  // largest N the configuration allows

  // Requires 1 <= length <= kMaxLength.
  explicit MovingAverage(std::size_t length);

  void push(double value);

  // Requires !empty().
  double mean() const;

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }

 private:
  std::array<double, kMaxLength> values_{};
  std::size_t length_;
  std::size_t size_ = 0;  // values held, <= length_
  std::size_t next_ = 0;  // slot the next value overwrites
};

}  // namespace rowguide

#endif  // ROWGUIDE_MOVING_AVERAGE_H

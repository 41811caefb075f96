#include "moving_average.h"

#include <stdexcept>

namespace rowguide {

MovingAverage::MovingAverage(std::size_t length) : length_(length) {
  if (length < 1 || length > kMaxLength) {
    throw std::invalid_argument("moving average length must be 1..9");
  }
}

void MovingAverage::push(double value) {
  values_[next_] = value;
  next_ = (next_ + 1) % length_;
  if (size_ < length_) ++size_;
}

double MovingAverage::mean() const {
  double sum = 0.0;
  for (std::size_t i = 0; i < size_; ++i) sum += values_[i];
  return sum / static_cast<double>(size_);
}

}  // namespace rowguide

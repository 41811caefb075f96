// Thins a long time series for drawing without changing how it looks: a
// figure 1200 px wide cannot show 160 000 samples (a 160 s crank run at
// 1 kHz), and gnuplot takes seconds over each of them.
#pragma once

#include <cstddef>
#include <vector>

namespace rowsim::plot {

// Indices (ascending) of the samples to keep when x is split into buckets
// of width bucket_width: in each bucket the first and last sample, the
// lowest and highest y, and the first non-finite y (so that a gap stays a
// gap). A line through those has the same envelope at that resolution.
// x must be finite and non-decreasing; otherwise, or when there is nothing
// to gain, every index is returned.
std::vector<std::size_t> envelopeIndices(const std::vector<double>& x, const std::vector<double>& y,
                                         double bucket_width);

}  // namespace rowsim::plot

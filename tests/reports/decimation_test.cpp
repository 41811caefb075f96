#include "render/reports/plot/decimation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace rowsim::plot {
namespace {

TEST(EnvelopeIndices, KeepsEveryExtremeOfALongSeries) {
  // 100 000 samples of a fast sine, 1000 buckets of 100 samples (integer x,
  // so that every bucket holds exactly 100): each keeps its first, last,
  // lowest and highest sample.
  std::vector<double> x, y;
  for (int i = 0; i < 100000; ++i) {
    x.push_back(i);
    y.push_back(std::sin(i * 0.0123));
  }
  const std::vector<std::size_t> kept = envelopeIndices(x, y, 100.0);
  EXPECT_LE(kept.size(), 4u * 1001u);  // 1000 buckets, and a last one for the final sample
  EXPECT_GE(kept.size(), 2000u);
  EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), x.size() - 1);
  // In every bucket the kept samples span the same range as all of them.
  for (std::size_t bucket = 0; bucket < 1000; ++bucket) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double all_lo = kInf, all_hi = -kInf, kept_lo = kInf, kept_hi = -kInf;
    for (std::size_t i = bucket * 100; i < (bucket + 1) * 100; ++i) {
      all_lo = std::min(all_lo, y[i]);
      all_hi = std::max(all_hi, y[i]);
    }
    for (const std::size_t i : kept) {
      if (i >= bucket * 100 && i < (bucket + 1) * 100) {
        kept_lo = std::min(kept_lo, y[i]);
        kept_hi = std::max(kept_hi, y[i]);
      }
    }
    ASSERT_EQ(kept_lo, all_lo) << "bucket " << bucket;
    ASSERT_EQ(kept_hi, all_hi) << "bucket " << bucket;
  }
}

TEST(EnvelopeIndices, KeepsAGapAGap) {
  std::vector<double> x, y;
  for (int i = 0; i < 10000; ++i) {
    x.push_back(i);
    y.push_back(i == 5000 ? std::nan("") : 1.0);
  }
  const std::vector<std::size_t> kept = envelopeIndices(x, y, 100.0);
  EXPECT_NE(std::find(kept.begin(), kept.end(), 5000u), kept.end());
  EXPECT_LT(kept.size(), 500u);
}

TEST(EnvelopeIndices, LeavesShortOrUnorderedSeriesWhole) {
  const std::vector<double> x{0.0, 1.0, 2.0, 3.0};
  const std::vector<double> y{1.0, 2.0, 3.0, 4.0};
  EXPECT_EQ(envelopeIndices(x, y, 0.5).size(), 4u);
  std::vector<double> backwards(1000), values(1000, 0.0);
  for (int i = 0; i < 1000; ++i) backwards[i] = 1000 - i;
  EXPECT_EQ(envelopeIndices(backwards, values, 10.0).size(), 1000u);
  EXPECT_EQ(envelopeIndices(backwards, values, 0.0).size(), 1000u);
}

}  // namespace
}  // namespace rowsim::plot

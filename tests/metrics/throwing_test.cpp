// SPEC M4's throwing width and uniformity on hand-made landings with answers worked out by
// hand from the definitions in metrics/throwing.h.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "metrics/throwing.h"

namespace tilth::metrics {
namespace {

constexpr double kBin = 0.025;  // m, SPEC M4

TEST(ThrowingWidth, EvenSpreadOverEightyBinsReaches95PercentInBin76) {
  // One 1 kg piece in the middle of each of bins 0 .. 79: 76 kg (95 %) in bins 0 .. 75.
  std::vector<double> d, m;
  for (int k = 0; k < 80; ++k) {
    d.push_back((k + 0.5) * kBin);
    m.push_back(1.0);
  }
  const ThrowingWidth w = throwing_width(d, m);
  EXPECT_DOUBLE_EQ(w.thrown, 80.0);
  EXPECT_DOUBLE_EQ(w.width, 76 * kBin);
  ASSERT_EQ(w.bin_mass.size(), 82u);
  EXPECT_EQ(w.bin_mass[79], 1.0);
  EXPECT_EQ(w.bin_mass[80], 0.0);
}

TEST(ThrowingWidth, AllInOneBinIsThatBinsOuterEdge) {
  const ThrowingWidth w = throwing_width({0.26, 0.27, 0.2501}, {0.1, 0.2, 0.3});
  EXPECT_DOUBLE_EQ(w.width, 11 * kBin);  // bin 10 spans 0.25 .. 0.275 m
  EXPECT_DOUBLE_EQ(w.bin_mass[10], 0.6);
}

TEST(ThrowingWidth, NinetyFivePercentReachedExactlyOrJustNot) {
  // 95 kg at the origin's bin and 5 kg far out: 95 % is reached in bin 0.
  EXPECT_DOUBLE_EQ(throwing_width({0.01, 1.26}, {95.0, 5.0}).width, kBin);
  // 94 kg and 6 kg: only with the far bin (bin 50, 1.25 .. 1.275 m).
  EXPECT_DOUBLE_EQ(throwing_width({0.01, 1.26}, {94.0, 6.0}).width, 51 * kBin);
}

TEST(ThrowingWidth, MassBehindTheOriginOrPastTheLastBinIsReportedNotCounted) {
  // Bins cover 0 .. 2.05 m; 2 kg behind the origin, 3 kg beyond (2.1 and 3 m).
  const ThrowingWidth w = throwing_width({-0.1, 0.5, 2.1, 3.0}, {2.0, 1.0, 1.0, 2.0});
  EXPECT_DOUBLE_EQ(w.short_of_origin, 2.0);
  EXPECT_DOUBLE_EQ(w.beyond, 3.0);
  EXPECT_DOUBLE_EQ(w.thrown, 1.0);
  EXPECT_DOUBLE_EQ(w.width, 21 * kBin);  // 0.5 m is in bin 20
}

TEST(ThrowingWidth, NothingInTheBinsHasNoWidth) {
  EXPECT_TRUE(std::isnan(throwing_width({}, {}).width));
  EXPECT_TRUE(std::isnan(throwing_width({5.0}, {1.0}).width));
}

TEST(ThrowingUniformity, EqualBinsAreOneHundredPercent) {
  EXPECT_DOUBLE_EQ(throwing_uniformity({2, 2, 2, 2, 2}).percent, 100.0);
}

TEST(ThrowingUniformity, OneToFiveKilogramsByHand) {
  // mean 3, sum of squares 10, s = sqrt(10 / 4) = 1.581139, Y = (1 - 1.581139 / 3) 100 %.
  EXPECT_NEAR(throwing_uniformity({1, 2, 3, 4, 5}).percent, 47.295372, 1e-6);
}

TEST(ThrowingUniformity, EmptyBinsHaveNoUniformity) {
  EXPECT_TRUE(std::isnan(throwing_uniformity({0, 0, 0, 0, 0}).percent));
}

TEST(ThrowingUniformity, BinsAlongTravelFromTheirStart) {
  // 1 m bins from x = 10 m: 9.9 m and 15 m are outside, 10 m in the first, 14.99 in the last.
  const std::vector<double> b =
      bins_along({9.9, 10.0, 11.5, 11.7, 14.99, 15.0}, {1, 2, 3, 4, 5, 6}, 10.0, 1.0, 5);
  EXPECT_EQ(b, (std::vector<double>{2, 7, 0, 0, 5}));
}

}  // namespace
}  // namespace tilth::metrics

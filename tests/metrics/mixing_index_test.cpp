// The mixing index on hand-made counts with answers worked out from SPEC M1's formulas.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "metrics/mixing_index.h"
#include "metrics/sampling_space.h"

namespace tilth::metrics {
namespace {

std::vector<CellCount> uniform(double dry, double wet, int cells = 100) {
  return std::vector<CellCount>(static_cast<std::size_t>(cells), CellCount{dry, wet});
}

TEST(MixingIndex, AllDryIsZeroAndAllWetIsOne) {
  const MixingIndex dry = mixing_index(uniform(10, 0));
  EXPECT_EQ(dry.index, 0.0);
  for (double c : dry.cells) EXPECT_EQ(c, 0.0);
  const MixingIndex wet = mixing_index(uniform(0, 10));
  EXPECT_EQ(wet.index, 1.0);
  for (double c : wet.cells) EXPECT_EQ(c, 1.0);
}

TEST(MixingIndex, EvenMixInEveryCellIsOneHalf) {
  // Equal scaled counts in a cell: P_wet = P_dry = 1, I' = 0, I_i = 1/2.
  const MixingIndex m = mixing_index(uniform(7, 7));
  EXPECT_DOUBLE_EQ(m.index, 0.5);
  // Unequal totals are scaled by f_k: 3 wet to 9 dry everywhere is as even as 1 to 1.
  EXPECT_DOUBLE_EQ(mixing_index(uniform(9, 3)).index, 0.5);
}

TEST(MixingIndex, CheckerboardOfPureCellsIsAlsoOneHalf) {
  // SPEC's index weighs each cell's balance: pure wet cells (I_i = 1) and pure dry cells
  // (I_i = 0) in equal numbers average to the even mix's 1/2 (docs/metrics.md says so).
  std::vector<CellCount> cells;
  for (int iy = 0; iy < 5; ++iy)
    for (int ix = 0; ix < 20; ++ix)
      cells.push_back((ix + iy) % 2 ? CellCount{0, 12} : CellCount{12, 0});
  const MixingIndex m = mixing_index(cells);
  EXPECT_DOUBLE_EQ(m.index, 0.5);
  for (std::size_t i = 0; i < cells.size(); ++i)
    EXPECT_EQ(m.cells[i], cells[i].wet > 0 ? 1.0 : 0.0);
}

TEST(MixingIndex, OneWetCellAmongDryOnes) {
  // f_dry = 1, f_wet = 990 / 10 = 99; the wet cell has I_i = 1, the others 0: I = 10 / 1000.
  std::vector<CellCount> cells = uniform(10, 0);
  cells[37] = {0, 10};
  const MixingIndex m = mixing_index(cells);
  EXPECT_DOUBLE_EQ(m.index, 0.01);
  EXPECT_EQ(m.cells[37], 1.0);
  EXPECT_EQ(m.cells[36], 0.0);
  EXPECT_EQ(m.dry, 990.0);
  EXPECT_EQ(m.wet, 10.0);
}

TEST(MixingIndex, MixedCellsByHand) {
  // dry 8, wet 4: f_dry = 1, f_wet = 2.
  // Cell A (6 dry, 2 wet): scaled 6 and 4, dry leads: P_wet = 2/3, I' = 5/3 - 2, I = 1/3.
  // Cell B (2 dry, 2 wet): scaled 2 and 4, wet leads: P_dry = 1/2, I' = 2 - 3/2, I = 3/4.
  // I = (1/3 * 8 + 3/4 * 4) / 12.
  const MixingIndex m = mixing_index({{6, 2}, {2, 2}});
  EXPECT_NEAR(m.cells[0], 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(m.cells[1], 0.75, 1e-15);
  EXPECT_NEAR(m.index, (8.0 / 3.0 + 3.0) / 12.0, 1e-15);
}

TEST(MixingIndex, EmptyCellHasNoValueAndWeighsNothing) {
  const MixingIndex with = mixing_index({{6, 2}, {0, 0}, {2, 2}});
  const MixingIndex without = mixing_index({{6, 2}, {2, 2}});
  EXPECT_TRUE(std::isnan(with.cells[1]));
  EXPECT_EQ(with.index, without.index);
}

TEST(MixingIndex, EmptySpaceHasNoIndex) {
  EXPECT_TRUE(std::isnan(mixing_index(uniform(0, 0)).index));
  EXPECT_TRUE(std::isnan(mixing_index({}).index));
}

TEST(MixingIndex, SpreadOfTheSpacesLeavesMissingOnesOut) {
  const IndexSpread s = index_spread({0.4, 0.5, std::nan(""), 0.6});
  EXPECT_EQ(s.spaces, 3u);
  EXPECT_DOUBLE_EQ(s.mean, 0.5);
  EXPECT_NEAR(s.cv, 0.2, 1e-14);  // sample sd 0.1 over 0.5
  const IndexSpread one = index_spread({0.3});
  EXPECT_DOUBLE_EQ(one.mean, 0.3);
  EXPECT_TRUE(std::isnan(one.cv));
  EXPECT_TRUE(std::isnan(index_spread({}).mean));
}

TEST(SamplingSpace, CountsCentresByCellAlongThenAcross) {
  SamplingSpace s{"a", Vec3(1.0, -0.2, 0.0), Vec3(3.0, 0.2, 0.1), 4, 2};
  // Cells 0.5 m along, 0.2 m across; the lo faces are inside, the hi faces outside.
  const std::vector<double> x = {1.0, 1.6, 2.99, 3.0, 1.2, 2.2};
  const std::vector<double> y = {-0.2, -0.1, 0.19, 0.0, 0.0, 0.1};
  const std::vector<double> z = {0.05, 0.05, 0.05, 0.05, 0.1, 0.0};
  const std::vector<ParticleType> t = {ParticleType::kDry, ParticleType::kWet,
                                       ParticleType::kWet, ParticleType::kWet,
                                       ParticleType::kDry, ParticleType::kIgnored};
  const auto cells = count_cells(s, x, y, z, t);
  ASSERT_EQ(cells.size(), 8u);
  EXPECT_EQ(cells[0].dry, 1.0);  // (1.0, -0.2): ix 0, iy 0
  EXPECT_EQ(cells[1].wet, 1.0);  // (1.6, -0.1): ix 1, iy 0
  EXPECT_EQ(cells[7].wet, 1.0);  // (2.99, 0.19): ix 3, iy 1
  double total = 0;
  for (const auto& c : cells) total += c.dry + c.wet;
  EXPECT_EQ(total, 3.0);  // x = 3.0 and z = 0.1 are on hi faces; the last is not counted
}

}  // namespace
}  // namespace tilth::metrics

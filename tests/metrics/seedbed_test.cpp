// SPEC M2's straw-on-surface definition on a hand-made bed with known exposed, half-buried
// and buried straw; the burying rate; flatness against a hand computation; clods of known
// bonded clusters, one across a periodic seam.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "metrics/seedbed.h"

namespace tilth::metrics {
namespace {

// A hand-made bed: spheres appended with their piece and kind.
struct Bed {
  std::vector<double> x, y, z, r, m;
  std::vector<std::int64_t> piece;
  std::vector<std::uint8_t> straw;
  void add(double px, double py, double pz, double rad, double mass, std::int64_t pc, bool st) {
    x.push_back(px), y.push_back(py), z.push_back(pz), r.push_back(rad), m.push_back(mass);
    piece.push_back(pc), straw.push_back(st ? 1 : 0);
  }
  Particles view() const { return {x, y, z, r, m}; }
};

constexpr double kSoilR = 0.004;   // SPEC M2 soil spheres
constexpr double kStrawR = 0.006;  // SPEC M2 straw spheres

// A 4 mm soil layer over [0, 0.5]^2 with its tops at z = top (square packing, one layer).
void soil_layer(Bed& b, double top, std::int64_t& next_piece, double x0 = 0.0, double x1 = 0.5) {
  for (double x = x0 + kSoilR; x < x1; x += 2 * kSoilR)
    for (double y = kSoilR; y < 0.5; y += 2 * kSoilR)
      b.add(x, y, top - kSoilR, kSoilR, 1e-4, next_piece++, false);
}

// A cover of 4 mm spheres over [x0, x1] x [y0, y1], tops 20 mm up, 5.5 mm apart: every
// point under it is under a sphere (a square packing leaves gaps wider than 2 r / sqrt 2).
void cover(Bed& b, double x0, double x1, double y0, double y1, std::int64_t& next_piece) {
  for (double x = x0 + kSoilR; x < x1; x += 0.0055)
    for (double y = y0 + kSoilR; y < y1; y += 0.0055)
      b.add(x, y, 0.02 - kSoilR, kSoilR, 1e-4, next_piece++, false);
}

// An 11-sphere straw along x from x0 at height zc (SPEC M2: 11 spheres of 6 mm), 0.1 g each.
void straw(Bed& b, double x0, double y, double zc, std::int64_t id) {
  for (int k = 0; k < 11; ++k) b.add(x0 + 2 * kStrawR * k, y, zc, kStrawR, 1e-4, id, true);
}

TEST(M2Surface, StrawOnTopCountsStrawUnderSoilDoesNotAndAHalfBuriedPieceCountsWhole) {
  Bed b;
  std::int64_t next = 1000;
  soil_layer(b, 0.0, next);               // the ground, tops at z = 0
  straw(b, 0.05, 0.10, kStrawR, 1);       // lying on it: exposed
  straw(b, 0.05, 0.30, kStrawR, 2);       // lying on it, then covered by soil below
  cover(b, 0.04, 0.2, 0.28, 0.32, next);  // over straw 2 only
  straw(b, 0.30, 0.20, kStrawR, 3);       // half under a cover from x = 0.30 to 0.36
  cover(b, 0.30, 0.36, 0.18, 0.22, next);
  const Rect all{0.0, 0.5, 0.0, 0.5};
  const double on = straw_on_surface(b.view(), b.piece, b.straw, all, 0.002);
  // Straws 1 and 3 (11 spheres of 0.1 g each), not 2.
  EXPECT_NEAR(on, 22 * 1e-4, 1e-12);
  // Cut at the sample's edge: a square over straw 1's first half holds part of its mass.
  const Rect half{0.0, 0.05 + 2 * kStrawR * 5.5, 0.0, 0.5};
  EXPECT_NEAR(straw_on_surface(b.view(), b.piece, b.straw, half, 0.002), 6 * 1e-4, 1e-12);
  // The burying rate after straw 1 is covered too.
  cover(b, 0.04, 0.2, 0.08, 0.12, next);
  const double after = straw_on_surface(b.view(), b.piece, b.straw, all, 0.002);
  EXPECT_NEAR(after, 11 * 1e-4, 1e-12);
  EXPECT_NEAR(burying_rate(on, after), 0.5, 1e-12);
  EXPECT_TRUE(std::isnan(burying_rate(0.0, 0.0)));
}

TEST(M2Surface, FlatnessIsTheMeanOfTheLinesStandardDeviations) {
  // Line 1: 0, 2, 4, ..., 18 mm: sd = 2 sqrt(55/6) mm; line 2 flat: 0.
  std::vector<double> l1, l2(10, 0.1);
  for (int k = 0; k < 10; ++k) l1.push_back(0.002 * k);
  const double sd1 = 0.002 * std::sqrt(55.0 / 6.0);
  EXPECT_NEAR(surface_flatness({l1, l2}), 0.5 * sd1, 1e-15);
  // Below the highest point or above the floor: the same.
  std::vector<double> below;
  for (double h : l1) below.push_back(0.018 - h);
  EXPECT_NEAR(surface_flatness({below}), sd1, 1e-15);
  EXPECT_TRUE(std::isnan(surface_flatness({{0.1}})));
}

TEST(M2Surface, SurfaceHeightIsTheHighestSphereTopOverThePoint) {
  Bed b;
  b.add(0.0, 0.0, 0.0, 0.004, 1e-4, 0, false);
  b.add(0.003, 0.0, 0.001, 0.004, 1e-4, 1, false);
  // Over x = 0.003: the second's top (0.005) is above the first's (sqrt(16 - 9) mm).
  EXPECT_NEAR(surface_height_at(b.view(), 0.003, 0.0), 0.005, 1e-15);
  EXPECT_NEAR(surface_height_at(b.view(), -0.002, 0.0), std::sqrt(16e-6 - 4e-6), 1e-15);
  EXPECT_TRUE(std::isnan(surface_height_at(b.view(), 1.0, 1.0)));
}

// A gap between two top spheres (centres 12 mm apart, radius 4 mm) over a sphere one layer
// down: a point reading falls into it, a foot rests on the rim of both.
TEST(M2Surface, AFootRestsOnTheTopSpheresWhereAPointFallsBetweenThem) {
  Bed b;
  b.add(-0.006, 0.0, 0.0, 0.004, 1e-4, 0, false);
  b.add(0.006, 0.0, 0.0, 0.004, 1e-4, 1, false);
  b.add(0.0, 0.0, -0.008, 0.004, 1e-4, 2, false);
  EXPECT_NEAR(surface_height_at(b.view(), 0.0, 0.0), -0.004, 1e-15);  // the lower one's top
  // Foot of radius 3 mm: its rim 3 mm off each centre, sqrt(16 - 9) mm above it.
  EXPECT_NEAR(surface_height_at(b.view(), 0.0, 0.0, 0.003), std::sqrt(7e-6), 1e-15);
  // A foot reaching both centres rests on the tops.
  EXPECT_NEAR(surface_height_at(b.view(), 0.0, 0.0, 0.006), 0.004, 1e-15);
  EXPECT_NEAR(surface_height_at(b.view(), 0.0, 0.0, 0.02), 0.004, 1e-15);
}

TEST(M2Layers, StrawMassByDepthBelowTheSurfaceSphereBySphere) {
  Bed b;
  straw(b, 0.0, 0.1, 0.205, 1);  // lying on the surface (top 0.2 m): upper
  straw(b, 0.0, 0.2, 0.17, 2);   // 30 mm down: upper
  straw(b, 0.0, 0.3, 0.12, 3);   // 80 mm: middle
  straw(b, 0.0, 0.4, 0.07, 4);   // 130 mm: lower
  straw(b, 0.0, 0.45, 0.02, 5);  // 180 mm: below the block
  // An upright stubble straw from 60 mm down to 0.06 m up: spheres 12 mm apart split by layer.
  for (int k = 0; k < 11; ++k) b.add(0.3, 0.3, 0.14 + 0.012 * k, kStrawR, 1e-4, 6, true);
  b.add(0.3, 0.1, 0.12, kSoilR, 5e-4, 7, false);  // soil is not straw
  const StrawLayers l = straw_by_layer(b.view(), b.straw, {0.0, 0.5, 0.0, 0.5}, 0.2);
  ASSERT_EQ(l.mass.size(), 3u);
  // Stubble centres at 140 .. 260 mm up: depths 60 (middle) and 48, 36, ... (upper).
  EXPECT_NEAR(l.mass[0], (11 + 11 + 10) * 1e-4, 1e-12);
  EXPECT_NEAR(l.mass[1], (11 + 1) * 1e-4, 1e-12);
  EXPECT_NEAR(l.mass[2], 11 * 1e-4, 1e-12);
  EXPECT_NEAR(l.below, 11 * 1e-4, 1e-12);
  // A block that leaves out the straws at y >= 0.25.
  const StrawLayers half = straw_by_layer(b.view(), b.straw, {0.0, 0.5, 0.0, 0.25}, 0.2);
  EXPECT_NEAR(half.mass[0] + half.mass[1] + half.mass[2] + half.below, 22 * 1e-4, 1e-12);
}

TEST(M2Fertiliser, DepthBelowThePostPassSurfaceAtEachPointItsRangeAndMean) {
  Bed soil;
  std::int64_t next = 0;
  soil_layer(soil, 0.1, next);  // the surface at z = 0.1 m
  // Fertiliser along the row y = 0.196 (over a sphere's top: the surface there is 0.1 m):
  // 60 mm deep around x = 0.1, 80 mm around x = 0.3 (two granules at 70 and 90 mm), none
  // around x = 0.45.
  Bed f;
  f.add(0.10, 0.196, 0.04, 0.00185, 1e-5, 0, false);
  f.add(0.29, 0.196, 0.03, 0.00185, 1e-5, 1, false);
  f.add(0.31, 0.2, 0.01, 0.00185, 1e-5, 2, false);
  f.add(0.30, 0.25, 0.09, 0.00185, 1e-5, 3, false);  // 54 mm off the row: not in its band
  const FertiliserDepth d =
      fertiliser_depth(soil.view(), f.view(), 0.196, {0.1, 0.3, 0.45}, 0.02, 0.01);
  ASSERT_EQ(d.depth.size(), 3u);
  EXPECT_NEAR(d.depth[0], 0.06, 1e-12);
  EXPECT_NEAR(d.depth[1], 0.08, 1e-12);
  EXPECT_TRUE(std::isnan(d.depth[2]));
  EXPECT_NEAR(d.mean, 0.07, 1e-12);
  EXPECT_NEAR(d.shallowest, 0.06, 1e-12);
  EXPECT_NEAR(d.deepest, 0.08, 1e-12);
}

TEST(M2Tillage, DepthIsTheBottomOfTheMovedSoilAndItsStability) {
  // A column of 4 mm spheres 10 layers deep (tops at 0.08 m) under each of two points; the
  // top 6 layers moved under the first, the top 4 under the second.
  Bed start;
  for (int c = 0; c < 2; ++c)
    for (int k = 0; k < 10; ++k)
      start.add(0.1 + 0.2 * c, 0.1, 0.004 + 0.008 * k, kSoilR, 1e-4, 0, false);
  Bed now = start;
  for (int k = 4; k < 10; ++k) now.x[static_cast<std::size_t>(k)] += 0.05;
  for (int k = 6; k < 10; ++k) now.z[static_cast<std::size_t>(10 + k)] += 0.02;
  const TillageDepth t =
      tillage_depth(start.view(), now.view(), {{0.1, 0.1}, {0.3, 0.1}}, 0.005, 0.004);
  ASSERT_EQ(t.depth.size(), 2u);
  // Lowest moved centre: layer 4 at 0.036 m, layer 6 at 0.052 m; the surface at 0.08 m.
  EXPECT_NEAR(t.depth[0], 0.044, 1e-12);
  EXPECT_NEAR(t.depth[1], 0.028, 1e-12);
  EXPECT_NEAR(t.mean, 0.036, 1e-12);
  const double s = std::sqrt(2.0) * 0.008;  // two values 0.016 apart
  EXPECT_NEAR(t.stability, (1.0 - s / 0.036) * 100.0, 1e-9);
}

TEST(M2Clods, ClustersOfIntactBondsSizedByTheirLongestEdgeAcrossTheSeamToo) {
  Bed b;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> bonds;
  // A bonded cube of n^3 touching 4 mm spheres from (cx, cy, 0): its edge is 8 n mm.
  auto cube = [&](int n, double cx, double cy, double period) {
    const auto first = static_cast<std::uint32_t>(b.x.size());
    auto id = [&](int i, int j, int k) {
      return first + static_cast<std::uint32_t>((i * n + j) * n + k);
    };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          double y = cy + 2 * kSoilR * j;
          if (period > 0.0 && y >= period) y -= period;  // the bed's wrapped coordinate
          b.add(cx + 2 * kSoilR * i, y, 2 * kSoilR * k, kSoilR, 1e-4, 0, false);
        }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          if (i + 1 < n) bonds.push_back({id(i, j, k), id(i + 1, j, k)});
          if (j + 1 < n) bonds.push_back({id(i, j, k), id(i, j + 1, k)});
          if (k + 1 < n) bonds.push_back({id(i, j, k), id(i, j, k + 1)});
        }
  };
  const double period = 0.25;
  cube(6, 0.0, 0.225, period);  // 48 mm, across the seam at y = 0.25: 216 spheres
  cube(3, 0.1, 0.1, period);    // 24 mm: 27 spheres
  for (int k = 0; k < 5; ++k) b.add(0.2 + 0.01 * k, 0.1, 0.0, kSoilR, 1e-4, 0, false);  // loose
  std::vector<std::uint32_t> all(b.x.size());
  for (std::uint32_t k = 0; k < all.size(); ++k) all[k] = k;
  const ClodSizes c = clods(b.view(), all, bonds, 0.040, period);
  ASSERT_EQ(c.size.size(), 7u);
  EXPECT_NEAR(c.size[0], 0.048, 1e-12);  // measured whole across the seam, not 0.25 m
  EXPECT_NEAR(c.size[1], 0.024, 1e-12);
  EXPECT_NEAR(c.size[2], 0.008, 1e-12);
  EXPECT_NEAR(c.mass, 248 * 1e-4, 1e-12);
  EXPECT_NEAR(c.fine_share, 32.0 / 248.0, 1e-12);
  // Sampled without the big cube's outer layer (i = 5): its bonds there are cut, and what
  // is left (5 x 6 x 6, 40 mm long) is not below the sieve either; broken bonds split it.
  std::vector<std::uint32_t> part;
  for (std::uint32_t k = 0; k < all.size(); ++k)
    if (!(k < 216 && k / 36 == 5)) part.push_back(k);
  EXPECT_NEAR(clods(b.view(), part, bonds, 0.040, period).size[0], 0.048, 1e-12);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> broken;
  for (const auto& bd : bonds)
    if (!(bd.first < 216 && bd.first / 36 == 2 && bd.second / 36 == 3)) broken.push_back(bd);
  const ClodSizes split = clods(b.view(), all, broken, 0.040, period);
  EXPECT_EQ(split.size.size(), 8u);
  EXPECT_NEAR(split.size[0], 0.048, 1e-12);  // 3 x 6 x 6 spheres: still 48 mm across y, z
  // Without the period, the clod across the seam would measure the whole bed's width.
  EXPECT_GT(clods(b.view(), all, bonds, 0.040, 0.0).size[0], 0.2);
}

}  // namespace
}  // namespace tilth::metrics

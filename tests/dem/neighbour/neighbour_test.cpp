// The neighbour list holds exactly the pairs a brute-force search finds (centres closer than
// r_i + r_j + skin), each once, in rows of ascending j > i, the same for 1 and 2 threads.
#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "dem/model.h"
#include "dem/neighbour/neighbour.h"
#include "dem/random.h"
#include "dem/state.h"
#include "test_scene.h"

namespace tilth::dem {
namespace {

// > 4096 spheres (the threaded build) of radii 4 .. 12 mm at random in a 0.3 x 0.2 x 0.15 m
// box, overlaps allowed: clusters, empty cells and spheres in the grid's edge cells.
State random_cloud(std::uint64_t seed) {
  State s;
  SplitMix rng{seed};
  for (int k = 0; k < 6000; ++k) {
    const Vec3 p(0.3 * rng.unit(), 0.2 * rng.unit(), 0.15 * rng.unit());
    s.add_sphere(p, 0.004 + 0.008 * rng.unit(), 2300, 0);
  }
  return s;
}

Model cloud_model() {
  ModelSpec spec = test::one_material(1.0e6, 0.38, 2300, 0.37, 0.44, 0.12, 1e-5);
  spec.domain = {Vec3::Constant(-1), Vec3::Constant(1)};
  spec.skin = 0.002;
  return Model(spec);
}

// (id_i, id_j) with id_i < id_j of every list entry.
std::vector<std::pair<std::uint32_t, std::uint32_t>> listed_pairs(const State& s) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::size_t i = 0; i < s.n; ++i)
    for (std::uint32_t p = s.nl.row_start[i]; p < s.nl.row_start[i + 1]; ++p) {
      const std::uint32_t a = s.id[i], b = s.id[s.nl.nbr[p]];
      out.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(DemNeighbourList, HoldsExactlyThePairsWithinTheCutOff) {
  omp_set_num_threads(2);
  const Model m = cloud_model();
  State s = random_cloud(11);
  rebuild_neighbours(m, s);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> brute;
  for (std::size_t i = 0; i < s.n; ++i)
    for (std::size_t j = i + 1; j < s.n; ++j) {
      const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i], dz = s.z[j] - s.z[i];
      const double cut = s.radius[i] + s.radius[j] + s.nl.skin;
      if (dx * dx + dy * dy + dz * dz < cut * cut)
        brute.emplace_back(std::min(s.id[i], s.id[j]), std::max(s.id[i], s.id[j]));
    }
  std::sort(brute.begin(), brute.end());
  ASSERT_GT(brute.size(), 20000u);  // a dense cloud: every kind of neighbour cell is used
  const auto listed = listed_pairs(s);
  EXPECT_EQ(listed.size(), brute.size());
  EXPECT_TRUE(listed == brute);
  EXPECT_EQ(std::adjacent_find(listed.begin(), listed.end()), listed.end()) << "a pair twice";
}

TEST(DemNeighbourList, RowsAscendAboveTheRowParticle) {
  // The force pass relies on j > i (the row particle's sums stay private to its row).
  omp_set_num_threads(2);
  const Model m = cloud_model();
  State s = random_cloud(12);
  rebuild_neighbours(m, s);
  std::size_t bad = 0;
  for (std::size_t i = 0; i < s.n; ++i)
    for (std::uint32_t p = s.nl.row_start[i]; p < s.nl.row_start[i + 1]; ++p)
      bad += s.nl.nbr[p] <= i || (p > s.nl.row_start[i] && s.nl.nbr[p] <= s.nl.nbr[p - 1]);
  EXPECT_EQ(bad, 0u);
}

TEST(DemNeighbourList, SameListForOneAndTwoThreads) {
  const Model m = cloud_model();
  State one = random_cloud(13), two = random_cloud(13);
  omp_set_num_threads(1);
  rebuild_neighbours(m, one);
  omp_set_num_threads(2);
  rebuild_neighbours(m, two);
  EXPECT_TRUE(one.nl.row_start == two.nl.row_start);
  EXPECT_TRUE(one.nl.nbr == two.nl.nbr);
}

// The automatic skin (a quarter of the smallest radius) is chosen at the first build that
// has particles: a bed that starts empty and is filled by its sources gets the skin of what
// they make, not one from the empty build's placeholder radius.
TEST(DemNeighbourList, AutomaticSkinComesFromTheFirstParticlesNotAnEmptyBed) {
  ModelSpec spec = test::one_material(1.0e6, 0.38, 2300, 0.37, 0.44, 0.12, 1e-5);
  spec.domain = {Vec3::Constant(-1), Vec3::Constant(1)};
  spec.skin = 0.0;  // automatic
  const Model m(spec);
  State s;
  rebuild_neighbours(m, s);  // empty
  EXPECT_EQ(s.nl.skin, 0.0);
  s.add_sphere(Vec3(0.0, 0.0, 0.0), 0.0035, 1350, 0);
  s.add_sphere(Vec3(0.02, 0.0, 0.0), 0.0035, 1350, 0);  // 13 mm apart: not neighbours
  rebuild_neighbours(m, s);
  EXPECT_DOUBLE_EQ(s.nl.skin, 0.25 * 0.0035);
  EXPECT_EQ(s.nl.pairs, 0u);
}

}  // namespace
}  // namespace tilth::dem

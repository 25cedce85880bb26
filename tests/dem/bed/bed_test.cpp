// Bed preparation: lattice fill, settling to a kinetic-energy bound, bulk density in a
// 300 mm cube (M1 method) adjusted to the target, and the versioned bed file.
#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "dem/bed/bed.h"
#include "dem/model.h"
#include "dem/state.h"
#include "dem/step.h"

namespace tilth::dem {
namespace {

Model m1_bin(const Box& box) {
  ModelSpec spec;
  spec.materials.push_back({"soil", 2300, 1.0e6, 0.38});
  spec.pairs.push_back({0, 0, {0.37, 0.44, 0.12}});
  spec.dt = 2.5e-4;
  spec.domain = {box.lo, box.hi + Vec3(0, 0, 0.2)};
  add_box_walls(spec, box, 0, false);
  return Model(spec);
}

TEST(DemBed, SettledM1SoilHasSensibleBulkDensityAndIsAdjustedToTarget) {
  const Box box{Vec3::Zero(), Vec3(0.3, 0.3, 0.5)};
  const Model model = m1_bin(box);
  State s;
  LatticeFill fill;
  fill.region = box;
  fill.radius = 0.01;
  fill.density = 2300;
  const std::size_t added = fill_lattice(s, fill);
  ASSERT_GT(added, 2000u);
  EXPECT_EQ(lattice_count(fill), added);
  EXPECT_EQ(s.n, added);
  // One thread: on a shared, loaded machine spinning OpenMP barriers make two threads slower.
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const SettleResult r = settle(model, s, 1e-7, 12000, 200);
  omp_set_num_threads(threads);
  EXPECT_TRUE(r.settled) << "kinetic energy " << r.kinetic_energy << " J after " << r.steps;
  const DensityCubes d = bulk_density_cubes(s, {Vec3::Zero(), Vec3::Constant(0.3)}, 0.3);
  ASSERT_EQ(d.values.size(), 1u);
  // Packing fraction of frictional spheres with walls: 0.50 .. 0.64 of 2300 kg/m^3.
  EXPECT_GT(d.mean, 0.50 * 2300);
  EXPECT_LT(d.mean, 0.64 * 2300);
  std::printf("settled %zu spheres in %llu steps: bulk density %.1f kg/m^3 (packing %.3f)\n", s.n,
              static_cast<unsigned long long>(r.steps), d.mean, d.mean / 2300);
  // M1: reach the field's 1353 kg/m^3 by adjusting the particle density.
  set_particle_density(s, adjusted_particle_density(2300, d.mean, 1353));
  EXPECT_NEAR(bulk_density_cubes(s, {Vec3::Zero(), Vec3::Constant(0.3)}, 0.3).mean, 1353, 1e-6);
}

TEST(DemBed, BedFileRoundTripAndChecks) {
  State s;
  LatticeFill fill;
  fill.region = {Vec3::Zero(), Vec3::Constant(0.1)};
  fill.radius = 0.01;
  fill.radius_spread = 0.1;
  fill_lattice(s, fill);
  s.vx[3] = 0.25;
  s.wz[5] = -3.0;
  s.time = 1.5;
  const std::string path =
      (std::filesystem::temp_directory_path() / "tilth_dem_bed_test.bed").string();
  save_bed(s, path);
  const State t = load_bed(path);
  ASSERT_EQ(t.n, s.n);
  EXPECT_EQ(t.next_id, s.next_id);
  EXPECT_DOUBLE_EQ(t.time, 1.5);
  for (std::size_t i = 0; i < s.n; ++i) {
    EXPECT_EQ(t.id[i], s.id[i]);
    EXPECT_EQ(t.x[i], s.x[i]);
    EXPECT_EQ(t.radius[i], s.radius[i]);
    EXPECT_EQ(t.inertia[i], s.inertia[i]);
  }
  EXPECT_EQ(t.vx[3], 0.25);
  EXPECT_EQ(t.wz[5], -3.0);
  // Flip one payload byte: the checksum must catch it.
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(40);
    f.put('\x7f');
  }
  EXPECT_THROW(load_bed(path), InputError);
  // Wrong version.
  save_bed(s, path);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(8);
    const std::uint32_t v = 99;
    f.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  try {
    load_bed(path);
    FAIL() << "version 99 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("version 99"), std::string::npos) << e.what();
  }
  // A payload size past the file's end (the header is not under the checksum): refused
  // before anything is allocated for it (fuzzing found 512 GB asked for, then killed).
  save_bed(s, path);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(12);
    const std::uint64_t size = 1ULL << 39;
    f.write(reinterpret_cast<const char*>(&size), sizeof size);
  }
  try {
    load_bed(path);
    FAIL() << "a 512 GB payload size accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("header is corrupt"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace tilth::dem

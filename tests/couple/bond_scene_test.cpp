// Bonds from scene files (bed.tube, bed.bonds): the SPEC M3 straw scene compiles into the
// tube and bond set SPEC M3 describes and bonds its 4-neighbours; a scene without bed.bonds
// carries no bonds; a small bonded beam bent on the three-point rig keeps every bond with
// the calibrated strength and breaks bonds with a low one, counted in bed.bonds_broken.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "couple/bed_source.h"
#include "couple/frame_probe.h"
#include "couple/simulation.h"
#include "dem/bonds/bonds.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

const std::string kStraw = testing::source_dir() + "/scenes/m3_straw_bending.yaml";

std::size_t column(const std::vector<std::string>& cols, const std::string& name) {
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (cols[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

bool has_column(const std::vector<std::string>& cols, const std::string& name) {
  for (const std::string& c : cols)
    if (c == name) return true;
  return false;
}

// SPEC M3: 4920 spheres of r 0.4 mm on the mid-wall circle (r = (6.93 - 0.79) / 2 mm),
// bond set as calibrated; rings 0.8 mm apart (touching) and 24 around (chord 0.8014 mm):
// 24 x 205 bonds around and 24 x 204 along, nothing across the diagonals (gap 0.33 mm).
TEST(BondScene, StrawSceneMakesTheSpecTubeAndBondsItsNeighbours) {
  model::Model m = testing::compile_scene(kStraw);
  ASSERT_TRUE(m.bed && m.bed->bonds);
  const model::BondModel& b = *m.bed->bonds;
  EXPECT_EQ(b.params.normal_stiffness, 3.040e10);
  EXPECT_EQ(b.params.shear_stiffness, 2.296e10);
  EXPECT_DOUBLE_EQ(b.params.radius, 0.48e-3);
  EXPECT_EQ(b.params.normal_strength, 5.5e8);
  EXPECT_EQ(b.params.shear_strength, 5.5e8);
  EXPECT_EQ(b.params.damping, 0.0);
  EXPECT_EQ(m.bed->fill_count, 4920u);
  const dem::TubeFill t = model::tube_fill(*m.bed);
  EXPECT_NEAR(t.ring_radius, 3.07e-3, 1e-12);
  EXPECT_NEAR(t.pitch(), 0.8e-3, 1e-12);
  EXPECT_NEAR(t.chord(), 0.80143e-3, 1e-8);

  couple::BedReport report;
  auto bed = couple::prepare_bed(*m.bed, report);
  ASSERT_EQ(bed->n, 4920u);
  double rmin = 1.0, rmax = 0.0, xmin = 1.0, xmax = -1.0;
  for (std::size_t i = 0; i < bed->n; ++i) {
    const double r = std::hypot(bed->y[i], bed->z[i] - 3.475e-3);
    rmin = std::min(rmin, r);
    rmax = std::max(rmax, r);
    xmin = std::min(xmin, bed->x[i] - bed->radius[i]);
    xmax = std::max(xmax, bed->x[i] + bed->radius[i]);
  }
  EXPECT_NEAR(rmin, 3.07e-3, 1e-12);
  EXPECT_NEAR(rmax, 3.07e-3, 1e-12);
  EXPECT_NEAR(xmax - xmin, 0.164, 1e-12);
  couple::Simulation sim(m, "", std::move(bed));
  ASSERT_NE(sim.bonds(), nullptr);
  EXPECT_EQ(sim.bonds()->size(), 24u * 205u + 24u * 204u);
  EXPECT_TRUE(has_column(sim.columns(), "bed.bonds"));
  EXPECT_TRUE(has_column(sim.columns(), "bed.bonds_broken"));
}

// bed.tube.copies: the small beam three times side by side, 10 mm apart across (3.1 mm
// between their spheres, past the 0.5 mm bond reach): three straws, each bonded as one alone.
TEST(BondScene, TubeCopiesAreSeparateStrawsSideBySide) {
  couple::BedReport report;
  model::Model one = testing::compile_m3_small_beam({});
  auto bed_one = couple::prepare_bed(*one.bed, report);
  couple::Simulation sim_one(one, "", std::move(bed_one));
  model::Model three = testing::compile_m3_small_beam(
      {{"bed.tube.copies", "3"}, {"bed.tube.spacing", "[0, 10 mm, 0]"}});
  EXPECT_EQ(three.bed->fill_count, 3 * one.bed->fill_count);
  auto bed = couple::prepare_bed(*three.bed, report);
  ASSERT_EQ(bed->n, 3 * one.bed->fill_count);
  for (std::size_t i = 0; i < bed->n; ++i) {
    const std::size_t k = i / one.bed->fill_count;  // copies are made one after another
    EXPECT_NEAR(bed->y[i] - sim_one.bed().y[i % one.bed->fill_count],
                (static_cast<double>(k) - 1.0) * 0.01, 1e-12);
  }
  couple::Simulation sim(three, "", std::move(bed));
  EXPECT_EQ(sim.bonds()->size(), 3 * sim_one.bonds()->size());
  // Closer than their span, or within the bonds' reach: refused at the spacing.
  auto refused = [](const std::string& spacing, const std::string& what) {
    try {
      testing::compile_m3_small_beam({{"bed.tube.copies", "2"}, {"bed.tube.spacing", spacing}});
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << spacing << " accepted";
  };
  refused("[0, 6 mm, 0]", "overlap");
  refused("[0, 7.2 mm, 0]", "within the bonds' reach");
}

// Model only what a scene needs: without bed.bonds there is no bond state and no column.
TEST(BondScene, WithoutBedBondsNothingIsAllocated) {
  model::Model m = testing::compile_scene(kStraw, {{"bed.bonds", "~"}});
  EXPECT_FALSE(m.bed->bonds);
  couple::BedReport report;
  couple::Simulation sim(m, "", couple::prepare_bed(*m.bed, report));
  EXPECT_EQ(sim.bonds(), nullptr);
  EXPECT_FALSE(has_column(sim.columns(), "bed.bonds_broken"));
}

// A small beam on the rig: 41 rings of 6 spheres of r 1 mm (82 mm long, 2 mm pitch, ring
// radius 2.45 mm, chord 2.45 mm), nose driven down 1 m/s for 1.2 mm (it touches after 0.1 mm).
// Bending stretches the lower bonds: with sigma_max 5.5e8 Pa none breaks (the stress there
// is ~1e5 Pa), with 1e3 Pa they break and the log counts them.
std::vector<double> bend_small_beam(const std::string& strength, std::vector<std::string>& cols,
                                    double& formed, double& peak) {
  model::Model m = testing::compile_m3_small_beam({{"bed.bonds.normal_strength", strength},
                                                   {"bed.bonds.shear_strength", strength},
                                                   {"nose_speed", "1 m/s"},
                                                   {"output.log_every", "50 us"}});
  couple::BedReport report;
  couple::Simulation sim(m, "", couple::prepare_bed(*m.bed, report));
  formed = static_cast<double>(sim.bonds()->size());
  cols = sim.columns();
  std::vector<double> last;
  double broken_before = 0.0;
  peak = 0.0;
  sim.on_row = [&](const std::vector<double>& row) {
    peak = std::max(peak, row[column(cols, "nose.soil_fz")]);
    const double broken = row[column(cols, "bed.bonds_broken")];
    EXPECT_GE(broken, broken_before) << "the broken count never falls";
    broken_before = broken;
    last = row;
  };
  sim.advance(m.scene.time.end);
  return last;
}

TEST(BondScene, BentBeamKeepsItsBondsBelowSigmaMaxAndBreaksThemAbove) {
  std::vector<std::string> cols;
  double formed = 0.0, peak = 0.0;
  const std::vector<double> strong = bend_small_beam("5.5e8 Pa", cols, formed, peak);
  EXPECT_EQ(formed, 41.0 * 6 + 40.0 * 6);
  EXPECT_EQ(strong[column(cols, "bed.bonds_broken")], 0.0);
  EXPECT_EQ(strong[column(cols, "bed.bonds")], formed);
  EXPECT_GT(peak, 0.01) << "the nose bears on the beam";
  const std::vector<double> weak = bend_small_beam("1e3 Pa", cols, formed, peak);
  const double broken = weak[column(cols, "bed.bonds_broken")];
  fmt::print("small beam: {} bonds; {} broken with sigma_max = tau_max = 1e3 Pa (peak {:.3g} N)\n",
             formed, broken, peak);
  EXPECT_GT(broken, 0.0);
  EXPECT_EQ(weak[column(cols, "bed.bonds")] + broken, formed);
}

// Frames coloured by bond state: intact bonds per particle (issue 5). Three spheres in a
// row, the first two touching and bonded, the third apart: 1, 1, 0.
TEST(BondScene, FramesColourParticlesByTheirIntactBonds) {
  dem::State s;
  s.add_sphere(Vec3(0, 0, 0), 0.001, 241.0, 0);
  s.add_sphere(Vec3(0.002, 0, 0), 0.001, 241.0, 0);
  s.add_sphere(Vec3(0.01, 0, 0), 0.001, 241.0, 0);
  dem::Bonds bonds;
  dem::BondParams p;
  p.normal_stiffness = p.shear_stiffness = 1e10;
  p.radius = 0.5e-3;
  p.normal_strength = p.shear_strength = 1e8;
  ASSERT_EQ(dem::form_bonds(
                s, bonds, p, [](std::size_t) { return true; }, 1e-4),
            1u);
  couple::ParticleColouring colouring;
  const render::SphereSet set = colouring.set(s, "bond", {"straw"}, &bonds);
  ASSERT_EQ(set.scalar.size(), 3u);
  EXPECT_EQ(set.scalar[0], 1.0);
  EXPECT_EQ(set.scalar[1], 1.0);
  EXPECT_EQ(set.scalar[2], 0.0);
  // A scene with bonds may ask for it; one without is refused (compile.cpp).
  EXPECT_NO_THROW(testing::compile_scene(kStraw, {{"output.frames.color", "bond"}}));
  EXPECT_THROW(
      testing::compile_scene(kStraw, {{"output.frames.color", "bond"}, {"bed.bonds", "~"}}),
      InputError);
}

}  // namespace
}  // namespace tilth

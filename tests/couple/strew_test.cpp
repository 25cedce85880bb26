// Straw strewn on a bed from a scene (bed.templates, bed.strew): the mass per area the
// scene asks for, clumps lying at rest on the soil surface without overlaps, kept through
// the bed file, and scene errors at their keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "couple/bed_source.h"
#include "couple/frame_probe.h"
#include "couple/simulation.h"
#include "dem/step.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

using testing::TempDir;

// The SPEC M1 soil and straw in a 0.5 x 0.4 m bin, straw (SPEC M1 template) strewn as
// `strew` says on the settled soil. Why dt = 1.25e-4 s, half SPEC M1's: 2.5e-4 s is 65 % of
// the straw's Rayleigh time (3.8e-4 s) and is refused.
std::string straw_scene(const std::string& strew) {
  return fmt::format(R"(tilth: 1
time: {{end: 0.01 s}}
bed:
  dt: 1.25e-4 s
  materials:
    soil: {{density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}}
    straw: {{density: 640 kg/m^3, shear_modulus: 5.0e6 Pa, poisson: 0.33}}
    steel: {{density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}}
  pairs:
    soil-soil: {{restitution: 0.37, friction: 0.44, rolling_friction: 0.12}}
    straw-straw: {{restitution: 0.22, friction: 0.64, rolling_friction: 0.37}}
    soil-straw: {{restitution: 0.31, friction: 0.50, rolling_friction: 0.29}}
    soil-steel: {{restitution: 0.25, friction: 0.81, rolling_friction: 0.22}}
    straw-steel: {{restitution: 0.24, friction: 0.56, rolling_friction: 0.23}}
  bin: {{size: [0.5 m, 0.4 m, 0.3 m], material: steel}}
  fill: {{material: soil, radius: 10 mm, height: 0.09 m, settle: {{max_time: 1.5 s}}}}
  templates:
    straw: {{material: straw, spheres: 5, radius: 10 mm, length: 100 mm}}
{strew}
  file: bed.tbed
)",
                     fmt::arg("strew", strew));
}

const std::string kStrew =
    "  strew:\n    straw: {template: straw, mass_per_area: 1.5 kg/m^2, seed: 3}\n";

TEST(Strew, StrawLiesAtRestOnTheSoilAtTheMassPerAreaAsked) {
  TempDir dir;
  model::Model m = testing::compile_scene(dir.write("s.yaml", straw_scene(kStrew)));
  ASSERT_EQ(m.bed->dem->templates().size(), 1u);
  const dem::ClumpTemplate& t = m.bed->dem->templates()[0];
  couple::BedReport report;
  auto bed = couple::obtain_bed(*m.bed, false, report);
  // 1.5 kg/m^2 on 0.2 m^2 = 0.3 kg: 22 straws of 13.4 g (within half a straw).
  const double area = 0.5 * 0.4;
  EXPECT_EQ(bed->clumps.size(), static_cast<std::size_t>(std::llround(1.5 * area / t.mass)));
  EXPECT_NEAR(report.clump_mass / area, 1.5, 0.5 * t.mass / area);
  EXPECT_NEAR(report.clump_area, area, 1e-12);
  EXPECT_TRUE(report.settled);
  // Soil surface without the straw: the 99th percentile of the soil tops.
  std::vector<double> soil_top;
  for (std::size_t i = 0; i < bed->n; ++i)
    if (!bed->is_member(i)) soil_top.push_back(bed->z[i] + bed->radius[i]);
  std::sort(soil_top.begin(), soil_top.end());
  const double surface = soil_top[soil_top.size() - 1 - soil_top.size() / 100];
  // Lying on the surface: no straw sank below it by more than a diameter or rests higher
  // than one straw thickness on another; long axis within 35 deg of horizontal (one end on
  // another straw or a soil sphere tilts it by up to ~25 deg).
  double mean_speed = 0.0;
  for (std::size_t c = 0; c < bed->clumps.size(); ++c) {
    const Vec3 axis = bed->clumps.q[c] * Vec3::UnitX();
    EXPECT_LT(std::abs(axis.z()), std::sin(35.0 * 3.14159265358979 / 180.0)) << "straw " << c;
    EXPECT_GT(bed->clumps.x[c].z(), surface - 0.02) << "straw " << c;
    EXPECT_LT(bed->clumps.x[c].z(), surface + 0.04) << "straw " << c;
    // Why 0.1 m/s: a few soil spheres of the settled bed rattle at up to 0.1-0.3 m/s
    // (measured without straw); a straw on them may too.
    EXPECT_LT(bed->clumps.v[c].norm(), 0.1) << "straw " << c;
    mean_speed += bed->clumps.v[c].norm() / static_cast<double>(bed->clumps.size());
  }
  EXPECT_LT(mean_speed, 0.01);
  dem::compute_forces(*m.bed->dem, *bed);
  // Nothing was strewn into anything (the soil alone overlaps ~1 % under its weight).
  EXPECT_LT(bed->max_overlap_fraction, 0.05);
  fmt::print(
      "strew: {} straws, {:.4f} kg/m^2, soil surface {:.4f} m, mean straw speed {:.4f} m/s, max "
      "overlap {:.4f}\n",
      bed->clumps.size(), report.clump_mass / area, surface, mean_speed, bed->max_overlap_fraction);

  // The bed file keeps them: a second run reads the same straws.
  couple::BedReport again;
  auto loaded = couple::obtain_bed(*m.bed, false, again);
  EXPECT_TRUE(again.reused);
  ASSERT_EQ(loaded->clumps.size(), bed->clumps.size());
  EXPECT_EQ(loaded->clumps.x, bed->clumps.x);
  EXPECT_EQ(again.clumps, bed->clumps.size());

  // Frames coloured by kind tell straw clumps from soil spheres, after the materials.
  couple::ParticleColouring colouring;
  const render::SphereSet set =
      colouring.set(*loaded, "kind", {"soil", "straw", "steel"}, nullptr, {"straw"});
  ASSERT_EQ(set.category_names.size(), 4u);
  EXPECT_EQ(set.category_names[3], "straw clumps");
  std::size_t straw = 0, soil = 0;
  for (std::size_t i = 0; i < loaded->n; ++i) {
    straw += set.scalar[i] == 3.0 ? 1 : 0;
    soil += set.scalar[i] == 0.0 ? 1 : 0;
  }
  EXPECT_EQ(straw, 5 * loaded->clumps.size());
  EXPECT_EQ(soil + straw, loaded->n);
}

// SPEC M2 standing stubble: straw of 11 spheres of 6 mm (132 mm) strewn upright and bonded
// to the top soil (bed.bonds cross: straw). Each stalk is then knocked over at 3 rad/s:
// bonded, it springs back upright; with bed.bonds removed, it falls.
std::string stubble_scene() {
  return straw_scene(R"(    stubble: {material: straw, spheres: 11, radius: 6 mm, length: 132 mm}
  strew:
    stubble: {template: stubble, mass_per_area: 0.2 kg/m^2, orientation: upright, seed: 5}
  bonds:
    material: soil
    cross: straw
    normal_stiffness: 1.723e8 N/m^3
    shear_stiffness: 9.075e7 N/m^3
    normal_strength: 221.5 kPa
    shear_strength: 221.5 kPa
    radius: 4 mm
    max_gap: 2 mm
    at: 0 s)");
}

// Largest tilt from vertical of the stubble (deg) after the knock and 0.3 s.
// `rooted`: stalks bonded to the soil by at least one bond.
double tilt_after_knock(const model::Model& m, std::size_t& stalks, std::size_t& rooted) {
  couple::BedReport report;
  couple::Simulation sim(m, "", couple::prepare_bed(*m.bed, report));
  sim.advance(0.01);  // the bonds form at t = 0
  dem::State& bed = sim.bed();
  const auto& t = m.bed->dem->templates();
  stalks = 0;
  for (std::size_t c = 0; c < bed.clumps.size(); ++c) {
    if (t[bed.clumps.templ[c]].name != "stubble") continue;
    ++stalks;
    // Angular momentum of a 3 rad/s spin about a horizontal axis through the centre.
    const Mat3 R = bed.clumps.q[c].toRotationMatrix();
    bed.clumps.L[c] = R * bed.clumps.inertia[c].cwiseProduct(R.transpose() * Vec3(3.0, 0, 0));
  }
  rooted = 0;
  if (const dem::Bonds* b = sim.bonds()) {
    std::vector<std::uint32_t> body_of_id(bed.next_id, dem::kNone);
    for (std::size_t i = 0; i < bed.n; ++i)
      if (bed.is_member(i)) body_of_id[bed.id[i]] = bed.body[i];
    std::vector<std::uint8_t> bonded(bed.clumps.next_id, 0);
    for (std::size_t k = 0; k < b->size(); ++k)
      for (std::uint32_t id : {b->id_a[k], b->id_b[k]})
        if (body_of_id[id] != dem::kNone) bonded[body_of_id[id]] = 1;
    for (std::uint8_t r : bonded) rooted += r;
  }
  sim.advance(0.3);
  double worst = 0.0;
  for (std::size_t c = 0; c < bed.clumps.size(); ++c) {
    if (t[bed.clumps.templ[c]].name != "stubble") continue;
    const double up = (bed.clumps.q[c] * Vec3::UnitX()).z();
    worst = std::max(worst, std::acos(std::min(1.0, std::abs(up))) * 180.0 / 3.14159265358979);
  }
  return worst;
}

TEST(Strew, BondedStubbleStandsUprightUnbondedFalls) {
  TempDir dir;
  const std::string text = stubble_scene();
  // 6 mm spheres of the M1 straw material need a shorter step than 10 mm ones.
  model::Model m = testing::compile_scene(dir.write("stubble.yaml", text), {{"bed.dt", "6e-5 s"}});
  std::size_t stalks = 0, rooted = 0;
  const double bonded = tilt_after_knock(m, stalks, rooted);
  // 0.2 kg/m^2 on 0.2 m^2 of 6.4 g stalks (11 spheres of 6 mm at 640 kg/m^3).
  EXPECT_EQ(stalks, static_cast<std::size_t>(std::llround(0.04 / m.bed->dem->templates()[1].mass)));
  EXPECT_EQ(rooted, stalks);
  EXPECT_LT(bonded, 15.0);
  model::Model loose = testing::compile_scene(dir.write("loose.yaml", text),
                                              {{"bed.dt", "6e-5 s"}, {"bed.bonds", "~"}});
  std::size_t stalks2 = 0, rooted2 = 0;
  const double unbonded = tilt_after_knock(loose, stalks2, rooted2);
  EXPECT_EQ(rooted2, 0u);
  EXPECT_GT(unbonded, 45.0);
  fmt::print(
      "stubble: {} stalks, {} rooted; largest tilt 0.3 s after a 3 rad/s knock: bonded {:.2f} "
      "deg, unbonded {:.1f} deg\n",
      stalks, rooted, bonded, unbonded);
}

TEST(Strew, SceneErrorsPointAtTheirKeys) {
  TempDir dir;
  auto error_line = [&](const std::string& strew) {
    try {
      testing::compile_scene(dir.write("e.yaml", straw_scene(strew)));
    } catch (const InputError& e) {
      return e.where().line;
    }
    return -1;
  };
  EXPECT_EQ(error_line("  strew:\n    s: {template: hay, mass_per_area: 1 kg/m^2}\n"), 20);
  EXPECT_EQ(error_line("  strew:\n    s: {template: straw, mass_per_area: 1 kg/m^3}\n"), 20);
  EXPECT_EQ(error_line("  strew:\n    s: {template: straw, mass_per_area: 1 kg/m^2, "
                       "orientation: standing}\n"),
            20);
  // A template shorter than its sphere.
  const std::string short_straw =
      straw_scene("").replace(straw_scene("").find("length: 100 mm"), 14, "length: 10 mm");
  try {
    testing::compile_scene(dir.write("t.yaml", short_straw));
    FAIL() << "a 10 mm line of 20 mm spheres must be refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 18) << e.what();
  }
}

}  // namespace
}  // namespace tilth

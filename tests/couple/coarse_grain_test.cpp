// bed.coarse_grain (docs/physics.md, "Coarse graining"; Bierwisch et al. 2009): every sphere
// of the fill alpha times larger, density, moduli, restitution and friction kept. A
// coarse-grained bed is the same soil with fewer, larger spheres: it must settle to the fine
// bed's bulk density (the recipe adjusts the particle density to SPEC's figure either way)
// with about alpha^-3 as many spheres.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "couple/bed_source.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

// A 0.6 x 0.3 m strip of the M1 soil, filled to 0.2 m and adjusted to SPEC M1's field bulk
// density over 150 mm cubes (as scenes/tine_draft.yaml).
std::string strip_scene() {
  return fmt::format(R"(
time: {{end: 0.01 s}}
bed:
  dt: 2.5e-4 s
{m1}  bin: {{size: [0.6 m, 0.3 m, 0.3 m], material: steel}}
  fill:
    material: soil
    radius: 10 mm
    height: 0.26 m
    bulk_density: 1353 kg/m^3
    cube: 150 mm
    settle: {{energy_per_particle: 1e-7 J, max_time: 1.5 s}}
)",
                     fmt::arg("m1", testing::kM1SoilAndSteel));
}

struct Prepared {
  model::Model model;
  couple::BedReport report;
  std::unique_ptr<dem::State> state;
};

Prepared prepare(const std::string& path, const std::string& alpha) {
  Prepared p{testing::compile_scene(path, {{"bed.coarse_grain", alpha}}), {}, nullptr};
  p.state = couple::prepare_bed(*p.model.bed, p.report);
  return p;
}

TEST(CoarseGrain, TwiceLargerSpheresKeepTheBulkDensityWithAnEighthOfTheSpheres) {
  testing::TempDir dir;
  const std::string path = dir.write("s.yaml", strip_scene());
  const Prepared fine = prepare(path, "1");
  const Prepared coarse = prepare(path, "2");
  const dem::State &f = *fine.state, &c = *coarse.state;
  ASSERT_GT(f.n, 1000u);
  for (std::size_t i = 0; i < c.n; ++i) ASSERT_DOUBLE_EQ(c.radius[i], 2.0 * f.radius[0]);
  // The recipe holds the scaled radius, so the fine and the coarse bed never share a file.
  EXPECT_NE(fine.model.bed->recipe, coarse.model.bed->recipe);
  // The packing: bulk over particle density. The recipe adjusts the particle density to
  // reach the target bulk density, so a bed that packs looser gets denser spheres. In this
  // 0.3 m wide bin (7.5 coarse diameters) the coarse bed packs at 0.504 against the fine
  // bed's 0.551 and its spheres are 10 % denser (measured; docs/physics.md): reported, not
  // asserted, since it is the bin's size and not the scaling that sets it.
  const double rho_f = f.mass[0] / (4.0 / 3.0 * M_PI * std::pow(f.radius[0], 3));
  const double rho_c = c.mass[0] / (4.0 / 3.0 * M_PI * std::pow(c.radius[0], 3));
  fmt::print(
      "fine: {} spheres, bulk density {:.1f} kg/m^3, particle density {:.0f}, packing {:.3f}\n",
      f.n, fine.report.bulk_density, rho_f, fine.report.bulk_density / rho_f);
  fmt::print(
      "coarse x2: {} spheres, bulk density {:.1f} kg/m^3, particle density {:.0f}, packing "
      "{:.3f}\n",
      c.n, coarse.report.bulk_density, rho_c, coarse.report.bulk_density / rho_c);
  // An eighth of the spheres, give or take the lattice's fit to the walls (the coarse
  // lattice loses a larger share at the walls).
  const double ratio = static_cast<double>(c.n) / static_cast<double>(f.n);
  EXPECT_GT(ratio, 0.8 / 8.0);
  EXPECT_LT(ratio, 1.2 / 8.0);
  // Both reach SPEC M1's 1353 kg/m^3. The band: the tine's 2.0 m strip at alpha = 2 settled
  // to 1388 kg/m^3, +2.6 % (scenes/studies/tine_coarse_grain.yaml, docs/trade-off.md): a 150
  // mm cube holds under four 40 mm spheres across, and the bed goes on compacting after the
  // adjustment.
  EXPECT_NEAR(fine.report.bulk_density, 1353.0, 0.01 * 1353.0);
  EXPECT_NEAR(coarse.report.bulk_density, 1353.0, 0.03 * 1353.0);
}

}  // namespace
}  // namespace tilth

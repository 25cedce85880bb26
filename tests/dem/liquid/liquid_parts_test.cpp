// Liquid on machine parts (dem/liquid/liquid_parts.h): a droplet that hits a part is caught
// instead of passing through it, the film is wiped onto the solids touching the part at the
// absorption rate, up to saturation, and liquid mass is conserved to round-off throughout.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "core/error.h"
#include "dem/liquid/liquid.h"
#include "dem/liquid/liquid_parts.h"
#include "dem/mesh/mesh_walls.h"
#include "dem/step.h"
#include "mesh/mesh_fixtures.h"

namespace tilth::dem {
namespace {

constexpr double kDt = 2.5e-4;    // s, SPEC M1
constexpr double kPartZ = 0.1;    // m, height of the plate (a part) in the bin
constexpr double kSoilR = 0.010;  // m, SPEC M1 soil sphere
constexpr double kDropR = 0.005;  // m, SPEC M1 liquid particle

// SPEC M1 soil, liquid agent and steel; with or without the liquid model.
ModelSpec spec_m1(bool liquid) {
  ModelSpec s;
  s.materials = {{"soil", 2300.0, 1.0e6, 0.38},
                 {"liquid", 1000.0, 1.0e4, 0.5},
                 {"steel", 7861.0, 7.9e10, 0.30}};
  s.pairs = {{0, 0, {0.37, 0.44, 0.12}}, {0, 1, {0.01, 0.01, 0.01}}, {1, 1, {0.01, 0.01, 0.01}},
             {0, 2, {0.25, 0.81, 0.22}}, {1, 2, {0.01, 0.01, 0.01}}, {2, 2, {0.5, 0.5, 0.1}}};
  s.dt = kDt;
  s.domain = {Vec3(0, 0, 0), Vec3(0.2, 0.2, 1.0)};
  s.max_overlap_fraction = 0.5;
  if (liquid) {
    LiquidSpec l;
    l.material = 1;
    s.liquid = l;
  }
  return s;
}

// A steel plate 0.2 x 0.2 m at z = kPartZ, at rest: a machine part.
MeshWalls plate() {
  MeshWalls w;
  const test::MeshArrays m = test::plane_grid(8, 0.025);
  w.add(std::make_shared<const TriangleMesh>(m.v, m.t), 2, Vec3::Zero(), "the plate");
  Iso3 pose = Iso3::Identity();
  pose.translation() = Vec3(0, 0, kPartZ);
  w.bodies[0].wall.set_motion(pose, Vec3::Zero(), Vec3::Zero());
  return w;
}

double total(const Model& model, const State& s, const MeshWalls& w) {
  return liquid_totals(model, s).total() + liquid_on_parts(w);
}

// The SPEC agent (G = 1e4 Pa) is so soft that steel barely slows it. Without the liquid
// model it stops in front of the plate up to about 5 m/s (0.68 of its radius deep); at 10
// and 15 m/s its centre crosses the face (1.19 and 1.65 of its radius deep), where the face
// holds it (dem/mesh/mesh_contact.h "Held patches") and pushes it back out in front. With
// the liquid model the droplet is caught on first contact at every speed and its whole mass
// becomes the plate's film.
TEST(LiquidOnParts, DropletHittingAPartIsCaughtInsteadOfPassingThrough) {
  for (double speed : {2.0, 5.0, 10.0, 15.0})
    for (bool liquid : {false, true}) {
      const Model model(spec_m1(liquid));
      MeshWalls w = plate();
      State s;
      s.add_sphere(Vec3(0.1, 0.1, kPartZ + kDropR + 1e-4), kDropR, 1000.0, 1, Vec3(0, 0, -speed));
      if (liquid) init_liquid(model, s);
      const double m0 = s.mass[0];
      double deepest = 0.0;
      std::string failure;
      try {
        for (int k = 0; k < 200; ++k) {
          step(model, s, &w);
          deepest = std::max(deepest, 2.0 * s.max_overlap_fraction);
        }
      } catch (const NumericalError& e) {
        failure = e.what();
      }
      std::printf("%4.1f m/s, liquid model %s: deepest d/R %.3f, film %.4g kg, particles %zu%s%s\n",
                  speed, liquid ? "on " : "off", deepest, liquid ? liquid_on_parts(w) : 0.0, s.n,
                  failure.empty() ? "" : "\n  ", failure.c_str());
      if (liquid) {
        EXPECT_EQ(failure, "");
        EXPECT_EQ(s.n, 0u);
        EXPECT_EQ(s.spent, 1u);
        EXPECT_EQ(liquid_on_parts(w), m0);  // all of it, exactly
      } else if (speed >= 10.0) {
        EXPECT_EQ(failure, "");
        EXPECT_GT(deepest, 1.0) << "its centre crossed the face";
        EXPECT_LT(deepest, 1.8);
        EXPECT_GT(w.bodies[0].held_steps, 0u);
        EXPECT_EQ(s.n, 1u);
        EXPECT_GT(s.z[0], kPartZ) << "held, and pushed back out in front of the plate";
      } else {
        // It comes to rest on the plate (e = 0.01), its centre in front of the face.
        EXPECT_EQ(failure, "");
        EXPECT_LT(deepest, 0.9);
        EXPECT_GT(s.z[0], kPartZ);
        EXPECT_LT(std::abs(s.vz[0]), 1e-3);
      }
    }
}

// A soil sphere resting on the plate takes dt / t_a of the film per step (a quarter at SPEC's
// dt and t_a): the film decays as (1 - dt/t_a)^k, the sphere gains what it loses.
TEST(LiquidOnParts, FilmIsWipedOntoTouchingSolidsAtTheAbsorptionRate) {
  const Model model(spec_m1(true));
  MeshWalls w = plate();
  State s;
  s.add_sphere(Vec3(0.1, 0.1, kPartZ + kSoilR - 1e-5), kSoilR, 2300.0, 0);
  init_liquid(model, s);
  const double l0 = s.liquid[0];
  const double f0 = 0.02 * s.mass[0];  // well below the room to saturation
  w.bodies[0].liquid = f0;
  const double total0 = total(model, s, w);
  const double keep = 1.0 - kDt / model.spec().liquid->absorption_time;
  for (int k = 1; k <= 20; ++k) {
    step(model, s, &w);
    const double film = f0 * std::pow(keep, k);
    EXPECT_NEAR(w.bodies[0].liquid, film, 1e-12 * f0) << "step " << k;
    EXPECT_NEAR(s.liquid[0], l0 + f0 - film, 1e-12 * f0) << "step " << k;
    EXPECT_NEAR(total(model, s, w), total0, 1e-15 * total0) << "step " << k;
  }
}

// Two spheres on the plate share the film equally; neither goes above saturation, and what
// they cannot take stays on the part.
TEST(LiquidOnParts, FilmSharesAreEqualAndStopAtSaturation) {
  const Model model(spec_m1(true));
  const LiquidSpec& l = *model.spec().liquid;
  MeshWalls w = plate();
  State s;
  s.add_sphere(Vec3(0.05, 0.1, kPartZ + kSoilR - 1e-5), kSoilR, 2300.0, 0);
  s.add_sphere(Vec3(0.15, 0.1, kPartZ + kSoilR - 1e-5), kSoilR, 2300.0, 0);
  init_liquid(model, s);
  w.bodies[0].liquid = 2.0 * s.mass[0];  // far more than both can hold
  const double total0 = total(model, s, w);
  step(model, s, &w);
  EXPECT_DOUBLE_EQ(s.liquid[0], s.liquid[1]);
  for (int k = 0; k < 200; ++k) step(model, s, &w);
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_NEAR(s.liquid[i] / s.mass[i], l.saturation, 1e-12) << "sphere " << i;
  EXPECT_GT(w.bodies[0].liquid, 1.0 * s.mass[0]);
  EXPECT_NEAR(total(model, s, w), total0, 1e-15 * total0);
}

}  // namespace
}  // namespace tilth::dem

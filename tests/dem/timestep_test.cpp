// Time-step estimates (Rayleigh, Hertz), refusal of an unstable dt, and the run-time
// blow-up detection (NumericalError with time and particle).
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "dem/model.h"
#include "dem/state.h"
#include "dem/step.h"
#include "dem/timestep.h"
#include "test_scene.h"

namespace tilth::dem {
namespace {

TEST(DemTimeStep, RayleighTimeOfM1Soil) {
  const Material soil{"soil", 2300, 1.0e6, 0.38};
  // T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766), by hand: 1.6052e-3 s for R = 10 mm.
  EXPECT_NEAR(rayleigh_time(soil, 0.01), 1.6052e-3, 1e-6);
}

TEST(DemTimeStep, M1StepIsAcceptedAndTenTimesLargerRefused) {
  ModelSpec spec = test::one_material(1.0e6, 0.38, 2300, 0.37, 0.44, 0.12, 2.5e-4);
  spec.gravity = Vec3(0, 0, -9.81);
  spec.domain = {Vec3::Zero(), Vec3(7.0, 2.0, 0.6)};
  const ParticleKind soil[1] = {{0, 0.01}};
  const StepEstimate e = estimate_time_step(Model(spec), soil);
  EXPECT_NEAR(e.auto_dt, 0.2 * 1.6052e-3, 1e-6);
  EXPECT_GT(e.stable_dt, 2.5e-4);
  // Hertz contact time at sqrt(2 g 0.6) + 1 = 4.43 m/s, soil on soil, by the formula.
  const double m = 2300 * 4.0 / 3.0 * std::numbers::pi * 1e-6;
  const double es = 2.0 * 1.0e6 * 1.38 / (2 * (1 - 0.38 * 0.38));
  const double v = std::sqrt(2 * 9.81 * 0.6) + 1.0;
  EXPECT_NEAR(e.hertz_time, 2.868 * std::pow(0.25 * m * m / (0.005 * es * es * v), 0.2), 1e-9);
  EXPECT_NO_THROW(check_time_step(Model(spec), soil));
  spec.dt = 2.5e-3;
  try {
    check_time_step(Model(spec), soil);
    FAIL() << "dt = 2.5e-3 s accepted";
  } catch (const InputError& err) {
    const std::string msg = err.what();
    EXPECT_NE(msg.find("Rayleigh time"), std::string::npos) << msg;
    EXPECT_NE(msg.find("0.0025"), std::string::npos) << msg;
  }
}

TEST(DemTimeStep, BlowUpStopsTheRunWithTheParticle) {
  // Two spheres driven together at 5 m/s with dt near the whole contact time: the overlap
  // explodes and the run must stop with NumericalError naming a particle, not go on.
  ModelSpec spec = test::one_material(1.0e6, 0.38, 2300, 0.37, 0.44, 0.12, 2e-3);
  Model m(spec);
  State s;
  s.add_sphere(Vec3(0, 0, 0), 0.01, 2300, 0, Vec3(5, 0, 0));
  s.add_sphere(Vec3(0.0205, 0, 0), 0.01, 2300, 0, Vec3(-5, 0, 0));
  try {
    advance(m, s, 20);
    FAIL() << "no blow-up detected";
  } catch (const NumericalError& err) {
    const std::string msg = err.what();
    EXPECT_GT(err.time(), 0.0);
    EXPECT_NE(msg.find("particle"), std::string::npos) << msg;
    EXPECT_NE(msg.find("likely cause"), std::string::npos) << msg;
  }
}

TEST(DemTimeStep, NanIsDetected) {
  ModelSpec spec = test::one_material(1.0e6, 0.38, 2300, 0.37, 0.44, 0.12, 1e-4);
  Model m(spec);
  State s;
  s.add_sphere(Vec3(0, 0, 0), 0.01, 2300, 0);
  s.add_sphere(Vec3(0.5, 0, 0), 0.01, 2300, 0, Vec3(std::nan(""), 0, 0));
  try {
    step(m, s);
    FAIL() << "NaN not detected";
  } catch (const NumericalError& err) {
    EXPECT_NE(std::string(err.what()).find("particle 1"), std::string::npos) << err.what();
    EXPECT_NE(std::string(err.what()).find("NaN"), std::string::npos) << err.what();
  }
}

}  // namespace
}  // namespace tilth::dem

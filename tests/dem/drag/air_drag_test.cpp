// Air drag against its closed forms: a sphere falling from rest (v = v_t tanh(g t / v_t)),
// one thrown up (apex height v_t^2 / 2g ln(1 + v0^2 / v_t^2)), the order of the step, a
// stalk clump falling broadside and end on (the tanh law of the capsule's area each way),
// and a material without a coefficient falling as in vacuum.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.h"
#include "dem/clumps/clump_motion.h"
#include "dem/drag/air_drag.h"
#include "dem/model.h"
#include "dem/state.h"
#include "dem/step.h"
#include "test_scene.h"

namespace tilth::dem {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;         // m/s^2
constexpr double kAir = 1.205;      // kg/m^3
constexpr double kR = 0.005;        // m, the test sphere
constexpr double kRho = 100.0;      // kg/m^3: light, so its terminal speed is low (4.8 m/s)
constexpr double kSphereCd = 0.47;  // -, a sphere at Re 1e3 .. 1e5

// Two materials: "air_borne" with drag coefficient `cd`, "plain" with none; gravity on,
// a 2 km domain so nothing leaves it.
ModelSpec drag_spec(double cd, double dt) {
  ModelSpec s = test::one_material(1.0e6, 0.3, kRho, 0.5, 0.5, 0.0, dt);
  s.materials[0].name = "air_borne";
  s.materials.push_back({"plain", kRho, 1.0e6, 0.3});
  s.pairs.push_back({0, 1, {0.5, 0.5, 0.0}});
  s.pairs.push_back({1, 1, {0.5, 0.5, 0.0}});
  s.gravity = Vec3(0, 0, -kG);
  s.domain = {Vec3::Constant(-1000.0), Vec3::Constant(1000.0)};
  s.max_speed = 1000.0;
  s.drag = DragSpec{kAir, {cd, 0.0}};
  return s;
}

double sphere_mass() { return kRho * 4.0 / 3.0 * kPi * kR * kR * kR; }

// m/s, terminal speed of mass m with drag area S: m g = C rho S v^2 / 2.
double terminal(double m, double cd, double area) {
  return std::sqrt(2.0 * m * kG / (cd * kAir * area));
}

// Relative error of the fall speed after 1 s from rest at step dt.
double fall_error(double dt) {
  const Model model(drag_spec(kSphereCd, dt));
  State s;
  s.add_sphere(Vec3::Zero(), kR, kRho, 0);
  const auto steps = static_cast<std::uint64_t>(std::llround(1.0 / dt));
  advance(model, s, steps, nullptr);
  const double vt = terminal(sphere_mass(), kSphereCd, kPi * kR * kR);
  const double exact = -vt * std::tanh(kG * 1.0 / vt);
  // The position too: z = -(v_t^2 / g) ln cosh(g t / v_t).
  const double z = -(vt * vt / kG) * std::log(std::cosh(kG / vt));
  EXPECT_NEAR(s.z[0] / z, 1.0, 1e-4) << "dt " << dt;
  return std::abs(s.vz[0] / exact - 1.0);
}

TEST(AirDrag, SphereFallingFromRestFollowsTheTanhLawToSecondOrder) {
  const double e1 = fall_error(1e-3), e2 = fall_error(5e-4);
  std::printf("fall speed at 1 s: relative error %.3g at dt 1e-3, %.3g at 5e-4 (ratio %.2f)\n", e1,
              e2, e1 / e2);
  EXPECT_LT(e1, 1e-5);
  // Second order: halving the step quarters the error.
  EXPECT_GT(e1 / e2, 3.5);
  EXPECT_LT(e1 / e2, 4.5);
}

TEST(AirDrag, SphereThrownUpRisesToTheClosedFormHeight) {
  const double dt = 1e-4, v0 = 10.0;
  const Model model(drag_spec(kSphereCd, dt));
  State s;
  s.add_sphere(Vec3::Zero(), kR, kRho, 0, Vec3(0, 0, v0));
  double top = 0.0;
  for (int k = 0; k < 20000 && s.vz[0] > 0.0; ++k) {
    advance(model, s, 1, nullptr);
    top = std::max(top, s.z[0]);
  }
  const double vt = terminal(sphere_mass(), kSphereCd, kPi * kR * kR);
  const double h = vt * vt / (2.0 * kG) * std::log(1.0 + v0 * v0 / (vt * vt));
  std::printf("thrown up at %g m/s (v_t %.4g m/s): apex %.6g m, closed form %.6g m (vacuum %.4g)\n",
              v0, vt, top, h, v0 * v0 / (2 * kG));
  // The apex falls between two steps: at most v dt^2 g / 2 ~ 1e-7 m off from the sampling.
  EXPECT_NEAR(top, h, 1e-6);
}

TEST(AirDrag, MaterialWithoutACoefficientFallsAsInVacuum) {
  const double dt = 1e-3;
  const Model model(drag_spec(kSphereCd, dt));
  State s;
  s.add_sphere(Vec3::Zero(), kR, kRho, 1);
  advance(model, s, 1000, nullptr);
  EXPECT_NEAR(s.vz[0], -kG * 1.0, 1e-12);
  EXPECT_NEAR(s.z[0], -0.5 * kG * 1.0, 1e-9);
}

TEST(AirDrag, CapsuleAreaIsTheRectangleBetweenTheEndSpheresPlusADisc) {
  const double r = 0.0035, l = 0.119;
  const Vec3 axis = Vec3::UnitX();
  EXPECT_NEAR(capsule_area(r, l, axis, Vec3(0, 0, -3)), 2 * r * l + kPi * r * r, 1e-15);
  EXPECT_NEAR(capsule_area(r, l, axis, Vec3(-2, 0, 0)), kPi * r * r, 1e-15);
  EXPECT_NEAR(capsule_area(r, l, axis, Vec3(1, 1, 0)), 2 * r * l * std::sqrt(0.5) + kPi * r * r,
              1e-15);
  EXPECT_NEAR(capsule_area(r, l, axis, Vec3::Zero()), kPi * r * r, 1e-15);
}

// SPEC M4's stalk: 7 mm x 126 mm as 18 touching spheres of 3.5 mm (the capsule's ends 119 mm
// apart), C_a 0.36; density 300 kg/m^3 here. Falling from rest with its axis across the
// motion and along it, not turning, each follows the tanh law of its own area.
TEST(AirDrag, StalkFallsBroadsideAndEndOnOnTheCapsulesDragLaw) {
  const double cd = 0.36, r = 0.0035, dt = 2e-4, t = 2.0;
  for (const bool broadside : {true, false}) {
    ModelSpec spec = drag_spec(cd, dt);
    spec.templates.push_back(make_line_template("stalk", 18, r, 0.126, 300.0, 0));
    const Model model(spec);
    const DragShape& shape = model.drag_shapes()[0];
    EXPECT_NEAR(shape.span, 0.126 - 2 * r, 1e-12);
    EXPECT_NEAR(shape.radius, r, 1e-15);
    State s;
    // Body x (the stalk's axis) horizontal, or turned to the vertical.
    const Quat q = broadside ? Quat::Identity() : Quat(Eigen::AngleAxisd(kPi / 2, Vec3::UnitY()));
    add_clump(model, s, 0, Vec3::Zero(), q);
    advance(model, s, static_cast<std::uint64_t>(std::llround(t / dt)), nullptr);
    const double area = broadside ? 2 * r * shape.span + kPi * r * r : kPi * r * r;
    const double vt = terminal(s.clumps.mass[0], cd, area);
    const double v = vt * std::tanh(kG * t / vt);
    std::printf("stalk %s: %.7g m/s after %g s, drag law %.7g m/s (terminal %.4g)\n",
                broadside ? "broadside" : "end on", -s.clumps.v[0].z(), t, v, vt);
    EXPECT_NEAR(-s.clumps.v[0].z() / v, 1.0, 1e-6);
    EXPECT_NEAR(s.clumps.x[0].z() / (-(vt * vt / kG) * std::log(std::cosh(kG * t / vt))), 1.0,
                1e-6);
    EXPECT_NEAR(s.clumps.v[0].head<2>().norm(), 0.0, 1e-12);
    EXPECT_NEAR(s.clumps.L[0].norm(), 0.0, 1e-18);
  }
}

TEST(AirDrag, ClumpOutOfLineIsRefusedWhenItsMaterialHasDrag) {
  ModelSpec spec = drag_spec(0.36, 1e-4);
  spec.templates.push_back(
      make_clump_template("bent", {Vec3(0, 0, 0), Vec3(0.01, 0, 0), Vec3(0.01, 0.01, 0)},
                          {0.005, 0.005, 0.005}, 300.0, 0));
  try {
    const Model model(spec);
    ADD_FAILURE() << "a bent clump with drag was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("clump template 'bent': drag needs its member spheres "
                                         "in one line"),
              std::string::npos)
        << e.what();
  }
  // Without drag on its material it is fine.
  spec.templates[0].material = 1;
  EXPECT_NO_THROW(Model{spec});
}

}  // namespace
}  // namespace tilth::dem

// Clamps (dem/clamps/clamp.h) against closed forms: a bonded row held at one end is an
// Euler-Bernoulli cantilever and the clamp carries the tip load and its moment; a hanging
// chain's clamp carries its whole weight; a held bar follows a moving, turning body exactly,
// and a sphere bonded to it is carried round with the centripetal force on the clamp.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "dem/bonds/bonds.h"
#include "dem/clamps/clamp.h"
#include "dem/model.h"
#include "dem/state.h"
#include "dem/step.h"
#include "test_scene.h"

namespace tilth::dem {
namespace {

constexpr double kR = test::kBondR;      // m, sphere radius
constexpr double kRho = test::kBondRho;  // kg/m^3
constexpr double kL = test::kBondL;      // m, bond length (centre distance)
constexpr double kDt = 1.0e-6;           // s

std::size_t idx(const State& s, std::uint32_t id) {
  return static_cast<std::size_t>(std::find(s.id.begin(), s.id.end(), id) - s.id.begin());
}

auto all = [](std::size_t) { return true; };

// A box round sphere `m` of a row along x (and nothing else).
Box around(int m) {
  const Vec3 c(m * kL, 0, 0);
  return Box{c - Vec3::Constant(0.5 * kR), c + Vec3::Constant(0.5 * kR)};
}

// Steps with the clamp in the hooks: the body placed before each force pass, the loads taken
// after `load` (external forces, test-only drag) has added its own; returns the last wrench.
template <class Load, class Motion>
Wrench run(const Model& model, State& s, Bonds& bonds, Clamp& clamp, std::uint64_t steps,
           Motion motion, Load load, const std::function<void(const Wrench&)>& each = {}) {
  Wrench last;
  StepHooks h;
  h.before_forces = [&](std::uint64_t) { clamp.hold(s, motion(s.time)); };
  h.after_forces = [&](std::uint64_t) {
    load();
    last = clamp.take_loads(s, model.gravity(), motion(s.time).com);
    if (each) each(last);
  };
  advance_bonded(model, s, bonds, steps, nullptr, h);
  return last;
}

TEST(Clamp, HeldRowIsACantileverAndTheClampCarriesTheTipLoadAndItsMoment) {
  const BondParams p = test::bond_params();
  const Model model = test::bond_model(0.5, kDt);
  const int n = 10;
  State s;
  for (int m = 0; m <= n; ++m) s.add_sphere(Vec3(m * kL, 0, 0), kR, kRho, 0);
  Bonds bonds;
  ASSERT_EQ(form_bonds(s, bonds, p, all, 0.5 * kR), static_cast<std::size_t>(n));
  Clamp clamp;
  const BodyMotion fixed;
  ASSERT_EQ(clamp.grip(s, around(0), fixed), 1u);
  // Beam theory for the row: E I = k_n (J/2) L (docs/bonds.md, "Beams"); the discrete sum
  // of the bonds' bending and shear (tests/dem/bonds/bond_test.cpp).
  const double ei = p.normal_stiffness * 0.5 * p.polar() * kL, len = n * kL;
  const double load = 1e-3 * len * 3 * ei / (len * len * len);
  const double nn = n;
  const double discrete =
      load * kL * kL / (p.normal_stiffness * 0.5 * p.polar()) * (nn * nn * nn / 3 - nn / 12) +
      nn * load / (p.shear_stiffness * p.area());
  const double mu = s.mass[0] / kL;
  const double w1 = 1.8751 * 1.8751 * std::sqrt(ei / (mu * std::pow(len, 4)));
  const Wrench r = run(
      model, s, bonds, clamp, 60000, [&](double) { return fixed; },
      [&] {
        test::viscous_drag(s, 2 * w1);
        s.fz[idx(s, static_cast<std::uint32_t>(n))] -= load;
      });
  const std::size_t tip = idx(s, static_cast<std::uint32_t>(n)), root = idx(s, 0);
  const double sim = -s.z[tip];
  EXPECT_NEAR(sim / (load * len * len * len / (3 * ei)), 1.0, 0.05) << "P l^3 / (3 E I)";
  EXPECT_NEAR(sim / discrete, 1.0, 2e-3) << "bond-by-bond sum";
  // The root never moved, and the clamp carries what the tip is loaded with.
  EXPECT_EQ(s.x[root], 0.0);
  EXPECT_EQ(s.z[root], 0.0);
  EXPECT_EQ(s.vz[root], 0.0);
  EXPECT_NEAR(r.force.z(), -load, 1e-4 * load) << "the beam pulls the clamp down with P";
  EXPECT_NEAR(r.force.x(), 0.0, 1e-4 * load);
  // Its moment about the root: the tip load at the deflected tip, (x_tip, z_tip) x (-P z).
  EXPECT_NEAR(r.torque.y(), s.x[tip] * load, 1e-4 * load * len) << "M = P l";
  std::printf(
      "clamped row: tip %.6e m (discrete %.6e), clamp force %.6e N (P %.6e), moment "
      "%.6e N m (P x_tip %.6e)\n",
      sim, discrete, r.force.z(), load, r.torque.y(), s.x[tip] * load);
}

TEST(Clamp, HangingChainsClampCarriesItsWholeWeight) {
  ModelSpec spec = test::one_material(1.0e6, 0.3, kRho, 0.5, 0.5, 0.0, kDt);
  spec.rolling = RollingModel::kNone;
  spec.gravity = Vec3(0, 0, -9.81);
  const Model model(spec);
  State s;
  const int n = 4;  // spheres 1..4 hang below sphere 0
  for (int m = 0; m <= n; ++m) s.add_sphere(Vec3(0, 0, -m * kL), kR, kRho, 0);
  Bonds bonds;
  ASSERT_EQ(form_bonds(s, bonds, test::bond_params(), all, 0.5 * kR), static_cast<std::size_t>(n));
  Clamp clamp;
  const BodyMotion fixed;
  const Box top{Vec3::Constant(-0.5 * kR), Vec3::Constant(0.5 * kR)};
  ASSERT_EQ(clamp.grip(s, top, fixed), 1u);
  double total = 0.0;
  for (std::size_t i = 0; i < s.n; ++i) total += s.mass[i];
  const Wrench r = run(
      model, s, bonds, clamp, 20000, [&](double) { return fixed; },
      [&] { test::viscous_drag(s, 2e4); });
  // The held sphere's own weight too: the clamp holds it up.
  EXPECT_NEAR(r.force.z(), -9.81 * total, 1e-6 * 9.81 * total);
  EXPECT_NEAR(r.force.x(), 0.0, 1e-9 * 9.81 * total);
  EXPECT_NEAR(clamp.mass(), s.mass[idx(s, 0)], 0.0);
  EXPECT_EQ(s.z[idx(s, 0)], 0.0) << "held where it was gripped, against gravity";
}

TEST(Clamp, HeldBarFollowsATurningBodyAndCarriesABondedSphereRound) {
  const BondParams p = test::bond_params();
  const Model model = test::bond_model(0.5, kDt);
  // Spheres 0 and 1 held by the body, sphere 2 bonded to sphere 1 and free.
  State s;
  for (int m = 0; m <= 2; ++m) s.add_sphere(Vec3(m * kL, 0, 0), kR, kRho, 0);
  Bonds bonds;
  ASSERT_EQ(form_bonds(s, bonds, p, all, 0.5 * kR), 2u);
  // The body turns about z through the origin at w and moves along z at v.
  const double w = 20.0, v = 0.3;
  auto motion = [&](double t) {
    BodyMotion b;
    b.pose.linear() = Eigen::AngleAxisd(w * t, Vec3::UnitZ()).toRotationMatrix();
    b.pose.translation() = Vec3(0, 0, v * t);
    b.com = b.pose.translation();
    b.v = Vec3(0, 0, v);
    b.w = Vec3(0, 0, w);
    return b;
  };
  Clamp clamp;
  const Box bar{Vec3(-0.5 * kR, -0.5 * kR, -0.5 * kR), Vec3(kL + 0.5 * kR, 0.5 * kR, 0.5 * kR)};
  ASSERT_EQ(clamp.grip(s, bar, motion(0.0)), 2u);
  // The free sphere starts with the body's motion at its place (no transient to wait out).
  const std::size_t f = idx(s, 2);
  s.vy[f] = w * 2 * kL;
  s.vz[f] = v;
  s.wz[f] = w;
  double fx_sum = 0.0, fy_sum = 0.0;
  long count = 0;
  const std::uint64_t steps = 20000;  // 0.02 s: 0.4 rad
  run(
      model, s, bonds, clamp, steps, motion, [] {},
      [&](const Wrench& r) {
        // The pull on the clamp in the body's frame: outward along its x, m w^2 r.
        const double a = w * s.time;
        fx_sum += r.force.x() * std::cos(a) + r.force.y() * std::sin(a);
        fy_sum += -r.force.x() * std::sin(a) + r.force.y() * std::cos(a);
        ++count;
      });
  const BodyMotion end = motion(s.time);
  for (std::uint32_t id : {0u, 1u}) {
    const std::size_t i = idx(s, id);
    const Vec3 want = end.pose * Vec3(id * kL, 0, 0);
    EXPECT_NEAR((Vec3(s.x[i], s.y[i], s.z[i]) - want).norm(), 0.0, 1e-12) << "held " << id;
    // After the closing half kick: the body's velocity (the kick leaves a held one alone).
    const Vec3 vel = end.v + end.w.cross(want - end.com);
    EXPECT_NEAR((Vec3(s.vx[i], s.vy[i], s.vz[i]) - vel).norm(), 0.0, 1e-12) << "held " << id;
  }
  // The free sphere stays at its bond's length from sphere 1, turned with the body.
  const Vec3 want = end.pose * Vec3(2 * kL, 0, 0);
  EXPECT_NEAR((Vec3(s.x[f], s.y[f], s.z[f]) - want).norm(), 0.0, 0.01 * kL);
  const double centripetal = s.mass[f] * w * w * 2 * kL;
  EXPECT_NEAR(fx_sum / static_cast<double>(count), centripetal, 0.01 * centripetal)
      << "the clamp is pulled outward by m w^2 r";
  std::printf("turning bar: mean pull %.4e N outward, %.4e N across; m w^2 r %.4e N\n",
              fx_sum / static_cast<double>(count), fy_sum / static_cast<double>(count),
              centripetal);
}

TEST(Clamp, RefusesAClumpMember) {
  State s;
  s.add_sphere(Vec3::Zero(), kR, kRho, 0);
  s.body.assign(1, 0);  // tagged as a member of clump 0
  Clamp clamp;
  EXPECT_THROW(clamp.grip(s, around(0), BodyMotion{}), std::invalid_argument);
}

}  // namespace
}  // namespace tilth::dem

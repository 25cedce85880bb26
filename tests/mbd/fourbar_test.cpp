// The M1 crank-rocker shovel unit (scenes/m1_fourbar.yaml) against closed-form four-bar
// kinematics and an independent power balance for the crank torque.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "couple/simulation.h"
#include "model/kinematics.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

constexpr double kPi = std::numbers::pi;

double wrap(double a) { return std::remainder(a, 2 * kPi); }

// Planar four-bar in the frame link's x-z plane, solved by circle intersection.
struct FourBar {
  Eigen::Vector2d D;   // m, rocker pivot (A at the origin)
  double a, b, c;      // m, crank, coupler, rocker
  double phi_ab0;      // rad, direction of A->B at crank angle 0
  Eigen::Vector2d C0;  // m, hinge C at crank angle 0

  static FourBar from(const model::Model& m) {
    const model::Machine& mc = m.machine;
    std::vector<Iso3> pose = model::link_poses(mc, Iso3::Identity(), m.q0);
    auto xz = [](const Vec3& p) { return Eigen::Vector2d(p.x(), p.z()); };
    int rocker = mc.find_link("rocker"), coupler = mc.find_link("coupler");
    FourBar f;
    f.D = xz(pose[rocker].translation());
    Eigen::Vector2d B = xz(pose[coupler].translation());
    f.a = B.norm();
    f.b = m.loops[0].a.point.norm();
    f.c = m.loops[0].b.point.norm();
    f.phi_ab0 = std::atan2(B.y(), B.x());
    f.C0 = xz(pose[rocker] * m.loops[0].b.point);
    return f;
  }

  Eigen::Vector2d B(double theta) const {
    return a * Eigen::Vector2d(std::cos(phi_ab0 + theta), std::sin(phi_ab0 + theta));
  }
  // Hinge C for crank angle theta: of the two circle intersections, the one nearer `near`.
  Eigen::Vector2d C(double theta, const Eigen::Vector2d& near) const {
    Eigen::Vector2d b_pt = B(theta), bd = D - b_pt;
    double l = bd.norm();
    double x = (b * b - c * c + l * l) / (2 * l), h = std::sqrt(std::max(0.0, b * b - x * x));
    Eigen::Vector2d u = bd / l, n(-u.y(), u.x());
    Eigen::Vector2d c1 = b_pt + x * u + h * n, c2 = b_pt + x * u - h * n;
    return (c1 - near).norm() < (c2 - near).norm() ? c1 : c2;
  }
  double rocker_angle(const Eigen::Vector2d& C) const {
    Eigen::Vector2d dc = C - D, dc0 = C0 - D;
    return wrap(std::atan2(dc.y(), dc.x()) - std::atan2(dc0.y(), dc0.x()));
  }
};

std::string fourbar_scene() { return testing::source_dir() + "/scenes/m1_fourbar.yaml"; }

TEST(FourBar, RockerAngleFollowsClosedFormAndLoopStaysClosedFor10s) {
  model::Model m = testing::compile_scene(fourbar_scene(), {{"time.end", "10 s"}});
  FourBar fb = FourBar::from(m);
  const int crank = m.machine.find_joint("crank"), rocker = m.machine.find_joint("rocker");
  couple::Simulation sim(m, "");
  Eigen::Vector2d c_prev = fb.C0;
  double worst_angle = 0.0, worst_gap = 0.0;
  sim.on_row = [&](const std::vector<double>&) {
    double theta = sim.machine().joint_position(crank);
    c_prev = fb.C(theta, c_prev);
    worst_angle =
        std::max(worst_angle,
                 std::abs(wrap(sim.machine().joint_position(rocker) - fb.rocker_angle(c_prev))));
    worst_gap = std::max(worst_gap, sim.machine().loop_gap(0));
  };
  sim.advance(10.0);
  fmt::print("four-bar: worst rocker angle error {:.4f} deg, worst loop gap {:.4f} mm over 10 s\n",
             worst_angle * 180 / kPi, worst_gap * 1e3);
  EXPECT_GT(sim.machine().joint_position(crank), 10.0 * 180 * 2 * kPi / 60 * 0.999);
  EXPECT_LT(worst_angle * 180 / kPi, 0.1);
  EXPECT_LT(worst_gap, 1e-4);
}

TEST(FourBar, HingeCTravelBetweenCollinearPositionsWithFrameBarVertical) {
  model::Model m = testing::compile_scene(
      fourbar_scene(),
      {{"machine.urdf", "../models/m1_tossing/m1_unit_ad_vertical.urdf"}, {"time.end", "1 s"}});
  FourBar fb = FourBar::from(m);
  ASSERT_NEAR(fb.D.x(), 0.0, 1e-12) << "the variant's frame bar must be vertical";
  couple::Simulation sim(m, "");
  const int coupler = m.machine.find_link("coupler"), rocker = m.machine.find_link("rocker");
  double zc_min = 1e9, zc_max = -1e9, ze_min = 1e9, ze_max = -1e9;
  const double dt = m.scene.time.mbd_dt;
  // Every step, not every log row: the extremes are flat, but sampling must not clip them.
  while (sim.time() < 1.0) {
    sim.advance(sim.time() + dt);
    double zc = (sim.machine().link_state(rocker).pose * m.loops[0].b.point).z();
    double ze = (sim.machine().link_state(coupler).pose * Vec3(0.597, 0, 0)).z();
    zc_min = std::min(zc_min, zc);
    zc_max = std::max(zc_max, zc);
    ze_min = std::min(ze_min, ze);
    ze_max = std::max(ze_max, ze);
  }
  // C at distance b -/+ a from A and c from D: z_C = (L^2 + d^2 - c^2) / (2 d), L = b -/+ a.
  const double d = fb.D.norm();
  auto zc_of = [&](double L) { return (L * L + d * d - fb.c * fb.c) / (2 * d); };
  const double travel = zc_of(fb.b + fb.a) - zc_of(fb.b - fb.a);
  fmt::print(
      "hinge C vertical travel {:.3f} mm simulated, {:.3f} mm closed form ({:.4f} crank lengths); "
      "tip E travels {:.3f} mm\n",
      (zc_max - zc_min) * 1e3, travel * 1e3, travel / fb.a, (ze_max - ze_min) * 1e3);
  EXPECT_NEAR(travel, 0.180066, 1e-5);
  EXPECT_NEAR(zc_max - zc_min, travel, 0.5e-3);
}

TEST(FourBar, PressureAngleFromSpecFormulaMatchesSimulatedJointPositions) {
  model::Model m = testing::compile_scene(fourbar_scene(), {{"time.end", "0.5 s"}});
  FourBar fb = FourBar::from(m);
  const double a = fb.a, c = fb.c, b = fb.b, d = fb.D.norm();
  const int crank_j = m.machine.find_joint("crank");
  const int coupler = m.machine.find_link("coupler"), rocker = m.machine.find_link("rocker");
  const int frame = m.machine.find_link("frame");
  couple::Simulation sim(m, "");
  double worst = 0.0, alpha_max = 0.0;
  int samples = 0;
  sim.on_row = [&](const std::vector<double>&) {
    double theta = sim.machine().joint_position(crank_j);
    // SPEC M1: l = sqrt(a^2 + d^2 - 2 a d cos(theta)),
    // alpha = | acos((l^2 + c^2 - b^2) / (2 l c)) - acos((d^2 + l^2 - a^2) / (2 d l)) |.
    double l = std::sqrt(a * a + d * d - 2 * a * d * std::cos(theta));
    double alpha = std::abs(std::acos((l * l + c * c - b * b) / (2 * l * c)) -
                            std::acos((d * d + l * l - a * a) / (2 * d * l)));
    // The same angles measured on the simulated hinges (world positions of A, B, C, D).
    Vec3 A = sim.machine().link_state(frame).pose.translation();
    Vec3 B = sim.machine().link_state(coupler).pose.translation();
    Vec3 C = sim.machine().link_state(rocker).pose * m.loops[0].b.point;
    Vec3 D = sim.machine().link_state(rocker).pose.translation();
    auto angle = [](const Vec3& u, const Vec3& v) {
      return std::acos(u.normalized().dot(v.normalized()));
    };
    double measured = std::abs(angle(B - D, C - D) - angle(A - D, B - D));
    worst = std::max(worst, std::abs(measured - alpha));
    alpha_max = std::max(alpha_max, alpha);
    ++samples;
  };
  sim.advance(0.5);
  fmt::print(
      "pressure angle (SPEC formula): max {:.3f} deg; worst difference to the simulated hinges "
      "{:.4f} deg "
      "over {} samples\n",
      alpha_max * 180 / kPi, worst * 180 / kPi, samples);
  EXPECT_GT(samples, 50);
  EXPECT_LT(worst * 180 / kPi, 0.05);
}

// Power balance: drive power + hitch power = d/dt (kinetic + potential energy), so the crank
// torque follows from the bodies' motion alone: tau = (dE/dt - F_draft v - F_vert v_z) / omega.
TEST(FourBar, CrankTorqueMatchesPowerBalanceOfTheLinks) {
  model::Model m = testing::compile_scene(fourbar_scene(), {{"time.end", "3 s"}});
  const model::Machine& mc = m.machine;
  const int crank = mc.find_joint("crank");
  const Vec3 g = m.scene.gravity;
  couple::Simulation sim(m, "");
  auto energy = [&]() {
    double e = 0.0;
    for (std::size_t l = 0; l < mc.links.size(); ++l) {
      mbd::LinkState s = sim.machine().link_state(static_cast<int>(l));
      Mat3 I = s.pose.linear() * mc.links[l].inertia * s.pose.linear().transpose();
      e += 0.5 * mc.links[l].mass * s.v.squaredNorm() + 0.5 * s.w.dot(I * s.w) -
           mc.links[l].mass * g.dot(s.com);
    }
    return e;
  };
  const double dt = m.scene.time.mbd_dt;
  sim.advance(1.0);  // past the start
  double e_prev = energy(), sum_sq = 0.0, t_min = 1e9, t_max = -1e9;
  int n = 0;
  while (sim.time() < 3.0 - 0.5 * dt) {
    sim.advance(sim.time() + dt);
    const mbd::Multibody& mb = sim.machine();
    double e = energy();
    double v_z = mb.link_state(mc.root).v.z();
    double tau_balance =
        ((e - e_prev) / dt - mb.hitch_draft() * mb.hitch_speed() - mb.hitch_vertical() * v_z) /
        mb.joint_velocity(crank);
    double tau = mb.drive_effort(0);
    sum_sq += (tau - tau_balance) * (tau - tau_balance);
    t_min = std::min(t_min, tau);
    t_max = std::max(t_max, tau);
    e_prev = e;
    ++n;
  }
  double rms = std::sqrt(sum_sq / n), amplitude = 0.5 * (t_max - t_min);
  fmt::print(
      "crank torque: {:.3f} .. {:.3f} N*m; rms difference to the power balance {:.4f} N*m "
      "({:.3f} % of the amplitude)\n",
      t_min, t_max, rms, 100 * rms / amplitude);
  EXPECT_GT(amplitude, 1.0);
  EXPECT_LT(rms, 0.02 * amplitude);
}

}  // namespace
}  // namespace tilth

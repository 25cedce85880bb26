// The bonded-particle model against closed forms: the incremental law under prescribed
// stretch, twist and bend; breakage at the strength; Euler-Bernoulli cantilever and
// three-point bending; energy and momentum of a free vibrating chain; independence of the
// thread count and of the neighbour re-sorting (docs/bonds.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include <omp.h>

#include <gtest/gtest.h>

#include "dem/bonds/bonds.h"
#include "dem/model.h"
#include "dem/state.h"
#include "dem/step.h"
#include "test_scene.h"

namespace tilth::dem {
namespace {

using test::bond_params;
constexpr double kR = test::kBondR;      // m, sphere radius
constexpr double kRho = test::kBondRho;  // kg/m^3
constexpr double kGap = test::kBondGap;  // m, surface gap of bonded neighbours (no contact)
constexpr double kL = test::kBondL;      // m, bond length (centre distance)
constexpr double kDt = 1.0e-6;           // s (omega_max dt ~ 0.3 for the bonds below)
constexpr double kPi = std::numbers::pi;

Model make_model(double restitution = 0.5, double dt = kDt) {
  return test::bond_model(restitution, dt);
}

std::size_t idx(const State& s, std::uint32_t id) {
  return static_cast<std::size_t>(std::find(s.id.begin(), s.id.end(), id) - s.id.begin());
}

auto all = [](std::size_t) { return true; };

Vec3 v3(const double a[3]) { return Vec3(a[0], a[1], a[2]); }

// Two bonded spheres whose velocities are prescribed (their forces are recorded, then
// zeroed every step, so the velocities never change).
struct Prescribed {
  Model model;
  State s;
  Bonds bonds;
  Vec3 axis;
  Vec3 f_b = Vec3::Zero();  // N, force on sphere 1 (id 1) from bond and contact, last step
  Prescribed(const Vec3& axis_, const BondParams& p, double gap = kGap, double restitution = 0.5)
      : model(make_model(restitution)), axis(axis_.normalized()) {
    s.add_sphere(Vec3::Zero(), kR, kRho, 0);
    s.add_sphere(axis * (2 * kR + gap), kR, kRho, 0);
    EXPECT_EQ(form_bonds(s, bonds, p, all, std::max(2 * gap, 0.1 * kR)), 1u);
  }
  void set(const Vec3& va, const Vec3& vb, const Vec3& wa, const Vec3& wb) {
    for (std::uint32_t id : {0u, 1u}) {
      const std::size_t i = idx(s, id);
      const Vec3& v = id == 0 ? va : vb;
      const Vec3& w = id == 0 ? wa : wb;
      s.vx[i] = v.x(), s.vy[i] = v.y(), s.vz[i] = v.z();
      s.wx[i] = w.x(), s.wy[i] = w.y(), s.wz[i] = w.z();
    }
    s.forces_valid = false;
  }
  // One step; `check` sees the state after the bond pass (positions at the step's end).
  template <class F>
  void run(std::uint64_t steps, F check) {
    StepHooks h;
    h.after_forces = [&](std::uint64_t) {
      const std::size_t b = idx(s, 1);
      f_b = Vec3(s.fx[b], s.fy[b], s.fz[b]);
      check();
      std::fill(s.fx.begin(), s.fx.end(), 0.0);
      std::fill(s.fy.begin(), s.fy.end(), 0.0);
      std::fill(s.fz.begin(), s.fz.end(), 0.0);
      std::fill(s.tx.begin(), s.tx.end(), 0.0);
      std::fill(s.ty.begin(), s.ty.end(), 0.0);
      std::fill(s.tz.begin(), s.tz.end(), 0.0);
    };
    advance_bonded(model, s, bonds, steps, nullptr, h);
  }
  double length() const {
    const std::size_t a = idx(s, 0), b = idx(s, 1);
    return Vec3(s.x[b] - s.x[a], s.y[b] - s.y[a], s.z[b] - s.z[a]).norm();
  }
};

TEST(BondLaw, AxialStretchGivesKnATimesElongation) {
  const BondParams p = bond_params();
  const double ka = p.normal_stiffness * p.area();
  const Vec3 axis = Vec3(1, 2, 3).normalized();
  Prescribed t(axis, p);
  const double l0 = t.length();
  t.set(Vec3::Zero(), 0.01 * axis, Vec3::Zero(), Vec3::Zero());
  double worst = 0.0, worst_f = 0.0, shear = 0.0;
  t.run(2000, [&] {
    const BondHistory& h = t.bonds.history[0];
    const double expect = -ka * (t.length() - l0);  // tension: F_n < 0
    worst = std::max(worst, std::fabs(h.fn - expect) / std::fabs(expect));
    worst_f = std::max(worst_f, (t.f_b - h.fn * axis).norm() / std::fabs(expect));
    shear = std::max(shear, v3(h.ft).norm() + v3(h.mt).norm() + std::fabs(h.mn));
  });
  const BondHistory& h = t.bonds.history[0];
  EXPECT_LT(h.fn, 0.0);
  EXPECT_NEAR(-h.fn, ka * 0.01 * 2000 * kDt, 1e-9 * ka * 0.02 * kDt * 1000);
  EXPECT_LT(worst, 1e-9) << "F_n against k_n A elongation";
  EXPECT_LT(worst_f, 1e-9) << "force on the sphere: F_n along the axis, pulling back";
  EXPECT_LT(shear, 1e-15);
  std::printf("axial: F_n %.6e N, k_n A elongation %.6e N, worst relative error %.2e\n", -h.fn,
              ka * (t.length() - l0), worst);
}

TEST(BondLaw, TwistGivesKtJTimesAngle) {
  const BondParams p = bond_params();
  const double kj = p.shear_stiffness * p.polar();
  const Vec3 axis = Vec3(0.3, -1, 0.5).normalized();
  Prescribed t(axis, p);
  const double omega = 5.0;  // rad/s
  t.set(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), omega * axis);
  std::uint64_t k = 0;
  double worst = 0.0, other = 0.0;
  t.run(1000, [&] {
    ++k;
    const BondHistory& h = t.bonds.history[0];
    const double angle = omega * static_cast<double>(k) * kDt;
    worst = std::max(worst, std::fabs(h.mn + kj * angle) / (kj * angle));
    other = std::max(other, v3(h.ft).norm() + v3(h.mt).norm() + std::fabs(h.fn));
  });
  EXPECT_LT(worst, 1e-12) << "M_n against -k_t J angle";
  EXPECT_LT(other, 1e-15);
  std::printf("twist: M_n %.6e N m at %.4g rad (k_t J angle %.6e), worst relative error %.2e\n",
              t.bonds.history[0].mn, omega * 1000 * kDt, kj * omega * 1000 * kDt, worst);
}

TEST(BondLaw, BendingGivesKnHalfJTimesAngle) {
  const BondParams p = bond_params();
  const double kb = p.normal_stiffness * 0.5 * p.polar();
  const Vec3 axis = Vec3(1, 1, 0).normalized();
  const Vec3 e = Vec3(-1, 1, 0.5).normalized();  // not perpendicular: w_t is its projection
  const Vec3 et = (e - e.dot(axis) * axis);
  Prescribed t(axis, p);
  const double omega = 5.0;  // rad/s, each sphere, opposite senses
  t.set(Vec3::Zero(), Vec3::Zero(), -omega * e, omega * e);
  std::uint64_t k = 0;
  double worst = 0.0;
  t.run(1000, [&] {
    ++k;
    const BondHistory& h = t.bonds.history[0];
    const Vec3 angle = 2.0 * omega * static_cast<double>(k) * kDt * et;  // relative rotation
    worst = std::max(worst, (v3(h.mt) + kb * angle).norm() / (kb * angle.norm()));
  });
  const BondHistory& h = t.bonds.history[0];
  EXPECT_LT(worst, 1e-12) << "M_t against -k_n J/2 angle";
  // Twisting part of the relative spin, and no force: the contact points move together.
  const double twist = 2.0 * omega * 1000 * kDt * e.dot(axis);
  EXPECT_NEAR(h.mn, -p.shear_stiffness * p.polar() * twist, 1e-12 * std::fabs(h.mn));
  EXPECT_LT(v3(h.ft).norm() + std::fabs(h.fn), 1e-15);
  std::printf("bend: |M_t| %.6e N m, worst relative error %.2e\n", v3(h.mt).norm(), worst);
}

TEST(BondLaw, SmallShearGivesKtATimesSlip) {
  const BondParams p = bond_params();
  const double ka = p.shear_stiffness * p.area();
  const Vec3 axis = Vec3(0, 0, 1);
  Prescribed t(axis, p);
  const double v = 0.01;  // m/s along x, 1000 steps: slip 1e-5 m = 5e-3 of the bond length
  t.set(Vec3::Zero(), Vec3(v, 0, 0), Vec3::Zero(), Vec3::Zero());
  t.run(1000, [] {});
  const BondHistory& h = t.bonds.history[0];
  const double slip = v * 1000 * kDt;
  // Exactly: the bond turned by ~slip/L, so F_t's size is k_t A slip to O((slip/L)^2).
  EXPECT_NEAR(v3(h.ft).norm() / (ka * slip), 1.0, 1e-4);
  EXPECT_NEAR(v3(h.ft).dot(v3(h.n)), 0.0, 1e-15) << "F_t stays perpendicular to the axis";
  EXPECT_LT(h.ft[0], 0.0) << "F_t opposes the slip";
}

// Relative motion that grows a stress linearly; returns the stress the bond broke at and
// the stress of the last intact step.
struct BreakResult {
  double last = 0.0, at = 0.0, increment = 0.0;
  std::uint64_t broken = 0;
};

TEST(BondBreak, TensionBreaksAtSigmaMaxThenOnlyContact) {
  BondParams p = bond_params();
  p.normal_strength = 2.0e5;  // Pa: breaks at elongation sigma_max / k_n = 2e-5 m
  const Vec3 axis = Vec3(1, 0, 0);
  Prescribed t(axis, p, 0.0, 1.0);  // touching, elastic contact (no damping)
  const double v = 0.01, area = p.area();
  t.set(Vec3::Zero(), v * axis, Vec3::Zero(), Vec3::Zero());
  double last = 0.0;
  bool broke = false;
  std::uint64_t k = 0, k_break = 0;
  double after = 0.0;
  t.run(4000, [&] {
    ++k;
    if (t.bonds.size() == 1) {
      last = -t.bonds.history[0].fn / area;
    } else if (!broke) {
      broke = true;
      k_break = k;
    } else {
      after = std::max(after, t.f_b.norm());
    }
  });
  ASSERT_TRUE(broke);
  EXPECT_EQ(t.bonds.broken, 1u);
  const double step_increment = p.normal_stiffness * v * kDt;  // Pa per step
  const double at = last + step_increment;
  EXPECT_LE(last, p.normal_strength);
  EXPECT_GT(at, p.normal_strength * (1 - 1e-9));
  EXPECT_NEAR(static_cast<double>(k_break), p.normal_strength / step_increment, 1.0);
  EXPECT_EQ(after, 0.0) << "no force once broken and apart";
  std::printf(
      "tension break: -F_n/A %.6e Pa at the last intact step, %.6e Pa at break, "
      "sigma_max %.6e Pa (step %llu)\n",
      last, at, p.normal_strength, static_cast<unsigned long long>(k_break));
  // Push back into overlap and out again: Hertz only, repulsive, never pulling.
  t.set(Vec3::Zero(), -v * axis, Vec3::Zero(), Vec3::Zero());
  double push = 0.0, pull = 0.0;
  const double l0 = 2 * kR;
  const Model& m = t.model;
  const double e_star = m.pair(0, 0).e_star, r_star = 0.5 * kR;
  double worst = 0.0;
  t.run(6000, [&] {
    const double d = l0 - t.length();
    const double fx = t.f_b.x();
    push = std::max(push, fx);
    pull = std::min(pull, fx);
    if (d > 0) {
      const double hertz = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(d, 1.5);
      worst = std::max(worst, std::fabs(fx - hertz) / hertz);
    }
  });
  EXPECT_GT(push, 0.0) << "the spheres met";
  // And apart again: the force falls to zero, never below.
  t.set(Vec3::Zero(), v * axis, Vec3::Zero(), Vec3::Zero());
  t.run(4000, [&] { pull = std::min(pull, t.f_b.x()); });
  EXPECT_GT(t.length(), l0);
  EXPECT_EQ(pull, 0.0) << "no tensile force after breaking";
  EXPECT_LT(worst, 1e-9) << "plain Hertz contact";
}

// Grows twist or bending at a constant relative spin and returns where the bond broke.
BreakResult break_by_rotation(const BondParams& p, bool twist) {
  const Vec3 axis = Vec3(0, 1, 0);
  const Vec3 e = twist ? axis : Vec3(0, 0, 1);
  Prescribed t(axis, p);
  const double omega = 10.0;  // rad/s per sphere
  t.set(Vec3::Zero(), Vec3::Zero(), -omega * e, omega * e);
  BreakResult r;
  const double j = p.polar();
  auto stress = [&](const BondHistory& h) {
    return twist ? p.torsion_factor * std::fabs(h.mn) * p.radius / j
                 : 2.0 * v3(h.mt).norm() * p.radius / j;
  };
  t.run(2000, [&] {
    if (t.bonds.size() == 1) r.last = stress(t.bonds.history[0]);
  });
  r.broken = t.bonds.broken;
  // Per step: relative rotation 2 omega dt; stress per rotation from the law.
  const double per_angle =
      twist ? p.torsion_factor * p.shear_stiffness * p.radius : p.normal_stiffness * p.radius;
  r.increment = per_angle * 2 * omega * kDt;
  r.at = r.last + r.increment;
  return r;
}

TEST(BondBreak, TwistBreaksAtTauMaxWithSpecTorsionFactor) {
  BondParams p = bond_params();
  p.shear_strength = 1.0e5;  // Pa: breaks at twist tau_max / (2 k_t R_B)
  const BreakResult r = break_by_rotation(p, true);
  EXPECT_EQ(r.broken, 1u);
  EXPECT_LE(r.last, p.shear_strength);
  EXPECT_GT(r.at, p.shear_strength * (1 - 1e-9));
  std::printf("twist break: tau %.6e Pa last intact, tau_max %.6e Pa, step increment %.3e Pa\n",
              r.last, p.shear_strength, r.increment);
}

TEST(BondBreak, BendingBreaksAtSigmaMax) {
  BondParams p = bond_params();
  p.normal_strength = 1.0e5;  // Pa: breaks at bending angle sigma_max / (k_n R_B)
  const BreakResult r = break_by_rotation(p, false);
  EXPECT_EQ(r.broken, 1u);
  EXPECT_LE(r.last, p.normal_strength);
  EXPECT_GT(r.at, p.normal_strength * (1 - 1e-9));
  std::printf("bend break: sigma %.6e Pa last intact, sigma_max %.6e Pa, step increment %.3e Pa\n",
              r.last, p.normal_strength, r.increment);
}

TEST(BondContact, BondedPairAlsoGetsHertzWhenOverlapping) {
  const BondParams p = bond_params();
  const Vec3 axis = Vec3(0, 0, 1);
  Prescribed t(axis, p, 0.0, 1.0);  // touching when bonded
  const double v = 0.01;
  t.set(Vec3::Zero(), -v * axis, Vec3::Zero(), Vec3::Zero());
  const double e_star = t.model.pair(0, 0).e_star, r_star = 0.5 * kR;
  double worst = 0.0;
  t.run(2000, [&] {
    const double d = 2 * kR - t.length();
    const double hertz = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(d, 1.5);
    const double bond = t.bonds.history[0].fn;  // compression > 0 pushes sphere 1 along +z
    worst = std::max(worst, std::fabs(t.f_b.z() - (bond + hertz)) / (bond + hertz));
  });
  EXPECT_LT(worst, 1e-9) << "force = bond + Hertz";
}

TEST(BondDamping, TwoSphereOscillationDecaysAtTheDampingRatio) {
  BondParams p = bond_params();
  p.damping = 0.05;
  const Model model = make_model();
  State s;
  s.add_sphere(Vec3::Zero(), kR, kRho, 0, Vec3(-0.005, 0, 0));
  s.add_sphere(Vec3(kL, 0, 0), kR, kRho, 0, Vec3(0.005, 0, 0));
  Bonds bonds;
  ASSERT_EQ(form_bonds(s, bonds, p, all, 0.5 * kR), 1u);
  // Peaks of the tension -F_n: successive ones fall by exp(-2 pi zeta / sqrt(1 - zeta^2)).
  std::vector<double> peaks;
  double prev2 = 0, prev1 = 0;
  StepHooks h;
  h.after_forces = [&](std::uint64_t) {
    const double cur = -bonds.history[0].fn;
    if (prev1 > prev2 && prev1 >= cur && prev1 > 0) peaks.push_back(prev1);
    prev2 = prev1;
    prev1 = cur;
  };
  advance_bonded(model, s, bonds, 2000, nullptr, h);
  ASSERT_GE(peaks.size(), 4u);
  const double decrement = std::log(peaks[1] / peaks[3]) / 2.0;
  const double zeta = decrement / std::sqrt(4 * kPi * kPi + decrement * decrement);
  EXPECT_NEAR(zeta / p.damping, 1.0, 0.02);
  std::printf("bond damping: zeta %.5f from the decay (set %.5f)\n", zeta, p.damping);
}

// n^3 spheres of radius kR on a cubic lattice of pitch kL (ids = indices).
State cubic_lattice(int n) {
  State s;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) s.add_sphere(kL * Vec3(i, j, k), kR, kRho, 0);
  return s;
}

TEST(BondForm, CubicLatticeGetsFaceNeighboursOnlyAndNoDuplicates) {
  const int n = 6;
  State s = cubic_lattice(n);
  Bonds bonds;
  const std::size_t made = form_bonds(s, bonds, bond_params(), all, 0.2 * kR);
  EXPECT_EQ(made, static_cast<std::size_t>(3 * n * n * (n - 1)));
  EXPECT_EQ(form_bonds(s, bonds, bond_params(), all, 0.2 * kR), 0u) << "no pair twice";
  EXPECT_EQ(bonds.params.size(), 1u);
  // Only the bottom layer: its own face pairs.
  Bonds bottom;
  EXPECT_EQ(
      form_bonds(
          s, bottom, bond_params(), [&](std::size_t i) { return s.z[i] < 0.5 * kL; }, 0.2 * kR),
      static_cast<std::size_t>(2 * n * (n - 1)));
  for (std::size_t b = 0; b < bonds.size(); ++b) EXPECT_LT(bonds.id_a[b], bonds.id_b[b]);
}

// EDEM's contact radius rc (SPEC M2): every pair with centres closer than 2 rc is bonded,
// however far apart the surfaces are. On a cubic lattice of pitch L: 2 rc = 1.5 L takes the
// face (L) and face-diagonal (1.41 L) neighbours, 1.8 L the body diagonals (1.73 L) too.
TEST(BondForm, ContactRadiusBondsCentresCloserThanTwiceIt) {
  const int n = 6;
  State s = cubic_lattice(n);
  const int face = 3 * n * n * (n - 1), diagonal = 6 * n * (n - 1) * (n - 1);
  const int body = 4 * (n - 1) * (n - 1) * (n - 1);
  Bonds planar, all_three;
  EXPECT_EQ(form_bonds(s, planar, bond_params(), all, BondReach::contact_radius(0.75 * kL)),
            static_cast<std::size_t>(face + diagonal));
  EXPECT_EQ(form_bonds(s, all_three, bond_params(), all, BondReach::contact_radius(0.9 * kL)),
            static_cast<std::size_t>(face + diagonal + body));
  double longest = 0.0;
  for (std::size_t b = 0; b < all_three.size(); ++b) {
    const std::uint32_t i = all_three.id_a[b], j = all_three.id_b[b];  // ids = indices here
    longest = std::max(longest, Vec3(s.x[j] - s.x[i], s.y[j] - s.y[i], s.z[j] - s.z[i]).norm());
  }
  EXPECT_NEAR(longest, std::sqrt(3.0) * kL, 1e-12);
  // Both limits at once: the tighter one decides.
  Bonds both;
  EXPECT_EQ(form_bonds(s, both, bond_params(), all, BondReach{0.2 * kR, 1.8 * kL}),
            static_cast<std::size_t>(face));
  EXPECT_THROW(form_bonds(s, both, bond_params(), all, BondReach{}), std::invalid_argument);
}

// A straight row of n + 1 bonded spheres along x (centre distance kL).
void add_row(State& s, int n) {
  for (int m = 0; m <= n; ++m) s.add_sphere(Vec3(m * kL, 0, 0), kR, kRho, 0);
}

// Beam theory for the row: E I = k_n (J/2) L (docs/bonds.md, "Beams").
double bending_stiffness(const BondParams& p) { return p.normal_stiffness * 0.5 * p.polar() * kL; }

// Static tip deflection of a clamped row of n bonds under end load P, summed bond by bond
// (bending rotation of each bond and its shear slip): the beam formula's discrete form.
double discrete_cantilever(const BondParams& p, int n, double load) {
  const double nn = n;
  return load * kL * kL / (p.normal_stiffness * 0.5 * p.polar()) * (nn * nn * nn / 3 - nn / 12) +
         nn * load / (p.shear_stiffness * p.area());
}

// Quasi-static loading with a test-only viscous drag c m v on every sphere (critical for the
// first beam mode) in the after_forces hook; `fix` zeroes the constrained force components.
template <class Fix>
void settle(const Model& model, State& s, Bonds& bonds, double drag, std::uint64_t steps, Fix fix) {
  StepHooks h;
  h.after_forces = [&](std::uint64_t) {
    test::viscous_drag(s, drag);
    fix();
  };
  advance_bonded(model, s, bonds, steps, nullptr, h);
}

TEST(BondBeam, CantileverDeflectsAsEulerBernoulli) {
  const BondParams p = bond_params();
  const Model model = make_model();
  const int n = 10;
  State s;
  add_row(s, n);
  Bonds bonds;
  ASSERT_EQ(form_bonds(s, bonds, p, all, 0.5 * kR), static_cast<std::size_t>(n));
  const double ei = bending_stiffness(p), len = n * kL;
  const double load = 1e-3 * len * 3 * ei / (len * len * len);  // tip deflection 1e-3 length
  // First mode of a clamped-free beam, 1.875^2 sqrt(EI / (mu l^4)), mu = m / L.
  const double mu = s.mass[0] / kL;
  const double w1 = 1.8751 * 1.8751 * std::sqrt(ei / (mu * std::pow(len, 4)));
  settle(model, s, bonds, 2 * w1, 60000, [&] {
    const std::size_t root = idx(s, 0), tip = idx(s, static_cast<std::uint32_t>(n));
    s.fz[tip] -= load;
    s.fx[root] = s.fy[root] = s.fz[root] = 0;
    s.tx[root] = s.ty[root] = s.tz[root] = 0;
  });
  const std::size_t tip = idx(s, static_cast<std::uint32_t>(n));
  const double sim = -s.z[tip];
  const double theory = load * len * len * len / (3 * ei);
  const double discrete = discrete_cantilever(p, n, load);
  EXPECT_LT(std::fabs(s.vz[tip]) * (1 / w1), 1e-4 * sim) << "not settled";
  EXPECT_NEAR(sim / theory, 1.0, 0.05) << "Euler-Bernoulli P l^3 / (3 E I)";
  EXPECT_NEAR(sim / discrete, 1.0, 2e-3) << "bond-by-bond sum";
  // The deflection line, w(x) = P x^2 (3 l - x) / (6 E I) (Euler-Bernoulli).
  double line = 0.0;
  for (int m = 2; m <= n; ++m) {
    const double x = m * kL;
    const double w = -s.z[idx(s, static_cast<std::uint32_t>(m))];
    const double eb = load * x * x * (3 * len - x) / (6 * ei);
    line = std::max(line, std::fabs(w / eb - 1));
    std::printf("cantilever line: x/l %.2f  w %.5e m  Euler-Bernoulli %.5e m  (%+.2f %%)\n",
                x / len, w, eb, 100 * (w / eb - 1));
  }
  EXPECT_LT(line, 0.05) << "deflection line";
  std::printf(
      "cantilever: tip deflection %.6e m, Euler-Bernoulli %.6e m (%+.3f %%), "
      "bond-by-bond %.6e m (%+.3f %%)\n",
      sim, theory, 100 * (sim / theory - 1), discrete, 100 * (sim / discrete - 1));
}

TEST(BondBeam, ThreePointBendingDeflectsAsEulerBernoulli) {
  const BondParams p = bond_params();
  const Model model = make_model();
  const int n = 20;  // bonds between the supports (spheres 0 and n), load on sphere n / 2
  State s;
  add_row(s, n);
  Bonds bonds;
  ASSERT_EQ(form_bonds(s, bonds, p, all, 0.5 * kR), static_cast<std::size_t>(n));
  const double ei = bending_stiffness(p), span = n * kL;
  const double load = 1e-3 * span * 48 * ei / (span * span * span);  // deflection 1e-3 span
  const double mu = s.mass[0] / kL;
  const double w1 = kPi * kPi * std::sqrt(ei / (mu * std::pow(span, 4)));
  settle(model, s, bonds, 2 * w1, 90000, [&] {
    const std::size_t a = idx(s, 0), b = idx(s, static_cast<std::uint32_t>(n));
    const std::size_t mid = idx(s, static_cast<std::uint32_t>(n / 2));
    s.fz[mid] -= load;
    s.fz[a] = s.fz[b] = 0;  // supports: pinned (a) and roller (b), free to turn
    s.fx[a] = s.fy[a] = s.fy[b] = 0;
  });
  const double sim = s.z[idx(s, 0)] - s.z[idx(s, static_cast<std::uint32_t>(n / 2))];
  const double theory = load * span * span * span / (48 * ei);
  // By symmetry two cantilevers of n/2 bonds carrying P/2, clamped at the middle sphere.
  const double discrete = discrete_cantilever(p, n / 2, 0.5 * load);
  EXPECT_NEAR(sim / theory, 1.0, 0.05) << "Euler-Bernoulli P l^3 / (48 E I)";
  EXPECT_NEAR(sim / discrete, 1.0, 2e-3) << "bond-by-bond sum";
  std::printf(
      "three-point: mid deflection %.6e m, Euler-Bernoulli %.6e m (%+.3f %%), "
      "bond-by-bond %.6e m (%+.3f %%)\n",
      sim, theory, 100 * (sim / theory - 1), discrete, 100 * (sim / discrete - 1));
}

// A free chain of n + 1 spheres tumbling and spinning as a whole, with random velocities on
// top (seeded): vibrates in every mode of the bonds.
void vibrating_chain(State& s, int n, unsigned seed, const Vec3& drift) {
  add_row(s, n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec3 omega(80.0, 0.0, 60.0);  // rad/s: spin about the chain and tumbling
  const Vec3 c(0.5 * n * kL, 0, 0);
  for (std::size_t i = 0; i < s.n; ++i) {
    const Vec3 v =
        drift + omega.cross(Vec3(s.x[i], s.y[i], s.z[i]) - c) + 0.05 * Vec3(u(rng), u(rng), u(rng));
    const Vec3 w = omega + 50.0 * Vec3(u(rng), u(rng), u(rng));
    s.vx[i] = v.x(), s.vy[i] = v.y(), s.vz[i] = v.z();
    s.wx[i] = w.x(), s.wy[i] = w.y(), s.wz[i] = w.z();
  }
}

Vec3 angular_momentum(const State& s) {
  Vec3 l = Vec3::Zero();
  for (std::size_t i = 0; i < s.n; ++i)
    l += s.mass[i] * Vec3(s.x[i], s.y[i], s.z[i]).cross(Vec3(s.vx[i], s.vy[i], s.vz[i])) +
         s.inertia[i] * Vec3(s.wx[i], s.wy[i], s.wz[i]);
  return l;
}

struct EnergyRun {
  double e0 = 0, e_bond_max = 0;            // J
  double max_dev = 0, first = 0, last = 0;  // J, max |E - E0|: all, first and last quarter
  double p_dev = 0, l_dev = 0;              // kg m/s, -: momentum change, angular (relative)
  std::uint64_t broken = 0;
};

// The free chain over 50 ms (~300 periods of its slowest bending mode; it turns ~5 rad
// about each axis), total energy sampled every 1/200 of the run.
EnergyRun chain_energy(double dt) {
  const Model model = make_model(0.5, dt);
  State s;
  vibrating_chain(s, 7, 42, Vec3::Zero());
  Bonds bonds;
  EXPECT_EQ(form_bonds(s, bonds, bond_params(), all, 0.5 * kR), 7u);
  EnergyRun r;
  r.e0 = s.kinetic_energy() + bonds.energy();
  const Vec3 p0 = s.momentum(), l0 = angular_momentum(s);
  const int chunks = 200;
  const auto per_chunk = static_cast<std::uint64_t>(std::llround(0.05 / dt / chunks));
  for (int c = 0; c < chunks; ++c) {
    advance_bonded(model, s, bonds, per_chunk);  // ends with synchronous velocities
    const double dev = std::fabs(s.kinetic_energy() + bonds.energy() - r.e0);
    r.max_dev = std::max(r.max_dev, dev);
    if (c < chunks / 4) r.first = std::max(r.first, dev);
    if (c >= 3 * chunks / 4) r.last = std::max(r.last, dev);
    r.e_bond_max = std::max(r.e_bond_max, bonds.energy());
    r.l_dev = std::max(r.l_dev, (angular_momentum(s) - l0).norm() / l0.norm());
    r.p_dev = std::max(r.p_dev, (s.momentum() - p0).norm());
  }
  r.broken = bonds.broken;
  return r;
}

TEST(BondEnergy, UndampedChainConservesEnergyAndMomentum) {
  const EnergyRun coarse = chain_energy(0.5 * kDt), fine = chain_energy(0.25 * kDt);
  for (const EnergyRun* r : {&coarse, &fine}) {
    EXPECT_EQ(r->broken, 0u);
    EXPECT_GT(r->e_bond_max, 0.01 * r->e0) << "the bonds do work";
    // Bounded against the energy that flows through the bonds, and no growth.
    EXPECT_LT(r->max_dev, 2e-3 * r->e_bond_max) << "energy bounded";
    EXPECT_LT(r->last, 2.0 * r->first + 1e-6 * r->e_bond_max) << "no growth";
    EXPECT_LT(r->p_dev, 1e-12 * r->e0 / 0.1) << "momentum (round-off)";
    EXPECT_LT(r->l_dev, 1e-10) << "angular momentum (round-off)";
  }
  // The error is the integrator's (second order in dt), not a leak of the law.
  EXPECT_GT(coarse.max_dev / fine.max_dev, 2.5);
  for (const EnergyRun* r : {&coarse, &fine})
    std::printf(
        "energy (dt %s): E0 %.4e J, max bond energy %.3e J, max |E - E0| %.2e of E0 = "
        "%.2e of the max bond energy (first quarter %.2e, last %.2e); momentum %.1e "
        "kg m/s, angular momentum %.1e relative\n",
        r == &coarse ? "0.5 us" : "0.25 us", r->e0, r->e_bond_max, r->max_dev / r->e0,
        r->max_dev / r->e_bond_max, r->first / r->e_bond_max, r->last / r->e_bond_max, r->p_dev,
        r->l_dev);
}

// A 3-D block of bonded spheres set shaking; returns positions and bond forces by id.
std::vector<double> shake_block(int threads) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  EXPECT_EQ(omp_get_max_threads(), threads);
  const Model model = make_model();
  State s;
  const int n = 8;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) s.add_sphere(kL * Vec3(i, j, k), kR, kRho, 0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < s.n; ++i) {
    s.vx[i] = 0.05 * u(rng), s.vy[i] = 0.05 * u(rng), s.vz[i] = 0.05 * u(rng);
    s.wx[i] = 50 * u(rng), s.wy[i] = 50 * u(rng), s.wz[i] = 50 * u(rng);
  }
  Bonds bonds;
  form_bonds(s, bonds, bond_params(), all, 0.2 * kR);
  bonds.parallel_min = 0;  // the bond pass in parallel whatever its size
  advance_bonded(model, s, bonds, 500);
  std::vector<double> out;
  for (std::uint32_t id = 0; id < s.next_id; ++id) {
    const std::size_t i = idx(s, id);
    out.insert(out.end(), {s.x[i], s.y[i], s.z[i], s.wx[i], s.wy[i], s.wz[i]});
  }
  for (const BondHistory& h : bonds.history)
    out.insert(out.end(), {h.fn, h.ft[0], h.ft[1], h.ft[2], h.mn, h.mt[0], h.mt[1], h.mt[2]});
  omp_set_num_threads(before);
  return out;
}

TEST(BondThreads, OneAndTwoThreadsGiveTheSameResults) {
  const std::vector<double> one = shake_block(1), two = shake_block(2);
  ASSERT_EQ(one.size(), two.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < one.size(); ++k) differ += one[k] != two[k] ? 1 : 0;
  EXPECT_EQ(differ, 0u) << "bitwise equal";
}

TEST(BondRebuild, BondsFollowParticlesThroughResorting) {
  // The same vibrating chain at rest and sweeping past a row of loose spheres at 2 m/s:
  // the moving one is re-sorted at every rebuild, its bond forces must not change
  // (Galilean invariance, to round-off).
  const Model model = make_model();
  auto make = [&](const Vec3& drift, State& s, Bonds& bonds) {
    vibrating_chain(s, 5, 3, drift);
    for (int m = 0; m < 20; ++m) s.add_sphere(Vec3(m * 2.5 * kL, 0, 8 * kR), kR, kRho, 0);
    ASSERT_EQ(form_bonds(
                  s, bonds, bond_params(), [](std::size_t i) { return i < 6; }, 0.5 * kR),
              5u);
  };
  State rest, moving;
  Bonds b_rest, b_moving;
  make(Vec3::Zero(), rest, b_rest);
  make(Vec3(2.0, 0.0, 0.0), moving, b_moving);
  bool resorted = false;
  double worst = 0.0, scale = 0.0;
  for (int c = 0; c < 50; ++c) {
    advance_bonded(model, rest, b_rest, 200);
    advance_bonded(model, moving, b_moving, 200);
    for (std::size_t i = 0; i < moving.n; ++i) resorted |= moving.id[i] != i;
    for (std::size_t b = 0; b < b_rest.size(); ++b) {
      const BondHistory &r = b_rest.history[b], &m = b_moving.history[b];
      scale = std::max(scale, std::fabs(r.fn) + v3(r.ft).norm());
      worst = std::max(worst, std::fabs(r.fn - m.fn) + (v3(r.ft) - v3(m.ft)).norm());
    }
  }
  EXPECT_TRUE(resorted) << "the test must re-sort the particles";
  EXPECT_GT(moving.nl.builds, rest.nl.builds + 20);
  EXPECT_LT(worst, 1e-6 * scale);
  std::printf("re-sort: %llu rebuilds (at rest %llu), bond force difference %.2e of %.3e N\n",
              static_cast<unsigned long long>(moving.nl.builds),
              static_cast<unsigned long long>(rest.nl.builds), worst, scale);
}

TEST(BondRemove, BondsOfARemovedParticleAreDroppedNotBroken) {
  const Model model = make_model();
  State s;
  add_row(s, 4);
  Bonds bonds;
  ASSERT_EQ(form_bonds(s, bonds, bond_params(), all, 0.5 * kR), 4u);
  advance_bonded(model, s, bonds, 10);
  s.remove_where([&](std::size_t i) { return s.id[i] == 2; });
  advance_bonded(model, s, bonds, 10);
  EXPECT_EQ(bonds.size(), 2u);
  EXPECT_EQ(bonds.lost, 2u);
  EXPECT_EQ(bonds.broken, 0u);
  EXPECT_LT(bonds.find(0, 1), bonds.size());
  EXPECT_LT(bonds.find(4, 3), bonds.size());
}

}  // namespace
}  // namespace tilth::dem

// The bonds' highest natural frequency (Lanczos on the mass-normalised linearised stiffness,
// Gershgorin bound) and the time step it allows (see bond_timestep.h).
#include "dem/bonds/bond_timestep.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <Eigen/Dense>

namespace tilth::dem {

namespace {

constexpr std::uint32_t kUnbonded = 0xffffffffu;

inline void cross(const double a[3], const double b[3], double r[3]) {
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}

inline double dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

}  // namespace

BondStiffness::BondStiffness(const State& s, const Bonds& bonds) {
  // Own id -> index map: the estimate must not touch the bonds' cache (bonds.cpp).
  std::vector<std::uint32_t> of_id(s.next_id, kUnbonded);
  for (std::size_t i = 0; i < s.n; ++i) of_id[s.id[i]] = static_cast<std::uint32_t>(i);
  auto index = [&](std::uint32_t id) { return id < s.next_id ? of_id[id] : kUnbonded; };
  // Bonded spheres numbered in state order (locality of the products).
  std::vector<std::uint32_t> number(s.n, kUnbonded);
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    const std::uint32_t ia = index(bonds.id_a[b]), ib = index(bonds.id_b[b]);
    if (ia == kUnbonded || ib == kUnbonded) continue;
    number[ia] = number[ib] = 0;
  }
  for (std::size_t i = 0; i < s.n; ++i)
    if (number[i] == 0) {
      number[i] = static_cast<std::uint32_t>(index_.size());
      index_.push_back(static_cast<std::uint32_t>(i));
      su_.push_back(1.0 / std::sqrt(s.mass[i]));
      sr_.push_back(1.0 / std::sqrt(s.inertia[i]));
    }
  links_.reserve(bonds.size());
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    const std::uint32_t ia = index(bonds.id_a[b]), ib = index(bonds.id_b[b]);
    if (ia == kUnbonded || ib == kUnbonded) continue;
    const BondConstants& c = bonds.constants[bonds.kind[b]];
    Link l;
    l.a = number[ia];
    l.b = number[ib];
    const double d[3] = {s.x[ib] - s.x[ia], s.nl.periodic.dy(s.y[ib] - s.y[ia]), s.z[ib] - s.z[ia]};
    const double len = std::sqrt(dot(d, d));
    for (int k = 0; k < 3; ++k) l.n[k] = d[k] / len;
    // Lever arms as the bond law: l_k = R_k - ov/2, ov = R_a + R_b - L.
    const double ov = s.radius[ia] + s.radius[ib] - len;
    l.la = s.radius[ia] - 0.5 * ov;
    l.lb = s.radius[ib] - 0.5 * ov;
    l.kna = c.kna;
    l.kta = c.kta;
    l.ktj = c.ktj;
    l.knj = c.knj;
    const double ms = s.mass[ia] * s.mass[ib] / (s.mass[ia] + s.mass[ib]);
    const double is = s.inertia[ia] * s.inertia[ib] / (s.inertia[ia] + s.inertia[ib]);
    // c/k = 2 zeta sqrt(m*/k) per spring (bond_law.h damping); kept as zeta sqrt(m*/k).
    l.damp_per_omega = c.damping * std::max({std::sqrt(ms / c.kna), std::sqrt(ms / c.kta),
                                             std::sqrt(is / c.ktj), std::sqrt(is / c.knj)});
    links_.push_back(l);
  }
}

void BondStiffness::apply(std::span<const double> x, std::span<double> y) const {
  std::fill(y.begin(), y.end(), 0.0);
  for (const Link& l : links_) {
    const double* xa = &x[6 * static_cast<std::size_t>(l.a)];
    const double* xb = &x[6 * static_cast<std::size_t>(l.b)];
    const double sua = su_[l.a], sra = sr_[l.a], sub = su_[l.b], srb = sr_[l.b];
    // q = M^-1/2 x: displacements and turns of the two spheres.
    const double arm[3] = {l.la * sra * xa[3] + l.lb * srb * xb[3],
                           l.la * sra * xa[4] + l.lb * srb * xb[4],
                           l.la * sra * xa[5] + l.lb * srb * xb[5]};
    double nxa[3];
    cross(l.n, arm, nxa);
    // d_c = u_b - u_a + n x (l_a th_a + l_b th_b); f = k_t A d_c + (k_n - k_t) A (n.d_c) n.
    const double dc[3] = {sub * xb[0] - sua * xa[0] + nxa[0], sub * xb[1] - sua * xa[1] + nxa[1],
                          sub * xb[2] - sua * xa[2] + nxa[2]};
    const double dn = dot(l.n, dc);
    const double f[3] = {l.kta * dc[0] + (l.kna - l.kta) * dn * l.n[0],
                         l.kta * dc[1] + (l.kna - l.kta) * dn * l.n[1],
                         l.kta * dc[2] + (l.kna - l.kta) * dn * l.n[2]};
    // th = th_b - th_a; m = k_n J/2 th + (k_t J - k_n J/2) (n.th) n.
    const double th[3] = {srb * xb[3] - sra * xa[3], srb * xb[4] - sra * xa[4],
                          srb * xb[5] - sra * xa[5]};
    const double tn = dot(l.n, th);
    const double m[3] = {l.knj * th[0] + (l.ktj - l.knj) * tn * l.n[0],
                         l.knj * th[1] + (l.ktj - l.knj) * tn * l.n[1],
                         l.knj * th[2] + (l.ktj - l.knj) * tn * l.n[2]};
    double nf[3];
    cross(l.n, f, nf);
    double* ya = &y[6 * static_cast<std::size_t>(l.a)];
    double* yb = &y[6 * static_cast<std::size_t>(l.b)];
    for (int k = 0; k < 3; ++k) {
      ya[k] -= sua * f[k];
      ya[3 + k] -= sra * (l.la * nf[k] + m[k]);
      yb[k] += sub * f[k];
      yb[3 + k] += srb * (m[k] - l.lb * nf[k]);
    }
  }
}

double BondStiffness::gershgorin() const {
  std::vector<double> row(dim(), 0.0);
  for (const Link& l : links_) {
    // The bond's block S (B^T Kt B + R^T Km R) S, B = [-I, l_a [n]x, I, l_b [n]x],
    // R = [0, -I, 0, I], S = diag(1/sqrt(m_a), 1/sqrt(I_a), 1/sqrt(m_b), 1/sqrt(I_b)).
    const Eigen::Vector3d n(l.n[0], l.n[1], l.n[2]);
    const Eigen::Matrix3d nn = n * n.transpose(), id = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d nx;
    nx << 0, -n.z(), n.y(), n.z(), 0, -n.x(), -n.y(), n.x(), 0;
    const Eigen::Matrix3d kt = l.kna * nn + l.kta * (id - nn);
    const Eigen::Matrix3d km = l.ktj * nn + l.knj * (id - nn);
    Eigen::Matrix<double, 3, 12> b, r;
    b << -id, l.la * nx, id, l.lb * nx;
    r << Eigen::Matrix3d::Zero(), -id, Eigen::Matrix3d::Zero(), id;
    Eigen::Matrix<double, 12, 1> sc;
    sc << Eigen::Vector3d::Constant(su_[l.a]), Eigen::Vector3d::Constant(sr_[l.a]),
        Eigen::Vector3d::Constant(su_[l.b]), Eigen::Vector3d::Constant(sr_[l.b]);
    const Eigen::Matrix<double, 12, 12> k =
        sc.asDiagonal() * (b.transpose() * kt * b + r.transpose() * km * r) * sc.asDiagonal();
    const Eigen::Matrix<double, 12, 1> sums = k.cwiseAbs().rowwise().sum();
    for (int i = 0; i < 12; ++i)
      row[6 * static_cast<std::size_t>(i < 6 ? l.a : l.b) + static_cast<std::size_t>(i % 6)] +=
          sums(i);
  }
  return row.empty() ? 0.0 : *std::max_element(row.begin(), row.end());
}

double BondStiffness::damping_ratio(double omega) const {
  double r = 0.0;
  for (const Link& l : links_) r = std::max(r, l.damp_per_omega);
  return omega * r;
}

double largest_eigenvalue(const BondStiffness& a, int steps, std::uint64_t seed, double& residual,
                          int& steps_made) {
  residual = 0.0;
  steps_made = 0;
  const std::size_t n = a.dim();
  if (n == 0 || steps < 1) return 0.0;
  // Start vector from a fixed-seed 64-bit LCG (Knuth's MMIX constants): the same on every
  // platform, unlike std::uniform_real_distribution.
  std::vector<double> v(n), vp(n, 0.0), w(n);
  std::uint64_t st = seed;
  for (double& e : v) {
    st = st * 6364136223846793005ull + 1442695040888963407ull;
    e = static_cast<double>(st >> 11) * 0x1.0p-53 - 0.5;
  }
  const double v0 = std::sqrt(dot(v, v));
  for (double& e : v) e /= v0;
  // Lanczos (Golub & Van Loan, Matrix Computations, 3rd ed., sec. 9.1): A V = V T + beta v e^T.
  std::vector<double> alpha, beta;
  double beta_prev = 0.0, scale = 0.0;
  for (int j = 0; j < steps; ++j) {
    a.apply(v, w);
    const double al = dot(w, v);
    for (std::size_t i = 0; i < n; ++i) w[i] -= al * v[i] + beta_prev * vp[i];
    const double bt = std::sqrt(dot(w, w));
    alpha.push_back(al);
    beta.push_back(bt);
    scale = std::max(scale, std::fabs(al) + bt + beta_prev);
    // Why stop: an invariant subspace (small systems), T's eigenvalues are A's then.
    if (bt <= 1e-8 * scale) break;
    vp.swap(v);
    for (std::size_t i = 0; i < n; ++i) v[i] = w[i] / bt;
    beta_prev = bt;
  }
  const auto k = static_cast<Eigen::Index>(alpha.size());
  steps_made = static_cast<int>(k);
  const Eigen::VectorXd d = Eigen::Map<const Eigen::VectorXd>(alpha.data(), k);
  const Eigen::VectorXd e = Eigen::Map<const Eigen::VectorXd>(beta.data(), k - 1);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es;
  es.computeFromTridiagonal(d, e, Eigen::ComputeEigenvectors);
  const double theta = es.eigenvalues()(k - 1);  // ascending
  // Residual of the Ritz pair: |A y - theta y| = beta_k |s_k| (Golub & Van Loan, sec. 9.1.4).
  residual = theta > 0.0 ? beta.back() * std::fabs(es.eigenvectors()(k - 1, k - 1)) / theta : 0.0;
  return theta;
}

BondStepEstimate estimate_bond_time_step(const State& state, const Bonds& bonds, int steps) {
  const BondStiffness a(state, bonds);
  BondStepEstimate e;
  e.bonds = a.bonds();
  const double lambda = largest_eigenvalue(a, steps, 1, e.residual, e.steps);
  e.omega_max = std::sqrt(std::max(lambda, 0.0));
  e.omega_bound = std::sqrt(a.gershgorin());
  e.damping = a.damping_ratio(e.omega_max);
  // Central difference with damping ratio z: omega dt <= 2 (sqrt(1 + z^2) - z) (Belytschko,
  // Liu & Moran 2000, Nonlinear Finite Elements, sec. 6.2); z = 0: omega dt <= 2.
  e.verlet_dt = e.omega_max > 0.0
                    ? 2.0 / e.omega_max * (std::sqrt(1.0 + e.damping * e.damping) - e.damping)
                    : std::numeric_limits<double>::infinity();
  e.stable_dt = kBondLimit * e.verlet_dt;
  return e;
}

std::string BondStepEstimate::describe() const {
  return fmt::format(
      "bonds' highest natural frequency omega_max {:.4g} rad/s ({} bonds; Lanczos {} steps, "
      "residual {:.1e}; Gershgorin bound {:.4g} rad/s){}, Verlet limit {:.4g} s, largest dt "
      "accepted {:.4g} s ({} of it)",
      omega_max, bonds, steps, residual, omega_bound,
      damping > 0.0 ? fmt::format(", highest mode's damping ratio <= {:.3g}", damping) : "",
      verlet_dt, stable_dt, kBondLimit);
}

BondStepEstimate check_bond_time_step(const Model& model, const State& state, const Bonds& bonds,
                                      const SourceLocation& where) {
  const BondStepEstimate e = estimate_bond_time_step(state, bonds);
  const double limit = model.spec().dt_safety * e.stable_dt;
  if (model.dt() > limit)
    throw InputError(
        where, fmt::format("dem: time step {:.4g} s is above the stable range of the bonds: "
                           "omega_max dt = {:.3g} (Verlet is unstable above 2, tilth accepts "
                           "{:.3g}); {}; use dt <= {:.4g} s (dt: auto does not see the bonds), "
                           "or softer bonds (k_n, k_t, R_B) or heavier spheres",
                           model.dt(), e.omega_max * model.dt(), e.omega_max * limit, e.describe(),
                           limit));
  return e;
}

}  // namespace tilth::dem

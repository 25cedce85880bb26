// The parallel bond of the bonded-particle model (Potyondy & Cundall 2004, as EDEM's BPM and
// SPEC M3 state it): incremental normal/shear force and twisting/bending moment of one bond,
// and its breakage test. Pure functions of one bond; the pass over all bonds is bonds.cpp.
#pragma once

#include <cmath>
#include <numbers>

namespace tilth::dem {

// Parameters of one kind of bond (SPEC M3 "Bond law"; docs/bonds.md).
struct BondParams {
  double normal_stiffness = 0.0;  // N/m^3, k_n (stiffness per area)
  double shear_stiffness = 0.0;   // N/m^3, k_t
  double normal_strength = 0.0;   // Pa, sigma_max
  double shear_strength = 0.0;    // Pa, tau_max
  double radius = 0.0;            // m, R_B (bond cross-section radius)
  // -, damping ratio zeta of a viscous term added to the applied force and moment (not to
  // the elastic history, not to the breakage test); 0 (default) as in EDEM's BPM.
  double damping = 0.0;
  // -, factor c of the torsion term of the shear test tau = |F_t|/A + c |M_n| R_B / J.
  // SPEC M3 writes c = 2; Potyondy & Cundall 2004 (torsional shear stress M_n R / J) have 1.
  double torsion_factor = 2.0;

  // A = pi R_B^2 (m^2); J = pi R_B^4 / 2 (m^4), the bending moment of area being J/2.
  double area() const { return std::numbers::pi * radius * radius; }
  double polar() const { return 0.5 * std::numbers::pi * radius * radius * radius * radius; }
};

// What the update needs of BondParams, derived once per kind of bond (no division per bond).
struct BondConstants {
  double kna, kta;            // N/m, k_n A and k_t A
  double ktj, knj;            // N m, k_t J and k_n J/2
  double inv_area;            // 1/m^2
  double bend, torsion;       // 1/m^3: 2 R_B / J and c R_B / J
  double sigma_max, tau_max;  // Pa
  double damping;             // -
  explicit BondConstants(const BondParams& p)
      : kna(p.normal_stiffness * p.area()),
        kta(p.shear_stiffness * p.area()),
        ktj(p.shear_stiffness * p.polar()),
        knj(p.normal_stiffness * 0.5 * p.polar()),
        inv_area(1.0 / p.area()),
        bend(2.0 * p.radius / p.polar()),
        torsion(p.torsion_factor * p.radius / p.polar()),
        sigma_max(p.normal_strength),
        tau_max(p.shear_strength),
        damping(p.damping) {}
};

// Elastic state of one bond, zero when it forms. Force and moment act on the second sphere
// (b); the first (a) gets minus them. n points from a to b.
struct BondHistory {
  double fn = 0.0;    // N, normal force (> 0 compression: pushes b away from a)
  double ft[3] = {};  // N, shear force on b, perpendicular to n
  double mn = 0.0;    // N m, twisting moment on b about n
  double mt[3] = {};  // N m, bending moment on b, perpendicular to n
  double n[3] = {};   // -, bond axis at the last update (unit, a -> b)
};

namespace bond_detail {

// The smallest rotation taking unit p to unit q (Rodrigues with the unnormalised axis
// k = p x q: u' = c u + k x u + k (k.u) / (1 + c), c = p.q; requires c > -1).
struct Turn {
  double k[3], c, inv;  // -, axis times sine, cosine, 1 / (1 + c)
  Turn(const double p[3], const double q[3])
      : k{p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]},
        c(p[0] * q[0] + p[1] * q[1] + p[2] * q[2]),
        inv(1.0 / (1.0 + c)) {}
  void apply(double u[3]) const {
    const double ku = (k[0] * u[0] + k[1] * u[1] + k[2] * u[2]) * inv;
    const double r[3] = {c * u[0] + k[1] * u[2] - k[2] * u[1] + ku * k[0],
                         c * u[1] + k[2] * u[0] - k[0] * u[2] + ku * k[1],
                         c * u[2] + k[0] * u[1] - k[1] * u[0] + ku * k[2]};
    u[0] = r[0];
    u[1] = r[1];
    u[2] = r[2];
  }
};

// Rotates u (perpendicular to unit m) about m by the angle whose cosine and sine are given.
inline void spin(const double m[3], double cs, double sn, double u[3]) {
  const double r[3] = {cs * u[0] + sn * (m[1] * u[2] - m[2] * u[1]),
                       cs * u[1] + sn * (m[2] * u[0] - m[0] * u[2]),
                       cs * u[2] + sn * (m[0] * u[1] - m[1] * u[0])};
  u[0] = r[0];
  u[1] = r[1];
  u[2] = r[2];
}

// Removes the component of u along unit m (round-off of the rotations).
inline void project_out(const double m[3], double u[3]) {
  const double d = u[0] * m[0] + u[1] * m[1] + u[2] * m[2];
  u[0] -= d * m[0];
  u[1] -= d * m[1];
  u[2] -= d * m[2];
}

}  // namespace bond_detail

// What one bond needs of its two spheres: a is the first, b the second. Velocities are the
// half-step ones v(t + dt/2) of the step that brought the positions to t + dt (central
// difference: v dt is exactly the displacement of the step).
struct BondKinematics {
  double d[3];            // m, x_b - x_a at t + dt
  double va[3], vb[3];    // m/s
  double wa[3], wb[3];    // rad/s
  double ra, rb;          // m, sphere radii
  double ma, mb, ia, ib;  // kg, kg m^2: masses and moments of inertia
};

// Force and torques to apply: f on b (a gets -f), torques on a and on b.
struct BondLoad {
  double f[3];
  double ta[3], tb[3];
};

struct ParallelBond {
  // One step of the incremental law (SPEC M3; Potyondy & Cundall 2004, parallel bond):
  //   dF_n = -k_n A v_n dt,  dF_t = -k_t A v_t dt,  dM_n = -k_t J w_n dt,
  //   dM_t = -k_n (J/2) w_t dt,   v, w of b relative to a at the bond's contact point.
  // Before the increment the stored shear force and bending moment are turned with the
  // bond: the smallest rotation from the last axis to the mid-step axis plus half the
  // pair's mean spin about it; after, on to the new axis likewise (docs/bonds.md).
  // Returns false when the bond breaks (then `out` is not written):
  //   sigma = -F_n/A + 2 |M_t| R_B / J > sigma_max  or
  //   tau   = |F_t|/A + c |M_n| R_B / J > tau_max   (SPEC M3, magnitudes; tension F_n < 0).
  static inline bool update(const BondConstants& p, const BondKinematics& k, double dt,
                            BondHistory& h, BondLoad& out) {
    using namespace bond_detail;
    const double len = std::sqrt(k.d[0] * k.d[0] + k.d[1] * k.d[1] + k.d[2] * k.d[2]);
    const double il = 1.0 / len;
    const double n1[3] = {k.d[0] * il, k.d[1] * il, k.d[2] * il};
    // Mid-step axis: v dt . n_mid is the exact change of length whenever the bond turns
    // without stretching (the chord is perpendicular to the bisector).
    double nm[3] = {h.n[0] + n1[0], h.n[1] + n1[1], h.n[2] + n1[2]};
    const double inml = 1.0 / std::sqrt(nm[0] * nm[0] + nm[1] * nm[1] + nm[2] * nm[2]);
    nm[0] *= inml;
    nm[1] *= inml;
    nm[2] *= inml;
    // Lever arms to the contact point as the contact kernel: a_k = R_k - d/2, d = R_a+R_b-L.
    const double ov = k.ra + k.rb - len;
    const double la = k.ra - 0.5 * ov, lb = k.rb - 0.5 * ov;
    // v_c = v_b - v_a - (l_a w_a + l_b w_b) x n: relative velocity at the contact point.
    const double l[3] = {la * k.wa[0] + lb * k.wb[0], la * k.wa[1] + lb * k.wb[1],
                         la * k.wa[2] + lb * k.wb[2]};
    const double vc[3] = {k.vb[0] - k.va[0] - (l[1] * nm[2] - l[2] * nm[1]),
                          k.vb[1] - k.va[1] - (l[2] * nm[0] - l[0] * nm[2]),
                          k.vb[2] - k.va[2] - (l[0] * nm[1] - l[1] * nm[0])};
    const double vn = vc[0] * nm[0] + vc[1] * nm[1] + vc[2] * nm[2];
    const double vt[3] = {vc[0] - vn * nm[0], vc[1] - vn * nm[1], vc[2] - vn * nm[2]};
    const double w[3] = {k.wb[0] - k.wa[0], k.wb[1] - k.wa[1], k.wb[2] - k.wa[2]};
    const double wn = w[0] * nm[0] + w[1] * nm[1] + w[2] * nm[2];
    const double wt[3] = {w[0] - wn * nm[0], w[1] - wn * nm[1], w[2] - wn * nm[2]};
    // Half the step's spin of the pair about its axis, phi = (w_a + w_b)/2 . n_mid dt / 2, as
    // the Cayley rotation cos = (1 - q^2)/(1 + q^2), sin = 2q/(1 + q^2), q = phi/2: exactly
    // orthogonal, turns by 2 atan(phi/2) = phi (1 - phi^2/12 ...), no trigonometric call.
    const double q =
        0.125 * dt *
        ((k.wa[0] + k.wb[0]) * nm[0] + (k.wa[1] + k.wb[1]) * nm[1] + (k.wa[2] + k.wb[2]) * nm[2]);
    const double iq = 1.0 / (1.0 + q * q);
    const double cs = (1.0 - q * q) * iq, sn = 2.0 * q * iq;
    const Turn to_mid(h.n, nm), to_new(nm, n1);
    to_mid.apply(h.ft);
    to_mid.apply(h.mt);
    spin(nm, cs, sn, h.ft);
    spin(nm, cs, sn, h.mt);
    const double kna = p.kna, kta = p.kta, ktj = p.ktj, knj = p.knj;
    h.fn -= kna * vn * dt;
    h.mn -= ktj * wn * dt;
    for (int c = 0; c < 3; ++c) {
      h.ft[c] -= kta * vt[c] * dt;
      h.mt[c] -= knj * wt[c] * dt;
    }
    spin(nm, cs, sn, h.ft);
    spin(nm, cs, sn, h.mt);
    to_new.apply(h.ft);
    to_new.apply(h.mt);
    project_out(n1, h.ft);
    project_out(n1, h.mt);
    h.n[0] = n1[0];
    h.n[1] = n1[1];
    h.n[2] = n1[2];
    // The strength test without square roots where the other term decides it already:
    // sigma > sigma_max <=> 2 |M_t| R_B / J > sigma_max + F_n/A, likewise tau.
    const double ft2 = h.ft[0] * h.ft[0] + h.ft[1] * h.ft[1] + h.ft[2] * h.ft[2];
    const double mt2 = h.mt[0] * h.mt[0] + h.mt[1] * h.mt[1] + h.mt[2] * h.mt[2];
    const double sigma_room = p.sigma_max + h.fn * p.inv_area;        // left for bending
    const double tau_room = p.tau_max - p.torsion * std::fabs(h.mn);  // left for shear
    if (sigma_room < 0.0 || p.bend * p.bend * mt2 > sigma_room * sigma_room) return false;
    if (tau_room < 0.0 || ft2 * p.inv_area * p.inv_area > tau_room * tau_room) return false;
    // Optional viscous part, zeta times the critical damping of each spring (docs/bonds.md).
    double fd[3] = {0.0, 0.0, 0.0}, md[3] = {0.0, 0.0, 0.0};
    if (p.damping > 0.0) {
      const double m_star = k.ma * k.mb / (k.ma + k.mb), i_star = k.ia * k.ib / (k.ia + k.ib);
      const double z2 = 2.0 * p.damping;
      const double cn = z2 * std::sqrt(m_star * kna), ct = z2 * std::sqrt(m_star * kta);
      const double cw = z2 * std::sqrt(i_star * ktj), cb = z2 * std::sqrt(i_star * knj);
      for (int c = 0; c < 3; ++c) {
        fd[c] = -cn * vn * n1[c] - ct * vt[c];
        md[c] = -cw * wn * n1[c] - cb * wt[c];
      }
    }
    assemble(h, n1, la, lb, fd, md, out);
    return true;
  }

  // The load of the stored history at the current positions (no increment, no damping).
  static inline void load(const BondKinematics& k, const BondHistory& h, BondLoad& out) {
    const double len = std::sqrt(k.d[0] * k.d[0] + k.d[1] * k.d[1] + k.d[2] * k.d[2]);
    const double n1[3] = {k.d[0] / len, k.d[1] / len, k.d[2] / len};
    const double ov = k.ra + k.rb - len;
    const double zero[3] = {0.0, 0.0, 0.0};
    assemble(h, n1, k.ra - 0.5 * ov, k.rb - 0.5 * ov, zero, zero, out);
  }

  // f = F_n n + F_t (+ damping) on b, at the contact point; m = M_n n + M_t (+ damping).
  // Torque of f about each centre: -l_a n x f on a (which gets -f), -l_b n x f on b; with the
  // same point for both, linear and angular momentum are conserved.
  static inline void assemble(const BondHistory& h, const double n1[3], double la, double lb,
                              const double fd[3], const double md[3], BondLoad& out) {
    double f[3], m[3];
    for (int c = 0; c < 3; ++c) {
      f[c] = h.fn * n1[c] + h.ft[c] + fd[c];
      m[c] = h.mn * n1[c] + h.mt[c] + md[c];
    }
    const double nf[3] = {n1[1] * f[2] - n1[2] * f[1], n1[2] * f[0] - n1[0] * f[2],
                          n1[0] * f[1] - n1[1] * f[0]};
    for (int c = 0; c < 3; ++c) {
      out.f[c] = f[c];
      out.ta[c] = -la * nf[c] - m[c];
      out.tb[c] = -lb * nf[c] + m[c];
    }
  }

  // Elastic energy held by a bond (J), from the incremental law's springs:
  //   E = F_n^2 / (2 k_n A) + |F_t|^2 / (2 k_t A) + M_n^2 / (2 k_t J) + |M_t|^2 / (k_n J).
  static inline double energy(const BondParams& p, const BondHistory& h) {
    const double area = p.area(), polar = p.polar();
    const double ft2 = h.ft[0] * h.ft[0] + h.ft[1] * h.ft[1] + h.ft[2] * h.ft[2];
    const double mt2 = h.mt[0] * h.mt[0] + h.mt[1] * h.mt[1] + h.mt[2] * h.mt[2];
    return h.fn * h.fn / (2.0 * p.normal_stiffness * area) +
           ft2 / (2.0 * p.shear_stiffness * area) +
           h.mn * h.mn / (2.0 * p.shear_stiffness * polar) + mt2 / (p.normal_stiffness * polar);
  }
};

}  // namespace tilth::dem

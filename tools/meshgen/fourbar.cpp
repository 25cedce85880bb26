// Planar kinematics of the M1 four-bar (see fourbar.h for the conventions).
#include "fourbar.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tilth::meshgen {

namespace {

Pt2 dir(double ang) { return {std::cos(ang), std::sin(ang)}; }

// Golden-section search for the maximum of f on [lo, hi] (f unimodal there).
template <class F>
double golden_max(F f, double lo, double hi) {
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < 200 && hi - lo > 1e-13; ++i) {
    if (f1 < f2) {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = f(x2);
    } else {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = f(x1);
    }
  }
  return 0.5 * (lo + hi);
}

// Extremum of f over a full revolution: sample, then refine around the best sample.
template <class F>
double revolution_max(F f, double* arg) {
  const int n = 720;
  int best = 0;
  double fbest = f(0.0);
  for (int i = 1; i < n; ++i) {
    const double v = f(2 * kPi * i / n);
    if (v > fbest) fbest = v, best = i;
  }
  const double h = 2 * kPi / n;
  const double t = golden_max(f, h * best - h, h * best + h);
  if (arg)
    *arg = std::remainder(t, 2 * kPi) < 0 ? std::remainder(t, 2 * kPi) + 2 * kPi
                                          : std::remainder(t, 2 * kPi);
  return f(t);
}

}  // namespace

double frame_angle(const FourBar& fb) { return fb.psi - kPi / 2; }

FourBarPose pose(const FourBar& fb, double theta) {
  FourBarPose p;
  const double phi_ad = frame_angle(fb);
  p.a = {0, 0};
  p.d = {fb.d * std::cos(phi_ad), fb.d * std::sin(phi_ad)};
  p.crank = phi_ad + theta;
  p.b = {fb.a * std::cos(p.crank), fb.a * std::sin(p.crank)};
  // C: intersection of the circles |C - B| = b and |C - D| = c (law of cosines at B).
  const double dx = p.d.x - p.b.x, dz = p.d.z - p.b.z;
  const double l = std::hypot(dx, dz);
  const double cos_b = (fb.b * fb.b + l * l - fb.c * fb.c) / (2 * fb.b * l);
  if (std::abs(cos_b) > 1.0) throw std::runtime_error("four-bar cannot be assembled");
  p.coupler = std::atan2(dz, dx) + fb.branch * std::acos(cos_b);
  const Pt2 u = dir(p.coupler);
  p.c = {p.b.x + fb.b * u.x, p.b.z + fb.b * u.z};
  p.e = {p.b.x + fb.be * u.x, p.b.z + fb.be * u.z};
  p.rocker = std::atan2(p.c.z - p.d.z, p.c.x - p.d.x);
  return p;
}

double tip_height(const FourBar& fb, double theta) { return pose(fb, theta).e.z; }

double max_tip_height(const FourBar& fb, double* theta_at_max) {
  return revolution_max([&](double t) { return tip_height(fb, t); }, theta_at_max);
}

double min_tip_height(const FourBar& fb, double* theta_at_min) {
  return -revolution_max([&](double t) { return -tip_height(fb, t); }, theta_at_min);
}

double solve_mount_angle(FourBar fb, double lo, double hi) {
  auto f = [&](double psi) {
    fb.psi = psi;
    return max_tip_height(fb, nullptr) - pose(fb, 0.0).d.z;
  };
  double flo = f(lo);
  const double fhi = f(hi);
  if ((flo > 0) == (fhi > 0)) throw std::runtime_error("solve_mount_angle: no sign change");
  for (int i = 0; i < 100 && hi - lo > 1e-14; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double fm = f(mid);
    if ((fm > 0) == (flo > 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

double spec_pressure_angle(const FourBar& fb, double theta) {
  const double a = fb.a, b = fb.b, c = fb.c, d = fb.d;
  const double l = std::sqrt(a * a + d * d - 2 * a * d * std::cos(theta));
  return std::abs(std::acos((l * l + c * c - b * b) / (2 * l * c)) -
                  std::acos((d * d + l * l - a * a) / (2 * d * l)));
}

CycleReport analyse_cycle(const FourBar& fb, double band, int samples, double travel,
                          double omega) {
  CycleReport r;
  r.e_z_max = max_tip_height(fb, &r.theta_top);
  r.e_z_min = min_tip_height(fb, &r.theta_bottom);
  r.e_x_max = revolution_max([&](double t) { return pose(fb, t).e.x; }, nullptr);
  r.e_x_min = -revolution_max([&](double t) { return -pose(fb, t).e.x; }, nullptr);
  r.pressure_spec_max =
      revolution_max([&](double t) { return spec_pressure_angle(fb, t); }, nullptr);
  r.pressure_std_max = revolution_max(
      [&](double t) {
        const FourBarPose p = pose(fb, t);
        const double bd2 = std::pow(p.d.x - p.b.x, 2) + std::pow(p.d.z - p.b.z, 2);
        const double mu = std::acos((fb.b * fb.b + fb.c * fb.c - bd2) / (2 * fb.b * fb.c));
        return std::abs(kPi / 2 - mu);
      },
      nullptr);
  r.head_angle_min = 10.0;
  r.head_angle_max = -10.0;
  r.path_angle_min = 10.0;
  r.e_vx_in_band_min = 1e9;
  r.e_vx_in_band_max = -1e9;
  const double h = 1e-6;
  for (int i = 0; i < samples; ++i) {
    const double t = 2 * kPi * i / samples;
    const FourBarPose p = pose(fb, t);
    if (p.e.z > r.e_z_min + band) continue;
    // The head lies along B->E; its angle to the horizontal is that of the coupler line.
    const double head = std::abs(std::asin(std::sin(p.coupler)));
    r.head_angle_min = std::min(r.head_angle_min, head);
    r.head_angle_max = std::max(r.head_angle_max, head);
    const FourBarPose q1 = pose(fb, t + h), q0 = pose(fb, t - h);
    const double vx = (q1.e.x - q0.e.x) / (2 * h), vz = (q1.e.z - q0.e.z) / (2 * h);
    r.path_angle_min = std::min(r.path_angle_min, std::abs(std::atan2(vz, std::abs(vx))));
    r.e_vx_in_band_min = std::min(r.e_vx_in_band_min, vx);
    r.e_vx_in_band_max = std::max(r.e_vx_in_band_max, vx);
  }
  // Entry: the sample interval where z_E falls through the threshold, then bisection.
  const double thr = r.e_z_min + band;
  for (int i = 0; i < samples; ++i) {
    double t0 = 2 * kPi * i / samples, t1 = 2 * kPi * (i + 1) / samples;
    if (!(tip_height(fb, t0) > thr && tip_height(fb, t1) <= thr)) continue;
    for (int k = 0; k < 60; ++k) {
      const double tm = 0.5 * (t0 + t1);
      (tip_height(fb, tm) > thr ? t0 : t1) = tm;
    }
    r.theta_entry = 0.5 * (t0 + t1);
  }
  {
    const FourBarPose p = pose(fb, r.theta_entry);
    r.head_angle_entry = std::abs(std::asin(std::sin(p.coupler)));
    const FourBarPose q1 = pose(fb, r.theta_entry + h), q0 = pose(fb, r.theta_entry - h);
    const double vx = (q1.e.x - q0.e.x) / (2 * h), vz = (q1.e.z - q0.e.z) / (2 * h);
    r.path_angle_entry = std::atan2(-vz, std::abs(vx));
    r.path_angle_entry_abs = std::atan2(-vz * omega, std::abs(vx * omega + travel));
  }
  // Collinear positions: |A C| = a + b (extended) and b - a (overlapped).
  auto ac = [&](double t) {
    const FourBarPose p = pose(fb, t);
    return std::hypot(p.c.x, p.c.z);
  };
  revolution_max(ac, &r.theta_extended);
  revolution_max([&](double t) { return -ac(t); }, &r.theta_overlapped);
  r.c_z_extended = pose(fb, r.theta_extended).c.z;
  r.c_z_overlapped = pose(fb, r.theta_overlapped).c.z;
  r.e_z_extended = pose(fb, r.theta_extended).e.z;
  r.e_z_overlapped = pose(fb, r.theta_overlapped).e.z;
  return r;
}

}  // namespace tilth::meshgen

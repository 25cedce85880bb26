// Camera presets and the view/projection matrices (OpenGL conventions, gluLookAt and
// gluPerspective/glOrtho as in the OpenGL 2.1 reference pages).
#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace tilth::render {

namespace {

// Distance from box centre to eye, along -view, so that every box corner lies inside
// the frustum: |a| / (d - c) <= tan(half_x) and |b| / (d - c) <= tan(half_y), where
// (a, b, c) are a corner's coordinates on (right, up, back) relative to the centre.
double fit_distance(const Aabb& box, const Vec3& centre, const Vec3& view, const Vec3& up,
                    double fov_y_deg, double aspect, double* ortho_height) {
  const Vec3 back = -view.normalized();
  const Vec3 right = view.cross(up).normalized();
  const Vec3 true_up = right.cross(view).normalized();
  const double tan_y = std::tan(0.5 * fov_y_deg * std::numbers::pi / 180.0);
  const double tan_x = tan_y * aspect;
  double d = 0.0;
  double half_h = 0.0;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner((k & 1) ? box.hi.x() : box.lo.x(), (k & 2) ? box.hi.y() : box.lo.y(),
                      (k & 4) ? box.hi.z() : box.lo.z());
    const Vec3 rel = corner - centre;
    const double a = std::abs(rel.dot(right));
    const double b = std::abs(rel.dot(true_up));
    const double c = rel.dot(back);
    d = std::max({d, c + a / tan_x, c + b / tan_y});
    half_h = std::max({half_h, b, a / aspect});
  }
  if (ortho_height != nullptr) *ortho_height = 2.0 * half_h * 1.05;
  return std::max(d * 1.05, 1e-3);
}

}  // namespace

Camera camera_preset(CameraPreset preset, const Aabb& box, double aspect, const Vec3& follow_target,
                     const PresetAxes& axes, double fov_y_deg) {
  const Vec3 up = axes.up.normalized();
  const Vec3 travel = (axes.travel - axes.travel.dot(up) * up).normalized();
  const Vec3 lateral = up.cross(travel);  // left of travel when up is z and travel is x
  Camera cam;
  cam.fov_y_deg = fov_y_deg;
  cam.up = up;
  Vec3 centre = box.centre();
  Vec3 offset_dir = -lateral;  // from target towards the eye (side unless changed)
  Aabb fit = box;
  switch (preset) {
    case CameraPreset::side:
      offset_dir = -lateral;
      break;
    case CameraPreset::top:
      offset_dir = up;
      cam.up = lateral;
      break;
    case CameraPreset::iso:
      offset_dir = (-travel - lateral + up).normalized();
      break;
    case CameraPreset::follow:
      offset_dir = (-0.6 * travel - lateral + 0.7 * up).normalized();
      centre = follow_target;
      fit.lo = follow_target - 0.5 * box.size();
      fit.hi = follow_target + 0.5 * box.size();
      break;
  }
  const double d =
      fit_distance(fit, centre, -offset_dir, cam.up, fov_y_deg, aspect, &cam.ortho_height);
  cam.target = centre;
  cam.eye = centre + d * offset_dir;
  return cam;
}

CameraPreset parse_camera_preset(const char* name) {
  const std::string s(name);
  if (s == "side") return CameraPreset::side;
  if (s == "top") return CameraPreset::top;
  if (s == "iso") return CameraPreset::iso;
  if (s == "follow") return CameraPreset::follow;
  throw std::invalid_argument("unknown camera preset '" + s +
                              "' (expected side, top, iso or follow)");
}

Eigen::Matrix4d view_matrix(const Camera& cam) {
  const Vec3 f = (cam.target - cam.eye).normalized();
  Vec3 s = f.cross(cam.up);
  // Why: an up vector parallel to the view direction would give a zero basis.
  if (s.norm() < 1e-12) s = f.cross(std::abs(f.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX());
  s.normalize();
  const Vec3 u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(cam.eye);
  m(1, 3) = -u.dot(cam.eye);
  m(2, 3) = f.dot(cam.eye);
  return m;
}

Eigen::Matrix4d projection_matrix(const Camera& cam, double aspect, double n, double f) {
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  if (cam.orthographic) {
    const double t = 0.5 * cam.ortho_height;
    const double r = t * aspect;
    p(0, 0) = 1.0 / r;
    p(1, 1) = 1.0 / t;
    p(2, 2) = -2.0 / (f - n);
    p(2, 3) = -(f + n) / (f - n);
    p(3, 3) = 1.0;
  } else {
    const double cot = 1.0 / std::tan(0.5 * cam.fov_y_deg * std::numbers::pi / 180.0);
    p(0, 0) = cot / aspect;
    p(1, 1) = cot;
    p(2, 2) = (f + n) / (n - f);
    p(2, 3) = 2.0 * f * n / (n - f);
    p(3, 2) = -1.0;
  }
  return p;
}

}  // namespace tilth::render

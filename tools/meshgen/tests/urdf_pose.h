// A urdfdom pose as an Eigen isometry, for the tests that walk the generated URDFs.
#pragma once

#include <urdf_model/pose.h>

#include "core/vec.h"

namespace tilth::meshgen {

inline Iso3 to_iso(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  Iso3 t = Iso3::Identity();
  t.linear() = Quat(w, x, y, z).toRotationMatrix();
  t.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  return t;
}

}  // namespace tilth::meshgen

// Small linear-algebra aliases shared by every module (Eigen, double precision).
#pragma once

#include <Eigen/Geometry>

namespace tilth {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
using Iso3 = Eigen::Isometry3d;

}  // namespace tilth

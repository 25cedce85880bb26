// Forward kinematics of a Machine and the velocities that keep closed loops closed:
// plain geometry on the link graph, independent of Bullet (so tests can check Bullet).
#pragma once

#include <vector>

#include "model/machine.h"

namespace tilth::model {

// World pose of every link, given the root's pose and one position per joint
// (rad or m; ignored for fixed joints).
std::vector<Iso3> link_poses(const Machine& m, const Iso3& root, const std::vector<double>& q);

// A point fixed on a link, as the loop closures use it.
struct LinkPoint {
  int link = -1;
  Vec3 point = Vec3::Zero();  // m, in the link frame
};

// Joint velocities that make every loop's two points move together, given the velocities
// of the joints marked `known` (drives); the others get the least-squares, minimum-norm
// solution of J_free qdot_free = -J_known qdot_known. Jacobians by central differences.
std::vector<double> loop_consistent_velocities(
    const Machine& m, const std::vector<double>& q,
    const std::vector<std::pair<LinkPoint, LinkPoint>>& loops, const std::vector<bool>& known,
    const std::vector<double>& known_qdot);

}  // namespace tilth::model

// MeshWall: queries in the mesh frame through the inverse pose, results mapped to world.
#include "dem/mesh/mesh_wall.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/posed_box.h"
#include "dem/mesh/closest_point.h"

namespace tilth::dem {

MeshWall::MeshWall(std::shared_ptr<const TriangleMesh> mesh, const Vec3& reference_in_mesh)
    : mesh_(std::move(mesh)), reference_in_mesh_(reference_in_mesh) {
  if (!mesh_) throw std::invalid_argument("MeshWall: null mesh");
  reference_world_ = pose_ * reference_in_mesh_;
}

void MeshWall::set_pose(const Iso3& pose) {
  pose_ = pose;
  inv_pose_ = pose.inverse(Eigen::Isometry);
  reference_world_ = pose_ * reference_in_mesh_;
}

void MeshWall::set_motion(const Iso3& pose, const Vec3& velocity, const Vec3& omega) {
  set_pose(pose);
  velocity_ = velocity;
  omega_ = omega;
}

void MeshWall::world_bounds(Vec3& lo, Vec3& hi) const {
  posed_box_bounds(pose_, mesh_->grid().lo(), mesh_->grid().hi(), lo, hi);
}

void MeshWall::to_world(std::span<MeshContact> out) const {
  const Mat3 rot = pose_.linear();
  for (MeshContact& c : out) {
    c.point = pose_ * c.point;
    c.normal = rot * c.normal;
    c.wall_velocity = velocity_at(c.point);
  }
}

std::size_t MeshWall::contacts(const Vec3& centre, double radius, double skin,
                               MeshQueryScratch& scratch, std::span<MeshContact> out,
                               std::span<const std::uint32_t> held) const {
  const std::size_t n =
      sphere_mesh_contacts(*mesh_, inv_pose_ * centre, radius, skin, scratch, out, held);
  to_world(out.first(std::min(n, out.size())));
  return n;
}

std::size_t MeshWall::candidates(const Vec3& centre, double radius,
                                 std::span<std::uint32_t> out) const {
  return mesh_->grid().query(inv_pose_ * centre, radius, out);
}

std::size_t MeshWall::contacts(const Vec3& centre, double radius, double skin,
                               std::span<const std::uint32_t> candidate_tris,
                               MeshQueryScratch& scratch, std::span<MeshContact> out,
                               std::span<const std::uint32_t> held) const {
  const std::size_t n = sphere_mesh_contacts(*mesh_, inv_pose_ * centre, radius, skin,
                                             candidate_tris, scratch, out, held);
  to_world(out.first(std::min(n, out.size())));
  return n;
}

double MeshWall::signed_distance(const Vec3& p) const {
  const Vec3 q = inv_pose_ * p;
  const TriangleMesh& m = *mesh_;
  double best2 = std::numeric_limits<double>::infinity();
  Vec3 normal = Vec3::UnitZ(), nearest = q;
  for (std::uint32_t t = 0; t < m.num_triangles(); ++t) {
    if (!m.active(t)) continue;
    const auto& v = m.triangle(t);
    const TriClosest c =
        closest_point_on_triangle(q, m.vertex(v[0]), m.vertex(v[1]), m.vertex(v[2]));
    const double d2 = (c.point - q).squaredNorm();
    if (d2 >= best2) continue;
    best2 = d2;
    nearest = c.point;
    const auto r = static_cast<int>(c.region);
    // The pseudo-normal of the feature the nearest point lies on gives the side exactly.
    if (c.region == TriRegion::kFace)
      normal = m.normal(t);
    else if (r <= static_cast<int>(TriRegion::kEdge2))
      normal = m.edge(m.triangle_edges(t)[static_cast<std::size_t>(r - 1)]).pseudo_normal;
    else
      normal = m.vertex_pseudo_normal(v[static_cast<std::size_t>(r - 4)]);
  }
  const double d = std::sqrt(best2);
  return (q - nearest).dot(normal) < 0.0 ? -d : d;
}

}  // namespace tilth::dem

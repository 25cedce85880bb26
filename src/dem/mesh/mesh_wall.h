// A triangle mesh placed in the world as a moving DEM wall: pose, linear and angular
// velocity, and world-frame sphere contacts with the wall velocity at each contact point.
#pragma once

#include <cstddef>
#include <memory>
#include <span>

#include "core/vec.h"
#include "dem/mesh/mesh_contact.h"
#include "dem/mesh/triangle_mesh.h"

namespace tilth::dem {

// Why a transform and not moved vertices: each query maps the sphere centre into the mesh
// frame (one inverse isometry) and maps the few contacts back, so a pose change costs
// nothing and the broad-phase grid is built once (DESIGN.md, "Speed").
class MeshWall {
 public:
  // reference_in_mesh: the point whose velocity set_motion() gives (e.g. the link's centre
  // of mass), in the mesh frame; it moves with the mesh.
  explicit MeshWall(std::shared_ptr<const TriangleMesh> mesh,
                    const Vec3& reference_in_mesh = Vec3::Zero());

  // pose: mesh frame -> world. velocity: m/s, world, of the reference point; omega:
  // rad/s, world. Wall velocity at a world point p is velocity + omega x (p - reference).
  void set_motion(const Iso3& pose, const Vec3& velocity, const Vec3& omega);
  void set_pose(const Iso3& pose);

  const Iso3& pose() const { return pose_; }
  const Vec3& velocity() const { return velocity_; }
  const Vec3& omega() const { return omega_; }
  const Vec3& reference_in_mesh() const { return reference_in_mesh_; }
  Vec3 reference_world() const { return pose_ * reference_in_mesh_; }
  Vec3 velocity_at(const Vec3& p_world) const {
    return velocity_ + omega_.cross(p_world - reference_world_);
  }
  const TriangleMesh& mesh() const { return *mesh_; }
  const std::shared_ptr<const TriangleMesh>& mesh_ptr() const { return mesh_; }

  // World bounding box (conservative: the mesh-frame box transformed), m.
  void world_bounds(Vec3& lo, Vec3& hi) const;

  // Contacts of a sphere (world centre, radius, skin) with this wall, world frame, with
  // wall_velocity filled in. Same conventions as sphere_mesh_contacts().
  std::size_t contacts(const Vec3& centre, double radius, double skin, MeshQueryScratch& scratch,
                       std::span<MeshContact> out, std::span<const std::uint32_t> held = {}) const;
  // Candidate triangles for a sphere (world centre; pass radius + skin) from the grid.
  std::size_t candidates(const Vec3& centre, double radius, std::span<std::uint32_t> out) const;
  // m, signed distance from world point p to the surface: negative inside a closed,
  // consistently oriented mesh (sign from the nearest feature's pseudo-normal, Baerentzen
  // and Aanaes 2005). Every face is examined: for occasional checks, not for the step.
  double signed_distance(const Vec3& p) const;
  // Contacts from candidate triangles kept earlier (see candidates()).
  std::size_t contacts(const Vec3& centre, double radius, double skin,
                       std::span<const std::uint32_t> candidate_tris, MeshQueryScratch& scratch,
                       std::span<MeshContact> out, std::span<const std::uint32_t> held = {}) const;

 private:
  void to_world(std::span<MeshContact> out) const;

  std::shared_ptr<const TriangleMesh> mesh_;
  Vec3 reference_in_mesh_;
  Iso3 pose_ = Iso3::Identity();
  Iso3 inv_pose_ = Iso3::Identity();
  Vec3 velocity_ = Vec3::Zero();
  Vec3 omega_ = Vec3::Zero();
  Vec3 reference_world_ = Vec3::Zero();
};

}  // namespace tilth::dem

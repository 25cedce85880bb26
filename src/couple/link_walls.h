// The exchange between the machine and the bed: every coupled link's collision meshes are
// one moving DEM mesh wall; the walls follow Bullet's links, and the particles' wrench on
// each wall goes back to its link. The only place that knows both sides (DESIGN.md).
#pragma once

#include <vector>

#include "core/byte_io.h"
#include "dem/mesh/mesh_walls.h"
#include "mbd/multibody.h"
#include "model/model.h"

namespace tilth::couple {

// Where a link in state `s` is `tau` seconds later if its twist stays constant (the motion
// of the parts within a coupling interval).
Iso3 pose_after(const mbd::LinkState& s, double tau);

// Multi-rate scheme (docs/physics.md, "Coupling"): Bullet steps every k DEM steps. At the
// start of an interval the walls take the links' pose and twist; within it they move with
// that constant twist (exact for steady rotation and translation, first order otherwise);
// the wrench averaged over the k DEM steps acts on the links during the next Bullet step.
class LinkWalls {
 public:
  explicit LinkWalls(const model::Model& model);

  // Reads the coupled links' state at the start of an interval.
  void begin_interval(const mbd::Multibody& machine);
  // Places every wall at time `tau` (s) after the interval's start.
  void place(double tau);
  // Adds the wrench of the DEM step just taken to the interval's sum.
  void accumulate();
  // Hands the interval's average wrench to the links (for the next Bullet step); resets.
  void apply(mbd::Multibody& machine);

  // Particles that overlap wall `i` where it stands now (after place()).
  std::size_t overlapping(std::size_t i, const dem::State& bed);

  dem::MeshWalls& walls() { return walls_; }
  const dem::MeshWalls& walls() const { return walls_; }
  // Force the particles put on wall `i` in the last DEM step (N, world).
  const Vec3& step_force(std::size_t i) const { return walls_.bodies[i].wrench.force; }
  std::size_t count() const { return links_.size(); }
  int link(std::size_t i) const { return links_[i]; }
  // Average wrench handed over by the last apply(), about each link's centre of mass.
  const dem::Wrench& last_wrench(std::size_t i) const { return last_[i]; }
  // Impulse (N s) and angular impulse about the world origin (N m s) the walls received
  // from the particles since the start: the conservation tests compare it with the bed's.
  Vec3 impulse() const { return impulse_; }
  // Checkpoints, taken between coupling intervals: the walls' contact history and poses,
  // the last averaged wrenches, the impulse so far.
  void write_state(ByteWriter& out) const;
  void read_state(ByteReader& in, const dem::State& bed);

 private:
  const model::Model& model_;
  dem::MeshWalls walls_;
  dem::MeshQueryScratch scratch_;  // for overlapping()
  std::vector<dem::MeshContact> contacts_ = std::vector<dem::MeshContact>(16);
  std::vector<int> links_;             // URDF link of each wall
  std::vector<mbd::LinkState> start_;  // link states at the interval's start
  std::vector<dem::Wrench> sum_, last_;
  int steps_in_interval_ = 0;
  Vec3 impulse_ = Vec3::Zero();
};

}  // namespace tilth::couple

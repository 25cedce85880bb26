// dem::Clamp: particles held rigidly by a body (a clamp's jaws, a fixture): their centres
// stay where the body's frame puts them, they move and turn with it, and the loads the rest
// of the bed puts on them (contacts, bonds, their weight) go to the body as its reaction.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/byte_io.h"
#include "core/vec.h"
#include "dem/mesh/wrench.h"
#include "dem/model.h"
#include "dem/state.h"

namespace tilth::dem {

// Where the holding body is and how it moves at one instant (world frame).
struct BodyMotion {
  Iso3 pose = Iso3::Identity();  // body frame to world
  Vec3 com = Vec3::Zero();       // m, the point whose velocity `v` is
  Vec3 v = Vec3::Zero();         // m/s
  Vec3 w = Vec3::Zero();         // rad/s
};

class Clamp {
 public:
  // Takes hold of every plain sphere whose centre lies in `region` (world) with the body at
  // `body`; returns how many. Throws std::invalid_argument, naming the particle, if a clump
  // member lies in the region (a clump is a rigid body of its own: it cannot be held too).
  std::size_t grip(const State& s, const Box& region, const BodyMotion& body);

  // Puts the held particles where the body holds them, with its velocity at their centres
  // and its angular velocity (call with the positions of the step's end, before its force
  // pass: StepHooks::before_forces). Requests a neighbour rebuild if one moved past the skin.
  void hold(State& s, const BodyMotion& body);

  // After the force pass (StepHooks::after_forces): the wrench the held particles put on
  // the body, about `point` (their contact and bond loads plus their weight), and leaves
  // them loads that make the kick keep them at the body's velocity (their force -m g, no
  // torque: the next hold() places them again). Their own inertia is not passed on.
  Wrench take_loads(State& s, const Vec3& gravity, const Vec3& point);

  std::size_t size() const { return ids_.size(); }
  // Held particles no longer in the state (removed: left the domain).
  std::size_t missing() const { return missing_; }
  double mass() const { return mass_; }  // kg, of the held particles at grip
  const std::vector<std::uint32_t>& ids() const { return ids_; }

  // Checkpoints: the held ids and where the body holds them.
  void write_state(ByteWriter& out) const;
  void read_state(ByteReader& in, const State& s);

 private:
  std::vector<std::uint32_t> ids_;
  std::vector<Vec3> local_;           // m, each held centre in the body frame
  std::vector<std::uint32_t> index_;  // current index of each held id (refreshed with map_)
  IdIndexMap map_;
  std::size_t missing_ = 0;
  double mass_ = 0.0;
  void refresh_indices(const State& s);
};

}  // namespace tilth::dem

// The scene's bed.clamps: particles held by a machine link (or fixed in space); each step
// places them with the link, and the loads on them go back to the link as its reaction
// (averaged over the coupling interval like the walls' wrenches, link_walls.h).
#pragma once

#include <vector>

#include "core/byte_io.h"
#include "dem/clamps/clamp.h"
#include "mbd/multibody.h"
#include "model/model.h"

namespace tilth::couple {

class Clamps {
 public:
  explicit Clamps(const model::Model& model);

  // A fresh run: every clamp takes hold of what lies in its region now (the machine, if
  // any, at its start). Throws InputError at the clamp's region when one holds nothing.
  void grip(const dem::State& bed, const mbd::Multibody* machine);

  // The holding links' state at the start of a coupling interval (none: no machine).
  void begin_interval(const mbd::Multibody* machine);
  // The bodies where they are `tau` seconds into the interval (the step's end).
  void place(double tau);
  // StepHooks::before_forces: the held particles where their bodies hold them.
  void hold(dem::State& bed);
  // StepHooks::after_forces: takes the loads of the held particles (the step's reaction).
  void take_loads(dem::State& bed);
  // Hands the interval's average reaction to the holding links; resets the sum.
  void apply(mbd::Multibody& machine);

  std::size_t count() const { return clamps_.size(); }
  // Force (N, world) the held particles put on clamp `i`: the last interval's average
  // (the last step's when no machine holds it).
  Vec3 force(std::size_t i) const { return last_[i].force; }
  const dem::Clamp& clamp(std::size_t i) const { return clamps_[i]; }

  // Checkpoints (between coupling intervals): what each clamp holds, its last reaction.
  void write_state(ByteWriter& out) const;
  void read_state(ByteReader& in, const dem::State& bed);

 private:
  const model::Model& model_;
  std::vector<dem::Clamp> clamps_;
  std::vector<int> links_;  // holding link, -1 fixed
  std::vector<mbd::LinkState> start_;
  std::vector<dem::BodyMotion> now_;
  std::vector<dem::Wrench> sum_, last_;
  int steps_in_interval_ = 0;
};

}  // namespace tilth::couple

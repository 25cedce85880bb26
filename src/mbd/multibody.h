// The machine as a Bullet btMultiBody: the tractor's hitch as two prismatic joints (travel,
// vertical) carrying the URDF's root link, the URDF joints, motors for drives, point-to-
// point constraints closing loops, and an optional ground plane. Knows nothing of particles.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/byte_io.h"
#include "core/vec.h"
#include "model/model.h"

namespace tilth::mbd {

// One link's rigid-body state in the world frame.
struct LinkState {
  Iso3 pose = Iso3::Identity();  // the URDF link frame
  Vec3 com = Vec3::Zero();       // m, centre of mass
  Vec3 v = Vec3::Zero();         // m/s, velocity of the centre of mass
  Vec3 w = Vec3::Zero();         // rad/s, angular velocity
};

class Multibody {
 public:
  // lift: m, raises the machine's start pose and its held hitch height (machine.height_from:
  // surface gives the bed's surface here).
  explicit Multibody(const model::Model& model, double lift = 0.0);
  ~Multibody();
  Multibody(const Multibody&) = delete;
  Multibody& operator=(const Multibody&) = delete;

  // Advances by one step of `dt` (the scene's mbd_dt). Throws NumericalError on blow-up.
  void step();
  double time() const { return time_; }
  long steps() const { return steps_; }

  // Joint state, indexed like model.machine.joints (rad or m, rad/s or m/s).
  double joint_position(int joint) const;
  double joint_velocity(int joint) const;
  // Effort the drive's motor applied over the last step (N*m or N), indexed like model.drives.
  double drive_effort(int drive) const { return drive_effort_[drive]; }
  // A drive's speed from now on (rad/s or m/s; the scene's until changed). A drive on a
  // shaft keeps its phase: its target angle goes on from where it is due now. Not part of
  // write_state: a change made here is the caller's to record (the public API writes no
  // checkpoint after one).
  void set_drive_speed(int drive, double speed);
  // Force the tractor applied to the machine over the last step: along travel, and vertical
  // (+z up; in float mode minus the down-force).
  double hitch_draft() const { return hitch_draft_; }
  double hitch_vertical() const { return hitch_vertical_; }
  double hitch_position() const;  // m, travelled along the direction since the start
  double hitch_speed() const;     // m/s
  double hitch_height() const;    // m, z of the root link origin
  // Distance between the two points of each loop (m), indexed like model.loops.
  double loop_gap(int loop) const;

  LinkState link_state(int link) const;  // indexed like model.machine.links

  // Checkpoints: time, every joint's position and speed (the hitch's too) and the last
  // step's efforts. Bullet keeps no other state between our steps that the next one reads:
  // multibody motors, limits and loops start each step from zero impulse, and so do the
  // links' contacts with the ground plane (the solver mode lacks
  // SOLVER_USE_ARTICULATED_WARMSTARTING); tests/app/resume_test.cpp checks it with one.
  void write_state(ByteWriter& out) const;
  void read_state(ByteReader& in);

  // External load on a link for the next step only (world frame, at the centre of mass).
  void add_link_wrench(int link, const Vec3& force, const Vec3& torque);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  const model::Model& model_;
  double time_ = 0.0;
  long steps_ = 0;
  std::vector<double> drive_effort_;
  // Each drive's speed, and its held angle (shafts) at drive_since_: target = angle0 +
  // speed (t - since).
  std::vector<double> drive_speed_, drive_angle0_, drive_since_;
  double hitch_draft_ = 0.0;
  double hitch_vertical_ = 0.0;
};

// Why a check: Debian's single- and double-precision Bullet share headers (STACK.md).
bool bullet_is_double_precision();

}  // namespace tilth::mbd

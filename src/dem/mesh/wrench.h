// Total force and torque about a chosen point of a set of point forces and couples, e.g.
// all contacts of one mesh wall in one step (handed to the multibody side by couple/).
#pragma once

#include "core/vec.h"

namespace tilth::dem {

struct Wrench {
  Vec3 force = Vec3::Zero();   // N, world
  Vec3 torque = Vec3::Zero();  // N m, world, about the accumulator's point
};

// torque = sum (p_i - o) x F_i + sum of pure couples. For threads: one accumulator per
// thread with the same point, merged in a fixed order.
class WrenchAccumulator {
 public:
  explicit WrenchAccumulator(const Vec3& about = Vec3::Zero()) : about_(about) {}

  void reset(const Vec3& about) {
    about_ = about;
    w_ = Wrench{};
  }
  // Force F (N) acting on the body at world point p (m).
  void add_force(const Vec3& p, const Vec3& f) {
    w_.force += f;
    w_.torque += (p - about_).cross(f);
  }
  // Pure couple (N m), e.g. a rolling-friction torque; independent of the point.
  void add_couple(const Vec3& torque) { w_.torque += torque; }
  // Adds another accumulator's total (its point must be the same).
  void merge(const WrenchAccumulator& other) {
    w_.force += other.w_.force;
    w_.torque += other.w_.torque;
  }
  const Vec3& about() const { return about_; }
  const Wrench& wrench() const { return w_; }
  // The same wrench about another point q: torque_q = torque_o + (o - q) x F.
  Wrench about_point(const Vec3& q) const {
    return Wrench{w_.force, w_.torque + (about_ - q).cross(w_.force)};
  }

 private:
  Vec3 about_;
  Wrench w_;
};

}  // namespace tilth::dem

#include "couple/clamps.h"

#include <stdexcept>

#include <fmt/format.h>

#include "core/error.h"
#include "couple/link_walls.h"

namespace tilth::couple {

namespace {

dem::BodyMotion motion_of(const mbd::LinkState& s, double tau) {
  dem::BodyMotion b;
  b.pose = pose_after(s, tau);
  b.com = s.com + s.v * tau;
  b.v = s.v;
  b.w = s.w;
  return b;
}

}  // namespace

Clamps::Clamps(const model::Model& model) : model_(model) {
  const std::size_t n = model.scene.bed->clamps.size();
  clamps_.resize(n);
  links_ = model.clamp_links;
  start_.resize(n);
  now_.resize(n);
  sum_.resize(n);
  last_.resize(n);
}

void Clamps::grip(const dem::State& bed, const mbd::Multibody* machine) {
  begin_interval(machine);
  place(0.0);
  for (std::size_t i = 0; i < clamps_.size(); ++i) {
    const scene::ClampSpec& c = model_.scene.bed->clamps[i];
    std::size_t held = 0;
    try {
      held = clamps_[i].grip(bed, dem::Box{c.region[0], c.region[1]}, now_[i]);
    } catch (const std::invalid_argument& e) {
      throw InputError(c.region_where, fmt::format("bed.clamps.{}: {}", c.name, e.what()));
    }
    if (held == 0)
      throw InputError(c.region_where,
                       fmt::format("bed.clamps.{}: no particle's centre lies in the region "
                                   "when the run starts: the clamp would hold nothing",
                                   c.name));
  }
}

void Clamps::begin_interval(const mbd::Multibody* machine) {
  for (std::size_t i = 0; i < clamps_.size(); ++i)
    start_[i] = links_[i] >= 0 && machine ? machine->link_state(links_[i]) : mbd::LinkState{};
}

void Clamps::place(double tau) {
  for (std::size_t i = 0; i < clamps_.size(); ++i) now_[i] = motion_of(start_[i], tau);
}

void Clamps::hold(dem::State& bed) {
  for (std::size_t i = 0; i < clamps_.size(); ++i) clamps_[i].hold(bed, now_[i]);
}

void Clamps::take_loads(dem::State& bed) {
  const Vec3& g = model_.bed->dem->gravity();
  for (std::size_t i = 0; i < clamps_.size(); ++i) {
    const dem::Wrench w = clamps_[i].take_loads(bed, g, now_[i].com);
    if (links_[i] < 0) {
      last_[i] = w;
      continue;
    }
    sum_[i].force += w.force;
    sum_[i].torque += w.torque;
  }
  ++steps_in_interval_;
}

void Clamps::apply(mbd::Multibody& machine) {
  const double inv = steps_in_interval_ > 0 ? 1.0 / steps_in_interval_ : 0.0;
  for (std::size_t i = 0; i < clamps_.size(); ++i) {
    if (links_[i] >= 0) {
      last_[i] = {sum_[i].force * inv, sum_[i].torque * inv};
      machine.add_link_wrench(links_[i], last_[i].force, last_[i].torque);
    }
    sum_[i] = {};
  }
  steps_in_interval_ = 0;
}

void Clamps::write_state(ByteWriter& out) const {
  for (std::size_t i = 0; i < clamps_.size(); ++i) {
    clamps_[i].write_state(out);
    for (const Vec3* v : {&last_[i].force, &last_[i].torque})
      for (int k = 0; k < 3; ++k) out.put((*v)[k]);
  }
}

void Clamps::read_state(ByteReader& in, const dem::State& bed) {
  for (std::size_t i = 0; i < clamps_.size(); ++i) {
    clamps_[i].read_state(in, bed);
    for (Vec3* v : {&last_[i].force, &last_[i].torque})
      for (int k = 0; k < 3; ++k) (*v)[k] = in.get<double>();
    sum_[i] = {};
  }
  steps_in_interval_ = 0;
}

}  // namespace tilth::couple

#include "couple/simulation.h"

#include <algorithm>
#include <cmath>

namespace tilth::couple {

void SignalStats::add(double v) {
  if (count == 0) min = max = v;
  ++count;
  sum += v;
  sum_sq += v * v;
  min = std::min(min, v);
  max = std::max(max, v);
}

double SignalStats::rms() const {
  return count ? std::sqrt(sum_sq / static_cast<double>(count)) : 0.0;
}

Simulation::Simulation(const model::Model& model, const std::string& out_dir)
    : model_(model), mbd_(model) {
  const model::Machine& mc = model.machine;
  columns_.push_back("t");
  for (const model::Joint& j : mc.joints) {
    if (!j.moves()) continue;
    columns_.push_back(j.name + ".angle");
    columns_.push_back(j.name + ".speed");
  }
  for (const model::Drive& d : model.drives)
    columns_.push_back(mc.joints[d.joint].name +
                       (mc.joints[d.joint].is_angular() ? ".torque" : ".force"));
  for (const char* c :
       {"hitch.position", "hitch.speed", "hitch.height", "hitch.draft", "hitch.vertical"})
    columns_.emplace_back(c);
  for (const model::Loop& l : model.loops) columns_.push_back("loop." + l.name + ".gap");
  if (!out_dir.empty()) log_ = std::make_unique<post::CsvLog>(out_dir + "/log.csv", columns_);
  stats_.resize(columns_.size());
  // Why round: log_every is a multiple of mbd_dt in practice; rounding avoids drift.
  log_every_steps_ =
      std::max(1L, std::lround(model.scene.output.log_every / model.scene.time.mbd_dt));
  if (!out_dir.empty() && model.scene.output.frames) {
    const scene::FramesSpec& fs = *model.scene.output.frames;
    frames_ = std::make_unique<FrameProbe>(model, fs, out_dir + "/frames");
    frame_every_steps_ = std::max(1L, std::lround(fs.every / model.scene.time.mbd_dt));
  }
}

void Simulation::probes() {
  if (mbd_.steps() >= next_log_step_) {
    log_row();
    next_log_step_ += log_every_steps_;
  }
  if (frames_ && mbd_.steps() >= next_frame_step_) {
    frames_->write(mbd_, mbd_.steps() / frame_every_steps_);
    next_frame_step_ += frame_every_steps_;
  }
}

std::vector<double> Simulation::sample() const {
  const model::Machine& mc = model_.machine;
  std::vector<double> v;
  v.reserve(columns_.size());
  v.push_back(mbd_.time());
  for (std::size_t j = 0; j < mc.joints.size(); ++j) {
    if (!mc.joints[j].moves()) continue;
    v.push_back(mbd_.joint_position(static_cast<int>(j)));
    v.push_back(mbd_.joint_velocity(static_cast<int>(j)));
  }
  for (std::size_t d = 0; d < model_.drives.size(); ++d)
    v.push_back(mbd_.drive_effort(static_cast<int>(d)));
  v.push_back(mbd_.hitch_position());
  v.push_back(mbd_.hitch_speed());
  v.push_back(mbd_.hitch_height());
  v.push_back(mbd_.hitch_draft());
  v.push_back(mbd_.hitch_vertical());
  for (std::size_t l = 0; l < model_.loops.size(); ++l)
    v.push_back(mbd_.loop_gap(static_cast<int>(l)));
  return v;
}

void Simulation::log_row() {
  std::vector<double> v = sample();
  // The start row carries no efforts yet: statistics cover the rows after it.
  if (mbd_.steps() > 0)
    for (std::size_t i = 0; i < v.size(); ++i) stats_[i].add(v[i]);
  if (log_) log_->row(v);
  if (on_row) on_row(v);
}

void Simulation::advance(double until) {
  const double dt = model_.scene.time.mbd_dt;
  // The row at t = 0 shows the start state (efforts are zero before any step).
  if (mbd_.steps() == 0 && next_log_step_ == 0) probes();
  while (mbd_.time() + 0.5 * dt < until) {
    mbd_.step();
    probes();
  }
}

}  // namespace tilth::couple

#include "couple/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "core/error.h"
#include "couple/bed_source.h"
#include "couple/log_columns.h"
#include "couple/region_mass.h"
#include "dem/bed/bed.h"
#include "dem/bonds/bond_timestep.h"
#include "dem/liquid/liquid.h"
#include "dem/liquid/liquid_parts.h"
#include "dem/state_io.h"
#include "dem/step.h"

namespace tilth::couple {

namespace {

// Adds the wall time of its scope to `total` (s).
class Timed {
 public:
  explicit Timed(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~Timed() {
    total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  Timed(const Timed&) = delete;
  Timed& operator=(const Timed&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

void SignalStats::add(double v, double t) {
  if (count == 0 || v > max) {
    max = v;
    max_at = t;
  }
  if (count == 0) min = v;
  ++count;
  sum += v;
  sum_sq += v * v;
  min = std::min(min, v);
}

double SignalStats::rms() const {
  return count ? std::sqrt(sum_sq / static_cast<double>(count)) : 0.0;
}

Simulation::Simulation(const model::Model& model, const std::string& out_dir,
                       std::unique_ptr<dem::State> bed)
    : model_(model), bed_(std::move(bed)) {
  if (model.bed && !bed_) throw std::logic_error("a scene with a bed needs its settled state");
  if (bed_) surface0_ = surface_height(*bed_);
  // The seedbed metrics compare the bed at the end with the bed as it starts.
  if (bed_ && model.scene.metrics.seedbed)
    seedbed_start_ = std::make_unique<SeedbedSnapshot>(SeedbedSnapshot::of(*bed_));
  set_up(out_dir, false, 0);
}

Simulation::Simulation(const model::Model& model, const std::string& out_dir, ByteReader& in)
    : model_(model) {
  surface0_ = in.get<double>();
  const auto log_bytes = in.get<std::uint64_t>();
  if ((in.get<std::uint8_t>() != 0) != static_cast<bool>(model.bed))
    in.fail(model.bed ? "holds no bed, and the scene has one"
                      : "holds a bed, and the scene has none");
  if (model.bed) {
    bed_ = std::make_unique<dem::State>();
    dem::read_state(in, *bed_);
  }
  set_up(out_dir, true, log_bytes);
  steps_ = static_cast<long>(in.get<std::int64_t>());
  bonds_formed_ = in.get<std::uint8_t>() != 0;
  if (bonds_) dem::read_bonds(in, *bonds_, *bed_);
  if (mbd_) mbd_->read_state(in);
  if (walls_) walls_->read_state(in, *bed_);
  if (sources_) sources_->read_state(in);
  in.get_vector(stats_);
  if (stats_.size() != columns_.size()) in.fail("holds statistics for other log columns");
  in.get_vector(window_);
  if (window_.size() % columns_.size() != 0)
    in.fail("holds a statistics window of the wrong width");
  if (clearance_) clearance_->read_state(in);
  for (long* next :
       {&next_log_step_, &next_snapshot_step_, &next_frame_step_, &next_paraview_step_})
    *next = static_cast<long>(in.get<std::int64_t>());
  if (frames_) frames_->read_state(in);
  if (paraview_) paraview_->read_state(in);
  if (landing_) {
    landing_->read_state(in);
    next_landing_step_ = static_cast<long>(in.get<std::int64_t>());
  }
  if (clamps_) clamps_->read_state(in, *bed_);
  if (model.scene.metrics.seedbed && bed_) {
    seedbed_start_ = std::make_unique<SeedbedSnapshot>();
    seedbed_start_->read(in);
  }
  if (!at_boundary()) in.fail("was not written between coupling intervals");
}

void Simulation::write_state(ByteWriter& out) const {
  out.put(surface0_);
  out.put(static_cast<std::uint64_t>(log_ ? log_->bytes() : 0));
  out.put(static_cast<std::uint8_t>(bed_ != nullptr));
  if (bed_) dem::write_state(out, *bed_);
  out.put(static_cast<std::int64_t>(steps_));
  out.put(static_cast<std::uint8_t>(bonds_formed_));
  if (bonds_) dem::write_bonds(out, *bonds_);
  if (mbd_) mbd_->write_state(out);
  if (walls_) walls_->write_state(out);
  if (sources_) sources_->write_state(out);
  out.put_vector(stats_);
  out.put_vector(window_);
  if (clearance_) clearance_->write_state(out);
  for (long next : {next_log_step_, next_snapshot_step_, next_frame_step_, next_paraview_step_})
    out.put(static_cast<std::int64_t>(next));
  if (frames_) frames_->write_state(out);
  if (paraview_) paraview_->write_state(out);
  if (landing_) {
    landing_->write_state(out);
    out.put(static_cast<std::int64_t>(next_landing_step_));
  }
  if (clamps_) clamps_->write_state(out);
  if (seedbed_start_) seedbed_start_->write(out);
}

void Simulation::add_wall_by_part(const WallByPart& before) {
  wall_.bed += before.bed;
  wall_.machine += before.machine;
  wall_.sources += before.sources;
  wall_.log += before.log;
  wall_.frames += before.frames;
  wall_.paraview += before.paraview;
  wall_.snapshots += before.snapshots;
}

void Simulation::refuse_tools_inside_bed() {
  const model::Model& model = model_;
  // SPEC: a part placed inside a settled bed traps particles and gives meaningless
  // forces; it must enter from outside (or the bed be prepared around it).
  walls_->begin_interval(*mbd_);
  walls_->place(0.0);
  for (std::size_t i = 0; i < walls_->count(); ++i)
    if (std::size_t n = walls_->overlapping(i, *bed_); n > 0) {
      const model::Link& link = model.machine.links[static_cast<std::size_t>(walls_->link(i))];
      double top = 0.0;
      for (std::size_t p = 0; p < bed_->n; ++p) top = std::max(top, bed_->z[p] + bed_->radius[p]);
      throw InputError(
          model.scene.machine->position_where,
          fmt::format("link '{}' starts inside the bed ({} particles overlap it): a tool must "
                      "enter the bed from outside. Start it above the surface (highest "
                      "particle top at z = {:.4f} m) or outside the bin and let the hitch "
                      "bring it in",
                      link.name, n, top));
    }
}

void Simulation::set_up(const std::string& out_dir, bool resume, std::uint64_t log_bytes) {
  const model::Model& model = model_;
  // machine.height_from: surface places the machine from the bed's own surface.
  const bool from_surface = model.has_machine() && model.scene.machine->height_from_surface;
  if (model.has_machine())
    mbd_ = std::make_unique<mbd::Multibody>(model, from_surface ? surface0_ : 0.0);
  if (mbd_ && bed_ && !model.coupled.empty()) {
    walls_ = std::make_unique<LinkWalls>(model);
    // A resumed run's parts are where the checkpoint put them, maybe deep in the soil.
    if (!resume) refuse_tools_inside_bed();
  }
  coupling_ = model.bed ? model.scene.time.coupling : 1;
  if (walls_) clearance_ = std::make_unique<WallClearance>(model, *walls_, surface0_);
  // The solids get their starting liquid content now (a settled bed file holds none).
  if (bed_ && model.bed->dem->spec().liquid && !resume) dem::init_liquid(*model.bed->dem, *bed_);
  if (bed_ && model.bed->bonds) {
    bonds_ = std::make_unique<dem::Bonds>();
    if (!resume) form_bonds_when_due();
  }
  if (bed_ && !model.scene.bed->clamps.empty()) {
    clamps_ = std::make_unique<Clamps>(model);
    // A resumed run's clamps hold what the checkpoint says they held.
    if (!resume) clamps_->grip(*bed_, mbd_.get());
  }

  columns_ = log_columns(model);
  if (bed_ && model.scene.metrics.throwing) {
    landing_ = std::make_unique<Landing>(model);
    landing_every_steps_ =
        std::max(1L, std::lround(model.scene.metrics.throwing->every / model.base_dt()));
  }
  if (model.bed) {
    auto s = std::make_unique<Sources>(model);
    if (!s->empty()) sources_ = std::move(s);
  }
  if (!out_dir.empty())
    log_ = resume ? std::make_unique<post::CsvLog>(out_dir + "/log.csv", columns_, log_bytes)
                  : std::make_unique<post::CsvLog>(out_dir + "/log.csv", columns_);
  stats_.resize(columns_.size());
  const double base = model.base_dt();
  // Why round: intervals are multiples of the step in practice; rounding avoids drift.
  log_every_steps_ = std::max(1L, std::lround(model.scene.output.log_every / base));
  out_dir_ = out_dir;
  if (!out_dir.empty() && bed_ && model.scene.output.snapshot_every > 0.0)
    snapshot_every_steps_ = std::max(1L, std::lround(model.scene.output.snapshot_every / base));
  if (!out_dir.empty() && model.scene.output.frames) {
    const scene::FramesSpec& fs = *model.scene.output.frames;
    frames_ = std::make_unique<FrameProbe>(model, fs, out_dir + "/frames");
    frame_every_steps_ = std::max(1L, std::lround(fs.every / base));
  }
  if (!out_dir.empty() && model.scene.output.paraview_every > 0.0) {
    paraview_ = std::make_unique<ParaviewProbe>(model, out_dir + "/paraview");
    paraview_every_steps_ = std::max(1L, std::lround(model.scene.output.paraview_every / base));
  }
}

Simulation::~Simulation() = default;

double Simulation::time() const { return bed_ ? bed_->time : mbd_->time(); }

std::vector<double> Simulation::sample() const {
  std::vector<double> v;
  v.reserve(columns_.size());
  v.push_back(time());
  if (mbd_) {
    const model::Machine& mc = model_.machine;
    for (std::size_t j = 0; j < mc.joints.size(); ++j) {
      if (!mc.joints[j].moves()) continue;
      v.push_back(mbd_->joint_position(static_cast<int>(j)));
      v.push_back(mbd_->joint_velocity(static_cast<int>(j)));
    }
    for (std::size_t d = 0; d < model_.drives.size(); ++d)
      v.push_back(mbd_->drive_effort(static_cast<int>(d)));
    for (const model::Shaft& s : model_.shafts) {
      double total = 0.0;
      for (int d : s.drives) total += mbd_->drive_effort(d);
      v.push_back(total);
    }
    v.push_back(mbd_->hitch_position());
    v.push_back(mbd_->hitch_speed());
    v.push_back(mbd_->hitch_height());
    v.push_back(mbd_->hitch_draft());
    v.push_back(mbd_->hitch_vertical());
    for (std::size_t l = 0; l < model_.loops.size(); ++l)
      v.push_back(mbd_->loop_gap(static_cast<int>(l)));
    if (walls_)
      for (std::size_t i = 0; i < walls_->count(); ++i) {
        const Vec3& f = walls_->last_wrench(i).force;
        v.insert(v.end(), {f.x(), f.y(), f.z()});
      }
  }
  if (mbd_) {
    const model::Machine& mc = model_.machine;
    for (std::size_t i = 0; i < model_.roller_links.size(); ++i) {
      const int link = model_.roller_links[i];
      const double radius = model_.scene.output.rollers[i].radius;
      const model::Joint& j = mc.joints[static_cast<std::size_t>(
          mc.links[static_cast<std::size_t>(link)].parent_joint)];
      mbd::LinkState s = mbd_->link_state(link);
      // Slip against the forward speed: 1 - omega R / v, omega about the roller's own axis.
      const double omega = s.w.dot(s.pose.linear() * j.axis);
      const double travel = mbd_->hitch_speed();
      v.push_back(std::abs(travel) > 1e-9 ? 1.0 - omega * radius / travel : 0.0);
      // Sinkage: how far the roller's lowest point is below the bed's starting surface.
      v.push_back(bed_ ? surface0_ - (s.pose.translation().z() - radius) : 0.0);
    }
  }
  if (bed_) {
    v.push_back(static_cast<double>(bed_->n));
    v.push_back(static_cast<double>(bed_->removed));
    v.push_back(bed_->removed_mass);
    v.push_back(bed_->kinetic_energy());
    v.push_back(bed_->max_overlap_fraction);
    // The fastest particle at this row (a whip between two rows is not seen).
    double v2 = 0.0;
    for (std::size_t i = 0; i < bed_->n; ++i)
      v2 = std::max(
          v2, bed_->vx[i] * bed_->vx[i] + bed_->vy[i] * bed_->vy[i] + bed_->vz[i] * bed_->vz[i]);
    v.push_back(std::sqrt(v2));
    if (model_.bed->dem->spec().liquid) {
      const dem::LiquidTotals t = dem::liquid_totals(*model_.bed->dem, *bed_);
      const double on_parts = walls_ ? dem::liquid_on_parts(walls_->walls()) : 0.0;
      for (double x : {t.in_flight, t.absorbed, t.in_solids, t.removed, on_parts}) v.push_back(x);
      v.push_back(static_cast<double>(bed_->spent));
    }
    if (bonds_) {
      v.push_back(static_cast<double>(bonds_->size()));
      v.push_back(static_cast<double>(bonds_->broken));
    }
    if (clamps_)
      for (std::size_t i = 0; i < clamps_->count(); ++i) {
        const Vec3 f = clamps_->force(i);
        v.insert(v.end(), {f.x(), f.y(), f.z()});
      }
    if (sources_) sources_->sample(v);
    if (landing_) landing_->sample(v);
    for (std::size_t i = 0; i < model_.region_links.size(); ++i) {
      const scene::RegionSpec& g = model_.scene.output.regions[i];
      const int link = model_.region_links[i];
      const Iso3 to_box =
          link >= 0 && mbd_ ? mbd_->link_state(link).pose.inverse() : Iso3::Identity();
      v.push_back(mass_in_box(*bed_, to_box, dem::Box{g.box[0], g.box[1]}));
    }
  }
  return v;
}

void Simulation::log_row() {
  std::vector<double> v = sample();
  // The start row carries no efforts yet: statistics cover the rows after it (and after
  // output.stats_from, the start of the steady part).
  if (steps_ > 0 && v[0] >= model_.scene.output.stats_from - 1e-12) {
    for (std::size_t i = 0; i < v.size(); ++i) stats_[i].add(v[i], v[0]);
    window_.insert(window_.end(), v.begin(), v.end());
    if (clearance_) clearance_->observe(v[0]);
  }
  if (log_) log_->row(v);
  if (on_row) on_row(v);
}

void Simulation::probes() {
  // Before the log row: the row counts what this sweep took out.
  if (landing_ && steps_ >= next_landing_step_) {
    Timed t(wall_.log);
    landing_->sweep(*bed_);
    next_landing_step_ += landing_every_steps_;
  }
  if (steps_ >= next_log_step_) {
    Timed t(wall_.log);
    log_row();
    next_log_step_ += log_every_steps_;
  }
  if (snapshot_every_steps_ > 0 && steps_ >= next_snapshot_step_) {
    Timed t(wall_.snapshots);
    write_snapshot(fmt::format("{:06d}", steps_ / snapshot_every_steps_));
    next_snapshot_step_ += snapshot_every_steps_;
  }
  if (frames_ && steps_ >= next_frame_step_) {
    Timed t(wall_.frames);
    frames_->write(mbd_.get(), bed_.get(), time(), steps_ / frame_every_steps_, bonds_.get());
    next_frame_step_ += frame_every_steps_;
  }
  if (paraview_ && steps_ >= next_paraview_step_) {
    Timed t(wall_.paraview);
    paraview_->write(mbd_.get(), bed_.get(), time(), steps_ / paraview_every_steps_, bonds_.get());
    next_paraview_step_ += paraview_every_steps_;
  }
}

std::string Simulation::write_snapshot(const std::string& name) const {
  if (!bed_ || out_dir_.empty()) return {};
  std::filesystem::path dir = std::filesystem::path(out_dir_) / "snapshots";
  std::filesystem::create_directories(dir);
  std::string path = (dir / (name + ".tbed")).string();
  dem::save_bed(*bed_, path);
  return path;
}

void Simulation::form_bonds_when_due() {
  const model::BondModel& bm = *model_.bed->bonds;
  // Why half a step: the formation time is met by the step nearest to it.
  if (bonds_formed_ || bed_->time + 0.5 * model_.bed->dem->dt() < bm.at) return;
  const auto material = static_cast<std::uint16_t>(bm.material);
  const int cross = bm.cross;
  // Particles of `cross` bond to those of `material`, never to each other.
  dem::form_bonds(
      *bed_, *bonds_, bm.params,
      [&](std::size_t i) { return bed_->material[i] == material || bed_->material[i] == cross; },
      bm.reach,
      [&](std::size_t i, std::size_t j) {
        return bed_->material[i] == material || bed_->material[j] == material;
      });
  // A dt the bonds make unstable is refused now, with the numbers (dem/bonds/bond_timestep.h).
  const scene::BedSpec& spec = model_.bed->spec;
  dem::check_bond_time_step(*model_.bed->dem, *bed_, *bonds_,
                            spec.dt ? spec.dt_where : spec.bonds->where);
  bonds_formed_ = true;
}

void Simulation::dem_step(dem::MeshWalls* meshes) {
  dem::StepHooks hooks;
  if (clamps_) {
    hooks.before_forces = [this](std::uint64_t) { clamps_->hold(*bed_); };
    hooks.after_forces = [this](std::uint64_t) { clamps_->take_loads(*bed_); };
  }
  if (bonds_) {
    form_bonds_when_due();
    dem::advance_bonded(*model_.bed->dem, *bed_, *bonds_, 1, meshes, hooks);
  } else {
    dem::advance(*model_.bed->dem, *bed_, 1, meshes, hooks);
  }
}

void Simulation::add_stream(const dem::StreamSpec& spec) {
  if (!sources_) sources_ = std::make_unique<Sources>(model_);
  sources_->add_stream(spec);
}

void Simulation::step() {
  if (!bed_) {
    Timed t(wall_.machine);
    mbd_->step();
  } else if (!mbd_) {
    if (sources_) {
      Timed t(wall_.sources);
      sources_->emit(*bed_, nullptr, model_.bed->dem->dt());
    }
    Timed t(wall_.bed);
    dem_step(nullptr);
  } else {
    // Coupled: k DEM steps with the walls following the links, then one Bullet step
    // under the averaged wrench (LinkWalls).
    const long j = steps_ % coupling_;
    const double dt = model_.bed->dem->dt();
    if (sources_) {
      Timed t(wall_.sources);
      sources_->emit(*bed_, mbd_.get(), dt, walls_.get());
    }
    if (walls_) {
      Timed t(wall_.machine);
      if (j == 0) walls_->begin_interval(*mbd_);
      // dem::step computes forces at the end of its step: walls go where they will be then.
      walls_->place(static_cast<double>(j + 1) * dt);
    }
    if (clamps_) {
      if (j == 0) clamps_->begin_interval(mbd_.get());
      clamps_->place(static_cast<double>(j + 1) * dt);
    }
    {
      Timed t(wall_.bed);
      dem_step(walls_ ? &walls_->walls() : nullptr);
    }
    Timed t(wall_.machine);
    if (walls_) walls_->accumulate();
    if (j == coupling_ - 1) {
      if (walls_) walls_->apply(*mbd_);
      if (clamps_) clamps_->apply(*mbd_);
      mbd_->step();
    }
  }
  ++steps_;
}

void Simulation::advance(double until) {
  const double dt = model_.base_dt();
  // The row at t = 0 shows the start state (efforts are zero before any step).
  if (steps_ == 0 && next_log_step_ == 0) probes();
  bool stopping = false;
  while (time() + 0.5 * dt < until) {
    step();
    probes();
    if (at_boundary() && on_boundary) on_boundary();
    stopping = stopping || (stop_requested && stop_requested());
    // A stop waits for the end of the coupling interval, where the state can be saved.
    if (stopping && at_boundary()) {
      interrupted_ = true;
      return;
    }
  }
}

}  // namespace tilth::couple

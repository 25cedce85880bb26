// Simulation::advance(until): steps the machine (Bullet), the bed (DEM) or both, coupled
// through LinkWalls, and runs the probes (CSV log rows, statistics, frames) at their own
// intervals. Holds only what the scene uses.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/byte_io.h"
#include "couple/clamps.h"
#include "couple/frame_probe.h"
#include "couple/landing.h"
#include "couple/link_walls.h"
#include "couple/paraview_probe.h"
#include "couple/seedbed_metric.h"
#include "couple/sources.h"
#include "couple/wall_clearance.h"
#include "dem/bonds/bonds.h"
#include "dem/state.h"
#include "mbd/multibody.h"
#include "model/model.h"
#include "post/csv_log.h"

namespace tilth::couple {

// Running mean, extremes and rms of one logged signal.
struct SignalStats {
  long count = 0;
  double sum = 0.0, sum_sq = 0.0;
  double min = 0.0, max = 0.0;
  double max_at = 0.0;  // s, time of the (first) largest value (e.g. a peak force)
  void add(double v, double t = 0.0);
  double mean() const { return count ? sum / static_cast<double>(count) : 0.0; }
  double rms() const;
};

// Wall time of a run by part (s), for summary.json's run.wall_by_part_s and the report.
struct WallByPart {
  double bed = 0.0;        // DEM steps (contacts, bonds, liquid, the walls' forces)
  double machine = 0.0;    // Bullet steps and placing the link walls
  double sources = 0.0;    // streams and nozzles
  double log = 0.0;        // log rows and statistics
  double frames = 0.0;     // still images
  double paraview = 0.0;   // ParaView files
  double snapshots = 0.0;  // bed files
};

class Simulation {
 public:
  // `out_dir` empty: no files at all (tests); else log.csv and, when the scene asks for
  // them, frames/ inside it. `bed`: the settled bed to start from (scenes with a bed).
  Simulation(const model::Model& model, const std::string& out_dir,
             std::unique_ptr<dem::State> bed = {});
  // Continues the run a checkpoint's state records (write_state): log.csv in `out_dir` is
  // cut to where it was then and continued, frames and series go on from there. Throws
  // InputError when the record does not fit the scene.
  Simulation(const model::Model& model, const std::string& out_dir, ByteReader& state);
  ~Simulation();

  // Everything the run changes, for a checkpoint (wall times aside: they are not state).
  // Only between coupling intervals (at_boundary()); advance() stops at one when asked to.
  void write_state(ByteWriter& out) const;
  bool at_boundary() const { return steps_ % coupling_ == 0; }
  // Called after the probes at every step that ends a coupling interval (checkpoints).
  std::function<void()> on_boundary;

  // Steps until the simulated time reaches `until` (s), or until `stop_requested` says so
  // after a step (then interrupted() is true, after the steps to the end of the coupling
  // interval, so that the state can be checkpointed). Throws NumericalError.
  void advance(double until);
  bool interrupted() const { return interrupted_; }
  // Asked after every step (a signal handler's flag); empty: never stop early.
  std::function<bool()> stop_requested;
  double time() const;
  long steps() const { return steps_; }  // base steps (DEM when there is a bed)

  bool has_machine() const { return mbd_ != nullptr; }
  bool has_bed() const { return bed_ != nullptr; }
  const mbd::Multibody& machine() const { return *mbd_; }
  mbd::Multibody& machine() { return *mbd_; }
  const dem::State& bed() const { return *bed_; }
  dem::State& bed() { return *bed_; }
  const LinkWalls* walls() const { return walls_.get(); }
  double surface0() const { return surface0_; }  // m, the bed's surface when the run started
  // The bonds (bed.bonds), or nullptr: none in the scene, or not formed yet.
  const dem::Bonds* bonds() const { return bonds_formed_ ? bonds_.get() : nullptr; }

  const std::vector<std::string>& columns() const { return columns_; }
  // Statistics per logged column (same order as columns()), over the logged rows.
  const std::vector<SignalStats>& stats() const { return stats_; }
  // The rows of the statistics window (from output.stats_from), row-major, columns() wide.
  const std::vector<double>& window_rows() const { return window_; }
  // Closest approach of the contact links to the bin's walls in the window; null without
  // a bed or contact links.
  const WallClearance* wall_clearance() const { return clearance_.get(); }
  // The landed stalk (metrics.throwing), or nullptr.
  const Landing* landing() const { return landing_.get(); }
  const Clamps* clamps() const { return clamps_.get(); }
  // The bed as the run started (metrics.seedbed), or nullptr.
  const SeedbedSnapshot* seedbed_start() const { return seedbed_start_.get(); }
  int frames_written() const { return frames_ ? frames_->written() : 0; }
  int paraview_written() const { return paraview_ ? paraview_->written() : 0; }
  const WallByPart& wall_by_part() const { return wall_; }
  // A resumed run's wall time adds to that of the runs before it.
  void add_wall_by_part(const WallByPart& before);
  // Saves the bed as DIR/snapshots/NAME.tbed (readable by tilth render); "" when no bed or
  // no output folder. Used for the scene's snapshots and for a last look after a failure.
  std::string write_snapshot(const std::string& name) const;
  // Between steps (the public API): a stream of new particles fixed in the world, made
  // from the next step on; needs a bed. Not in checkpoints: the caller stops writing them.
  void add_stream(const dem::StreamSpec& spec);
  // Called after every logged row with the row's values (tests, progress display).
  std::function<void(const std::vector<double>&)> on_row;

 private:
  // What both constructors do; `resume`: the state comes from a checkpoint (no first-start
  // checks, bonds and liquid as saved, the log continued at log_bytes).
  void set_up(const std::string& out_dir, bool resume, std::uint64_t log_bytes);
  // SPEC: throws InputError when a coupled link starts inside the bed.
  void refuse_tools_inside_bed();
  void step();
  // One DEM step, with the bond pass after the contact forces when there are bonds.
  void dem_step(dem::MeshWalls* meshes);
  // Bonds the scene's pairs (bed.bonds) once the time reaches bed.bonds.at.
  void form_bonds_when_due();
  std::vector<double> sample() const;
  void log_row();
  void probes();

  const model::Model& model_;
  std::unique_ptr<mbd::Multibody> mbd_;
  std::unique_ptr<dem::State> bed_;
  std::unique_ptr<LinkWalls> walls_;
  std::unique_ptr<Sources> sources_;   // when the scene has streams or nozzles
  std::unique_ptr<dem::Bonds> bonds_;  // when the scene has bed.bonds
  std::unique_ptr<Clamps> clamps_;     // when the scene has bed.clamps
  bool bonds_formed_ = false;
  int coupling_ = 1;       // DEM steps per Bullet step
  double surface0_ = 0.0;  // m, the bed's surface at the start
  long steps_ = 0;
  std::vector<std::string> columns_;
  std::unique_ptr<post::CsvLog> log_;
  std::vector<SignalStats> stats_;
  std::vector<double> window_;
  std::unique_ptr<WallClearance> clearance_;
  std::unique_ptr<FrameProbe> frames_;
  long next_log_step_ = 0;
  long log_every_steps_ = 1;
  std::string out_dir_;
  long next_snapshot_step_ = 0;
  long snapshot_every_steps_ = 0;
  long next_frame_step_ = 0;
  long frame_every_steps_ = 0;
  WallByPart wall_;
  bool interrupted_ = false;
  std::unique_ptr<ParaviewProbe> paraview_;
  std::unique_ptr<Landing> landing_;  // metrics.throwing
  long next_landing_step_ = 0;
  std::unique_ptr<SeedbedSnapshot> seedbed_start_;  // metrics.seedbed
  long landing_every_steps_ = 0;
  long next_paraview_step_ = 0;
  long paraview_every_steps_ = 0;
};

}  // namespace tilth::couple

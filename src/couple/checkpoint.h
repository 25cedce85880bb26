// Checkpoints of a run and resuming from them: DIR/checkpoints/step_NNNNNNNNNNNN.tck, a
// framed file (core/byte_io.h: version, checksum) holding what the run was (the scene's
// fingerprint, tilth's version), where it was (time, steps, wall time, the bed's
// preparation report) and the whole Simulation state. Written atomically and synced; the
// last two are kept. `tilth run SCENE --resume DIR` continues bit for bit (docs/reliability.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "couple/bed_source.h"
#include "couple/simulation.h"
#include "model/model.h"

namespace tilth::couple {

// The scene as run, one "dotted.key = value" line per scalar of the settings after the
// overrides, and the machine's URDF by checksum. time.end and output.checkpoint_every are
// left out: a resume may run further or checkpoint at another interval.
std::vector<std::string> scene_fingerprint(const model::Model& model);
// What changed from `before` to `now`, one line each ("bed.dt: 0.2 rayleigh -> 0.1
// rayleigh", "added: ...", "removed: ..."); empty when nothing did.
std::vector<std::string> fingerprint_changes(const std::vector<std::string>& before,
                                             const std::vector<std::string>& now);

// Where a checkpointed run stood (besides its Simulation state).
struct CheckpointInfo {
  std::string version;                   // tilth's
  std::vector<std::string> fingerprint;  // scene_fingerprint
  double time = 0.0;                     // s simulated
  std::int64_t steps = 0;
  double wall_s = 0.0;  // s of wall time stepping, over every run that led here
  WallByPart wall_by_part;
  bool has_bed_report = false;
  BedReport bed;
  std::uint64_t state_hash = 0;  // FNV-1a of the Simulation state (equal states, equal hash)
};

// The checkpoint kept, read back: its information and the reader positioned at the state.
struct Checkpoint {
  std::string path;
  CheckpointInfo info;
  std::vector<char> payload;
  std::size_t state_at = 0;  // byte of the payload where the Simulation state starts
};

// "step_000000012345.tck" names in DIR/checkpoints, oldest first.
std::vector<std::string> list_checkpoints(const std::string& out_dir);
// Removes DIR/checkpoints' files: a new run in a folder makes an older run's checkpoints
// meaningless (its log is rewritten), and a resume must never pick one of them up.
void remove_checkpoints(const std::string& out_dir);
// The newest checkpoint in DIR that reads back whole; a newer one that does not (killed
// while being written is impossible, but a corrupt disk is not) is skipped with a line in
// `skipped`. Throws InputError when there is none.
Checkpoint read_latest_checkpoint(const std::string& out_dir, std::vector<std::string>& skipped);
// Reads one checkpoint file; throws InputError on a truncated, corrupt or foreign file.
Checkpoint read_checkpoint(const std::string& path);

// FNV-1a of the Simulation's state now (the summary's state hash when no checkpoint is due).
std::uint64_t state_hash(const Simulation& sim);

// Writes checkpoints of one run when they are due.
class Checkpointer {
 public:
  // `info`: the run's fingerprint, version, bed report; time, steps and wall are filled at
  // each write. `wall_before`: wall time of the runs this one resumes.
  Checkpointer(const model::Model& model, std::string out_dir, CheckpointInfo info);
  // Called at every coupling boundary: writes when the interval (simulated time) has passed,
  // or, in the automatic mode, when auto_due.
  void maybe_write(const Simulation& sim, double wall_s);
  // Writes now (a stop). Returns the path. Throws OutputError.
  std::string write(const Simulation& sim, double wall_s);
  // At the end of a run: with an interval, always; in the automatic mode when auto_due.
  bool final_due(const Simulation& sim, double wall_s) const {
    return every_ > 0.0 || (every_ < 0.0 && auto_due(sim, wall_s));
  }
  // The automatic mode's rule: after a minute of stepping, a checkpoint is due when all
  // written so far and this one (the last one's cost, or for the first one its estimated
  // size at 75 MB/s) stay within 2 % of the wall time so far.
  bool auto_due(const Simulation& sim, double wall_s) const;
  static constexpr double kAutoMinimum = 60.0;  // s of wall time before the first
  static constexpr double kAutoShare = 0.02;    // of the wall time, at most
  std::uint64_t last_hash() const { return info_.state_hash; }
  const std::string& last_path() const { return last_path_; }  // "" before the first
  int written() const { return written_; }
  double write_seconds() const { return write_seconds_; }  // spent writing, all checkpoints

 private:
  const model::Model& model_;
  std::string folder_;
  CheckpointInfo info_;
  double every_ = 0.0;  // s simulated; < 0 automatic; 0 none
  double next_time_ = 0.0;
  double wall_start_ = 0.0;  // s: the wall time of the runs before this one (a resume)
  double last_cost_ = 0.0;   // s the last write took
  int written_ = 0;
  double write_seconds_ = 0.0;
  std::string last_path_;
};

}  // namespace tilth::couple

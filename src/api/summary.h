// summary.json: what was run (scene, version, settings after overrides), how it went
// (status, steps, simulated and wall time) and the statistics of the logged signals.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "couple/bed_source.h"
#include "couple/simulation.h"
#include "model/model.h"
#include "post/json.h"

namespace tilth::api {

class Summary {
 public:
  Summary(const model::Model& model, std::string path);
  void set_run(const couple::Simulation& sim, double wall_seconds);
  void set_bed(const couple::BedReport& report);
  // The run's last checkpoint (empty path: none written) and the state hash at the end
  // (none: the run ended inside a coupling interval, where no state is saved).
  void set_checkpoint(const std::string& path, std::optional<std::uint64_t> state_hash, int written,
                      double write_seconds);
  // A resumed run: the checkpoint it continued from and that checkpoint's time.
  void set_resumed(const std::string& path, double time);
  // The published metrics the scene computes (summary.json `metrics`), set at the run's end.
  void set_metrics(post::Json metrics) { json_["metrics"] = std::move(metrics); }
  // The metrics set are of a run that stopped at `until` s before its end (`why`: "failed",
  // "interrupted"): summary.json `metrics_partial` and a warning say so. After set_run.
  void mark_metrics_partial(double until, const std::string& why);
  // Rewrites the file atomically with `status` ("running", "complete", "failed"); with an
  // empty path only the status changes (a simulation without an output folder).
  void write(const std::string& status, const std::string& message = "");
  // A change made from the public API during the run (drive speed, a source), said in
  // summary.json's warnings.
  void add_change(const std::string& w) { changes_.push_back(w); }
  // A warning that comes with the metrics (after set_run): in summary.json's warnings.
  void add_warning(const std::string& w);
  std::string text() const { return json_.dump(); }
  // What the run should be read with (summary.json `warnings`), also for stderr.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::string path_;
  double stats_from_ = 0.0;
  // Fills each signal's `steadiness` and the warnings of the checked ones (post/steady.h).
  void set_steadiness(const couple::Simulation& sim);

  std::vector<std::string> warnings_;
  std::vector<std::string> changes_;  // add_change, kept in warnings_ by every set_run
  std::vector<std::string> not_steady_;
  post::Json json_;
  const model::Model& model_;
};

}  // namespace tilth::api

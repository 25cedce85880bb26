// summary.json: what was run (scene, version, settings after overrides), how it went
// (status, steps, simulated and wall time) and the statistics of the logged signals.
#pragma once

#include <string>

#include "couple/bed_source.h"
#include "couple/simulation.h"
#include "model/model.h"
#include "post/json.h"

namespace tilth::app {

class Summary {
 public:
  Summary(const model::Model& model, std::string path);
  void set_run(const couple::Simulation& sim, double wall_seconds);
  void set_bed(const couple::BedReport& report);
  // Rewrites the file atomically with `status` ("running", "complete", "failed").
  void write(const std::string& status, const std::string& message = "");

 private:
  std::string path_;
  double stats_from_ = 0.0;
  post::Json json_;
};

}  // namespace tilth::app

// study/design: the runs of a study. A grid runs every combination of the varied values;
// one-at-a-time runs the baseline, then each key's other values with the rest at baseline;
// a designed experiment runs its coded design (study/doe) on the factors' low and high
// levels, then its centre runs.
#pragma once

#include <string>
#include <vector>

#include "scene/document.h"
#include "study/study_file.h"

namespace tilth::study {

struct Run {
  std::size_t index = 0;            // 0, 1, ... in design order
  std::string name;                 // folder name under OUT/runs, e.g. "003"
  std::vector<std::string> values;  // each factor's value, as --set takes it
  // Grid and one-at-a-time: index of each factor's value; designed experiments: empty.
  std::vector<std::size_t> levels;
  // Designed experiments: the coded setting, and what the run is for: "design" (a run of
  // the design), "centre", "axial", "path" (steepest ascent), "confirmation".
  std::vector<double> coded;
  std::string role;
  // Settings that are not factors: a replicated centre run's design.replicate_by value.
  std::vector<scene::Override> extra;
  bool reference = false;
  // A bed file of its own (absolute path), when the run's settings change the bed's recipe
  // (study/runner.h, plan_beds); empty: the scene's bed.file.
  std::string bed_file;
  // The --set overrides of this run: the study's fixed set, the varied keys, then its own
  // bed file when it has one.
  std::vector<scene::Override> overrides(const StudyFile& s) const;
  // "time.coupling=4 bed.dt=1e-4 s", for tables.
  std::string label(const StudyFile& s) const;
};

std::vector<Run> design_runs(const StudyFile& s);

// A run at a coded setting (a follow-up: path or confirmation), numbered after `runs`.
Run coded_run(const StudyFile& s, const std::vector<Run>& runs, const std::vector<double>& coded,
              const std::string& role);

}  // namespace tilth::study

// study/analysis: the response model of a designed experiment (factorial, Plackett-Burman,
// central composite, Box-Behnken, steepest ascent) fitted to its runs, the follow-up runs it
// asks for (the path of steepest ascent, or a confirmation run at the setting the model says
// reaches the target), and analysis.md: the terms with their effects, F and p, the model's
// R^2 and lack of fit, the setting for the target and what the follow-up runs gave.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "study/design.h"
#include "study/doe/response_model.h"
#include "study/runner.h"
#include "study/study_file.h"

namespace tilth::study {

struct Analysis {
  bool fitted = false;
  std::string why_not;  // when not fitted: why
  doe::ModelOrder order = doe::ModelOrder::kLinear;
  doe::ModelFit fit;
  std::vector<std::size_t> used;     // the runs fitted (completed runs of the design)
  std::vector<std::size_t> dropped;  // runs of the design that gave no response
  bool has_setting = false;          // the setting for the target
  Eigen::VectorXd setting;           // coded
  double predicted = 0.0;            // the model's response there
};

// The model a design fits: main effects for screening and steepest ascent, main effects and
// two-factor interactions for a factorial, the full quadratic for a response surface.
doe::ModelOrder model_order(Design d);

Analysis analyse(const StudyFile& s, const std::vector<Run>& runs,
                 const std::vector<RunResult>& results);

// The runs the analysis asks for after the design's: steepest ascent's path, or with a
// target, one confirmation run at the model's setting for it; numbered after `runs`.
std::vector<Run> follow_up_runs(const StudyFile& s, const std::vector<Run>& runs,
                                const Analysis& a);

// analysis.md: returns its path.
std::string write_analysis(const StudyFile& s, const std::vector<Run>& runs,
                           const std::vector<RunResult>& results, const Analysis& a,
                           const std::string& out);

}  // namespace tilth::study

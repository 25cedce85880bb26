// report.html for a run's output folder (tilth report OUT, or output.report: true): the
// scene and its parameters, metrics, warnings, where the wall time went, every logged
// signal against time, the efforts against the crank angle, the frames, and the bed's
// preparation. For a study's folder: the study table and its error-versus-cost plots.
#pragma once

#include <string>

namespace tilth::report {

// Writes FOLDER/report.html (atomically) and returns its path. A study's folder (it holds
// study.csv) gets the study report. Throws tilth::InputError when FOLDER has no
// summary.json or study.csv, or one of them cannot be read.
std::string write_report(const std::string& folder);

std::string write_run_report(const std::string& folder);
std::string write_study_report(const std::string& folder);

}  // namespace tilth::report

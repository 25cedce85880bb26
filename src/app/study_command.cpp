// tilth study: loads and checks a study, runs what has not run, writes the report.
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "app/commands.h"
#include "core/error.h"
#include "report/run_report.h"
#include "study/analysis.h"
#include "study/design.h"
#include "study/report.h"
#include "study/runner.h"

namespace fs = std::filesystem;

namespace tilth::app {

namespace {

// This program's own path: the runs are `tilth run` processes of the same build.
std::string self_path() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) throw std::runtime_error("study: cannot find the tilth program (/proc/self/exe)");
  std::string path(buf, static_cast<std::size_t>(n));
  // A program rebuilt while the study runs reads " (deleted)": the runs take the new one.
  const std::string deleted = " (deleted)";
  if (path.size() > deleted.size() &&
      path.compare(path.size() - deleted.size(), deleted.size(), deleted) == 0)
    path.resize(path.size() - deleted.size());
  return path;
}

}  // namespace

int study_command(const StudyOptions& opt) {
  const study::StudyFile s = study::load_study(opt.file);
  std::vector<study::Run> runs = study::design_runs(s);
  const auto ref =
      std::find_if(runs.begin(), runs.end(), [](const study::Run& r) { return r.reference; });
  if (ref == runs.end())
    throw InputError(s.reference_where, "reference: no run of the design has it");
  // By index: follow-up runs are appended to `runs` later, which moves its elements.
  const std::size_t ref_index = ref->index;
  study::validate_against_scene(s, runs);
  if (opt.plan) {
    fmt::print("study {}: {} runs of {} ({} design), all checked against the scene{}:\n", s.name,
               runs.size(), s.scene, study::design_name(s.design),
               s.coded() ? "; the analysis may add follow-up runs" : "");
    for (const study::Run& r : runs)
      fmt::print("  {}{}{}  {}\n", r.name, r.reference ? " (ref)" : "",
                 r.role.empty() || r.role == "design" ? "" : " " + r.role, r.label(s));
    return kExitOk;
  }

  const fs::path out = opt.out.empty() ? fs::path("out") / "studies" / s.name : fs::path(opt.out);
  study::plan_beds(s, runs, out.string());
  fs::create_directories(out);
  const int cores = omp_get_num_procs();
  study::RunnerOptions ro;
  ro.tilth = self_path();
  ro.out = out.string();
  ro.jobs = opt.jobs;
  // Jobs and threads share the cores: each run gets cores / jobs threads unless the study
  // file says how many.
  ro.threads = s.threads > 0 ? s.threads : std::max(1, cores / opt.jobs);
  ro.say = [](const std::string& line) { std::cerr << "study: " << line << "\n"; };
  fmt::print(
      "study {}: {} runs of {} ({} design), {} at a time with {} thread{} each on {} "
      "cores; reference run {} ({}); outputs in {}/\n",
      s.name, runs.size(), s.scene, study::design_name(s.design), ro.jobs, ro.threads,
      ro.threads == 1 ? "" : "s", cores, ref->name, ref->label(s), out.string());
  if (ro.jobs * ro.threads > cores)
    fmt::print(
        "note: {} jobs x {} threads is more than the {} cores: runs will slow each other "
        "and their wall times will say so\n",
        ro.jobs, ro.threads, cores);
  study::prepare_beds(s, runs, ro);
  std::vector<study::RunResult> results = study::run_study(s, runs, ro);
  std::string analysis_file;
  if (s.coded()) {
    // A designed experiment: fit its model, run the follow-ups it asks for (the path of
    // steepest ascent, a confirmation run at the setting for the target), then write it up.
    study::Analysis a = study::analyse(s, runs, results);
    const std::vector<study::Run> more = study::follow_up_runs(s, runs, a);
    if (!more.empty()) {
      fmt::print("study {}: {} follow-up run{} ({})\n", s.name, more.size(),
                 more.size() == 1 ? "" : "s", more.front().role);
      runs.insert(runs.end(), more.begin(), more.end());
      study::validate_against_scene(s, runs);
      study::plan_beds(s, runs, out.string());
      study::prepare_beds(s, runs, ro);
      results = study::run_study(s, runs, ro);
    }
    analysis_file = study::write_analysis(s, runs, results, a, out.string());
  }
  const study::ReportFiles files = study::write_report(s, runs, results, ref_index, out.string());
  fmt::print("study {}: {} (table), {} (Markdown)", s.name, files.csv, files.markdown);
  for (const std::string& p : files.plots) fmt::print(", {}", p);
  if (!analysis_file.empty()) fmt::print(", {} (the model)", analysis_file);
  // The page for the browser; its failure is said, the study's own files are all there.
  try {
    fmt::print(", {} (the page)", report::write_study_report(out.string()));
  } catch (const std::exception& e) {
    std::cerr << fmt::format("\ntilth: warning: report.html not written: {}", e.what());
  }
  fmt::print("\n");
  if (!files.plot_note.empty()) fmt::print("note: {}\n", files.plot_note);
  const study::RunResult& r = results[ref_index];
  if (r.exit_code != 0)
    throw NumericalError(0.0, fmt::format("study {}: the reference run {} did not complete "
                                          "(exit {}: {}), so no errors can be given",
                                          s.name, runs[ref_index].name, r.exit_code, r.message));
  return kExitOk;
}

}  // namespace tilth::app

// The study runner (src/study): study files are validated like scenes (file:line:column),
// designs give the runs they promise, the Pareto front and errors are what their
// definitions say, and a whole study of a small bed runs as processes, keeps an unstable
// run (exit 3) as a result and resumes without running finished runs again.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "study/design.h"
#include "study/report.h"
#include "study/runner.h"
#include "study/study_file.h"
#include "support/scene_fixture.h"

namespace tilth::study {
namespace {

using testing::TempDir;

// A bed without a machine: a few hundred M1 soil spheres dropped into a small bin, no bed
// file (prepared by every run, in well under a second).
std::string small_bed_scene() {
  return "tilth: 1\nname: small_bed\ntime: {end: 0.05 s}\nbed:\n  dt: 2.5e-4 s\n" +
         testing::kM1SoilAndSteel + R"(  bin: {size: [0.12 m, 0.12 m, 0.3 m], material: steel}
  fill: {material: soil, radius: 10 mm, height: 0.2 m, settle: {max_time: 0.02 s}}
  max_overlap: 0.5
output: {log_every: 2.5 ms}
)";
}

const char* kStudy = R"(tilth_study: 1
name: small
scene: scene.yaml
vary:
  bed.max_overlap: [0.5, 0.3, 0.01]
reference: {bed.max_overlap: 0.5}
responses:
  energy: signals.bed.kinetic_energy.mean
  particles: bed.particles
threads: 1
)";

std::string error_of(const std::string& path) {
  try {
    StudyFile s = load_study(path);
    validate_against_scene(s, design_runs(s));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(StudyFile, BadStudiesAreLocatedErrors) {
  TempDir dir;
  dir.write("scene.yaml", small_bed_scene());
  struct Case {
    const char* name;
    std::string text;
    const char* expect;  // location and words
  };
  const std::string head = "tilth_study: 1\nscene: scene.yaml\n";
  const std::string resp = "responses: {e: signals.bed.kinetic_energy.mean}\n";
  const Case cases[] = {
      {"unknown_key",
       head + "vary: {time.end: [0.05 s]}\nreference: {time.end: 0.05 s}\n" + resp + "jobs: 2\n",
       "unknown_key.yaml:6:1: error: unknown key 'jobs'"},
      {"empty_values", head + "vary: {time.end: []}\nreference: {time.end: 0.05 s}\n" + resp,
       "empty_values.yaml:3:18: error: vary.time.end: expected a non-empty list"},
      {"reference_not_a_value",
       head + "vary: {time.end: [0.05 s, 0.04 s]}\nreference: {time.end: 1 s}\n" + resp,
       "reference_not_a_value.yaml:4:23: error: reference.time.end: '1 s' is not one of the "
       "values"},
      {"reference_missing_key",
       head +
           "vary: {time.end: [0.05 s], bed.max_overlap: [0.5]}\nreference: {time.end: 0.05 s}\n" +
           resp,
       "reference_missing_key.yaml:4:12: error: reference: no value for 'bed.max_overlap'"},
      {"unknown_scene_key", head + "vary: {bed.bogus: [1]}\nreference: {bed.bogus: 1}\n" + resp,
       "unknown_scene_key.yaml:3:8: error: run 000 (bed.bogus=1): "},
      {"bad_value",
       head + "vary: {time.end: [5 furlongs]}\nreference: {time.end: 5 furlongs}\n" + resp,
       "bad_value.yaml:3:8: error: run 000 (time.end=5 furlongs): "},
      {"response_not_in_summary",
       head + "vary: {time.end: [0.05 s]}\nreference: {time.end: 0.05 s}\n" +
           "responses: {draft: signals.hitch.draft.mean}\n",
       "response_not_in_summary.yaml:5:20: error: responses.draft: 'signals.hitch.draft.mean': "
       "the scene's log has no such signal"},
      {"metric_the_scene_lacks",
       head + "vary: {time.end: [0.05 s]}\nreference: {time.end: 0.05 s}\n" +
           "responses: {mix: metrics.mixing_index}\n",
       "metric_the_scene_lacks.yaml:5:18: error: responses.mix: 'metrics.mixing_index': the "
       "scene computes no metrics"},
      // A name past the system's limit is "no such file" (fuzz_study found it escaping).
      {"scene_name_too_long",
       "tilth_study: 1\nscene: " + std::string(5000, 'x') + ".yaml\n" +
           "vary: {time.end: [0.05 s]}\nreference: {time.end: 0.05 s}\n" + resp,
       "scene_name_too_long.yaml:2:8: error: scene: no such file"},
      {"response_bad_stat",
       head + "vary: {time.end: [0.05 s]}\nreference: {time.end: 0.05 s}\n" +
           "responses: {e: signals.bed.kinetic_energy.median}\n",
       "response_bad_stat.yaml:5:16: error: responses.e: 'signals.bed.kinetic_energy.median': "
       "'median' is not a statistic"},
      {"one_at_a_time_reference_off_two",
       head +
           "design: one_at_a_time\nvary: {time.end: [0.05 s, 0.04 s], bed.max_overlap: [0.5, "
           "0.4]}\n" +
           "reference: {time.end: 0.04 s, bed.max_overlap: 0.4}\n" + resp,
       "one_at_a_time_reference_off_two.yaml:5:12: error: reference: a one_at_a_time design runs"},
      {"unknown_design",
       head + "design: latin\nvary: {time.end: [0.05 s]}\nreference: {time.end: 0.05 s}\n" + resp,
       "unknown_design.yaml:3:9: error: design: 'latin' is not a design"},
      {"three_levels",
       head + "design: factorial\nvary: {time.end: [0.04 s, 0.05 s, 0.06 s]}\n" + resp,
       "three_levels.yaml:4:18: error: vary.time.end: a factorial design takes two levels"},
      {"level_units_differ", head + "design: factorial\nvary: {time.end: [40 ms, 0.05 s]}\n" + resp,
       "level_units_differ.yaml:4:26: error: vary.time.end: the high level's unit 's' is not "
       "the low level's 'ms'"},
      {"level_not_a_number", head + "design: factorial\nvary: {time.end: [short, long]}\n" + resp,
       "level_not_a_number.yaml:4:19: error: vary.time.end.0: a designed experiment's levels "
       "are numbers"},
      {"levels_reversed", head + "design: factorial\nvary: {time.end: [0.05 s, 0.04 s]}\n" + resp,
       "levels_reversed.yaml:4:27: error: vary.time.end: the high level must be above"},
      {"coded_reference",
       head +
           "design: factorial\nvary: {time.end: [0.04 s, 0.05 s]}\nreference: {time.end: "
           "0.04 s}\n" +
           resp,
       "coded_reference.yaml:5:12: error: reference: a designed experiment's reference is its "
       "first centre run"},
      {"box_behnken_two_factors",
       head +
           "design: box_behnken\nvary: {time.end: [0.04 s, 0.05 s], bed.max_overlap: [0.3, "
           "0.5]}\n" +
           resp,
       "box_behnken_two_factors.yaml:4:7: error: vary: a box_behnken design here takes 3 to 5 "
       "factors, not 2"},
      {"design_setting_elsewhere",
       head + "design: {type: factorial, axial: rotatable}\nvary: {time.end: [0.04 s, 0.05 s]}\n" +
           resp,
       "design_setting_elsewhere.yaml:3:27: error: design: 'axial' is not a setting of a "
       "factorial design"},
      {"analysis_unknown_response",
       head + "design: factorial\nvary: {time.end: [0.04 s, 0.05 s]}\n" + resp +
           "analysis: {response: draft}\n",
       "analysis_unknown_response.yaml:6:22: error: analysis.response: 'draft' is not one of the "
       "study's responses"},
      {"identical_centre_runs",
       head + "design: {type: factorial, centre: 3}\nvary: {time.end: [0.04 s, 0.05 s]}\n" + resp,
       "identical_centre_runs.yaml:3:35: error: design.centre: 3 centre runs with the same "
       "settings would give the same result 3 times"},
      {"analysis_of_a_grid",
       head + "vary: {time.end: [0.05 s]}\nreference: {time.end: 0.05 s}\n" + resp +
           "analysis: {response: e}\n",
       "analysis_of_a_grid.yaml:6:11: error: analysis: a grid study is not analysed"},
  };
  for (const Case& c : cases) {
    const std::string path = dir.write(std::string(c.name) + ".yaml", c.text);
    const std::string what = error_of(path);
    EXPECT_NE(what.find(c.expect), std::string::npos) << c.name << ": " << what;
  }
}

TEST(StudyDesign, GridAndOneAtATimeRuns) {
  StudyFile s;
  s.factors = {{"a", {}, {"1", "2"}, {}, 0, 0, ""}, {"b", {}, {"x", "y", "z"}, {}, 0, 0, ""}};
  s.reference = {1, 2};
  s.baseline = {0, 1};
  const std::vector<study::Run> grid = design_runs(s);
  ASSERT_EQ(grid.size(), 6u);
  EXPECT_EQ(grid[0].label(s), "a=1 b=x");
  EXPECT_EQ(grid[1].label(s), "a=1 b=y");  // the last key fastest
  EXPECT_EQ(grid[5].label(s), "a=2 b=z");
  EXPECT_TRUE(grid[5].reference);
  EXPECT_EQ(grid[5].name, "005");
  s.design = Design::kOneAtATime;
  s.reference = {0, 2};
  const std::vector<study::Run> oat = design_runs(s);
  ASSERT_EQ(oat.size(), 4u);  // baseline + 1 + 2
  EXPECT_EQ(oat[0].label(s), "a=1 b=y");
  EXPECT_EQ(oat[1].label(s), "a=2 b=y");
  EXPECT_EQ(oat[2].label(s), "a=1 b=x");
  EXPECT_EQ(oat[3].label(s), "a=1 b=z");
  EXPECT_TRUE(oat[3].reference);
}

TEST(StudyDesign, DesignedExperimentsRunTheirCodedDesignOnTheLevels) {
  StudyFile s;
  s.design = Design::kCentralComposite;
  s.centre_runs = 2;
  s.factors = {{"depth", {}, {"50 mm", "150 mm"}, {}, 50, 150, "mm"},
               {"time.coupling", {}, {"1", "3"}, {}, 1, 3, ""}};
  const std::vector<study::Run> runs = design_runs(s);
  ASSERT_EQ(runs.size(), 4u + 4u + 2u);
  EXPECT_EQ(runs[0].label(s), "depth=50 mm time.coupling=1");
  EXPECT_EQ(runs[3].label(s), "depth=150 mm time.coupling=3");
  EXPECT_EQ(runs[0].role, "design");
  // Rotatable: +-sqrt(2) coded, 100 -+ 70.71 mm.
  EXPECT_EQ(runs[4].label(s), "depth=29.2893 mm time.coupling=2");
  EXPECT_EQ(runs[4].role, "axial");
  EXPECT_EQ(runs[8].label(s), "depth=100 mm time.coupling=2");
  EXPECT_EQ(runs[8].role, "centre");
  EXPECT_TRUE(runs[8].reference);
  EXPECT_FALSE(runs[9].reference);
  // Replicated centre runs differ by the replicate_by key: 1, 2.
  s.replicate_by = "bed.fill.seed";
  const std::vector<study::Run> rep = design_runs(s);
  EXPECT_EQ(rep[8].label(s), "depth=100 mm time.coupling=2 bed.fill.seed=1");
  EXPECT_EQ(rep[9].label(s), "depth=100 mm time.coupling=2 bed.fill.seed=2");
  EXPECT_EQ(rep[0].label(s), "depth=50 mm time.coupling=1");
  EXPECT_EQ(rep[9].overrides(s).back().key, "bed.fill.seed");
  s.replicate_by.clear();
  s.design = Design::kPlackettBurman;
  s.centre_runs = 0;
  const std::vector<study::Run> pb = design_runs(s);
  ASSERT_EQ(pb.size(), 8u);
  EXPECT_TRUE(pb[0].reference) << "without centre runs the first run is the reference";
}

TEST(StudyReport, ParetoFrontAndRelativeError) {
  EXPECT_DOUBLE_EQ(relative_error(110.0, 100.0), 0.1);
  EXPECT_DOUBLE_EQ(relative_error(-90.0, -100.0), 0.1);
  EXPECT_TRUE(std::isnan(relative_error(1.0, 0.0)));
  // (wall, |error|): 0 (10, 0) and 2 (2, 0.05) and 3 (1, 0.2) are the front; 1 (5, 0.1) is
  // beaten by 2; 4 is fastest but failed, 5 (2, 0.05) ties 2 and is on it too.
  std::vector<RunResult> r(6);
  const double wall[6] = {10, 5, 2, 1, 0.5, 2};
  const double err[6] = {0, 0.1, 0.05, -0.2, 0.0, 0.05};
  std::vector<double> e(6);
  for (int i = 0; i < 6; ++i) {
    r[i].exit_code = i == 4 ? 3 : 0;
    r[i].wall_s = wall[i];
    e[i] = err[i];
  }
  const std::vector<bool> f = pareto_front(r, 0, e);
  const bool expect[6] = {true, false, true, true, false, true};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(f[i], expect[i]) << "run " << i;
}

TEST(StudyRunner, SummaryValuesByGreedyPath) {
  TempDir dir;
  const std::string p = dir.write("summary.json", R"({"signals": {"hitch.draft": {"mean": 157.5,
    "steadiness": {"separation": 2.9}}, "hitch": {"mean": 1}}, "run": {"wall_s": 12.5}})");
  EXPECT_EQ(summary_value(p, "signals.hitch.draft.mean"), 157.5);
  EXPECT_EQ(summary_value(p, "signals.hitch.draft.steadiness.separation"), 2.9);
  EXPECT_EQ(summary_value(p, "run.wall_s"), 12.5);
  EXPECT_TRUE(std::isnan(summary_value(p, "run.steps")));
  EXPECT_TRUE(std::isnan(summary_value(p, "signals.hitch.draft")));  // not a number
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `tilth study STUDY --jobs 2 --out DIR/out`, its output into DIR/log.
std::string study_command(const TempDir& dir, const std::string& study) {
  return std::string(TILTH_PROGRAM) + " study " + study + " --jobs 2 --out " +
         (dir.path() / "out").string() + " > " + (dir.path() / "log").string() + " 2>&1";
}

// The whole program: three runs, two at a time; the tightest overlap bound (1 % of the radii,
// less than ten layers of soil press their lowest spheres together) stops its run (exit 3),
// which the study keeps as a result; a second study resumes every run.
TEST(StudyRunner, WholeStudyKeepsUnstableRunsAndResumes) {
  TempDir dir;
  dir.write("scene.yaml", small_bed_scene());
  const std::string study = dir.write("study.yaml", kStudy);
  const std::filesystem::path out = dir.path() / "out";
  const std::string cmd = study_command(dir, study);
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(dir.path() / "log");
  const std::string csv = read(out / "study.csv");
  std::printf("%s", csv.c_str());
  std::istringstream lines(csv);
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("run,reference,bed.max_overlap,exit_code,status,wall_s,max_rss_mb,energy,"
                         "energy_rel_error,energy_pareto,particles,",
                         0),
            0u)
      << header;
  std::vector<std::string> rows;
  while (std::getline(lines, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].rfind("000,yes,0.5,0,complete,", 0), 0u) << rows[0];
  // The reference's error is 0 (column energy_rel_error); the Pareto front may leave it out
  // when a faster run is as accurate.
  std::vector<std::string> ref_fields;
  std::stringstream ref_row(rows[0]);
  for (std::string f; std::getline(ref_row, f, ',');) ref_fields.push_back(f);
  ASSERT_GT(ref_fields.size(), 8u);
  EXPECT_EQ(ref_fields[8], "0") << rows[0];
  EXPECT_EQ(rows[1].rfind("001,no,0.3,0,complete,", 0), 0u) << rows[1];
  EXPECT_EQ(rows[2].rfind("002,no,0.01,3,unstable,", 0), 0u) << rows[2];
  EXPECT_NE(rows[2].find("overlap"), std::string::npos) << "the failure's diagnosis";
  EXPECT_TRUE(std::filesystem::exists(out / "study.md"));
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    EXPECT_GT(std::filesystem::file_size(out / "plot_energy.png"), 1000u);
  }
  // Again: every run is found done, nothing is run, the table is the same.
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(dir.path() / "log");
  const std::string log = read(dir.path() / "log");
  EXPECT_EQ(log.find("started"), std::string::npos) << log;
  EXPECT_NE(log.find("run 002 (bed.max_overlap=0.01): done earlier, exit 3"), std::string::npos)
      << log;
  EXPECT_EQ(read(out / "study.csv"), csv);
  // A run's summary.json changed after its record was written (its checksum differs): not
  // read as results; that run goes again, with a line saying why, and gives the same row.
  { std::ofstream(out / "runs" / "001" / "summary.json", std::ios::app) << " "; }
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(dir.path() / "log");
  const std::string log1 = read(dir.path() / "log");
  EXPECT_NE(log1.find("does not match its record"), std::string::npos) << log1;
  EXPECT_NE(log1.find("run 001 (bed.max_overlap=0.3): started"), std::string::npos) << log1;
  EXPECT_EQ(log1.find("run 000 (bed.max_overlap=0.5): started"), std::string::npos) << log1;
  // A record of another format is not trusted either.
  const std::filesystem::path record = out / "runs" / "000" / "study_run.json";
  std::string text = read(record);
  text.replace(text.find("\"format\": 1"), 11, "\"format\": 9");
  std::ofstream(record) << text;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(dir.path() / "log");
  const std::string log0 = read(dir.path() / "log");
  EXPECT_NE(log0.find("is not a record this build reads"), std::string::npos) << log0;
  EXPECT_NE(log0.find("run 000 (bed.max_overlap=0.5): started"), std::string::npos) << log0;
  // A value added in front renumbers the runs: the finished ones are found by their
  // settings, moved to their new numbers, and only the new value runs.
  std::string more = kStudy;
  more.replace(more.find("[0.5, 0.3, 0.01]"), 16, "[0.4, 0.5, 0.3, 0.01]");
  dir.write("study.yaml", more);
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(dir.path() / "log");
  const std::string log2 = read(dir.path() / "log");
  EXPECT_NE(log2.find("run 000 (bed.max_overlap=0.4): started"), std::string::npos) << log2;
  EXPECT_NE(log2.find("run 001 (bed.max_overlap=0.5): done earlier, exit 0"), std::string::npos)
      << log2;
  EXPECT_NE(log2.find("run 003 (bed.max_overlap=0.01): done earlier, exit 3"), std::string::npos)
      << log2;
  EXPECT_EQ(log2.find("run 002 (bed.max_overlap=0.3): started"), std::string::npos) << log2;
}

// A central composite design on the small bed: its analysis fits the quadratic, finds the
// setting for a target, runs it as a confirmation run and reports it; a second invocation
// runs nothing (the confirmation run too is found done).
TEST(StudyRunner, CentralCompositeIsAnalysedAndConfirmed) {
  TempDir dir;
  dir.write("scene.yaml", small_bed_scene());
  const std::string study = dir.write("ccd.yaml", R"(tilth_study: 1
scene: scene.yaml
design: {type: central_composite, centre: 1}
vary:
  bed.fill.height: [0.1 m, 0.2 m]
  bed.materials.soil.density: [2000 kg/m^3, 2600 kg/m^3]
responses:
  energy: signals.bed.kinetic_energy.mean
analysis: {response: energy, target: 0.02}
threads: 1
)");
  const std::filesystem::path out = dir.path() / "out";
  const std::string cmd = study_command(dir, study);
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(dir.path() / "log");
  const std::string md = read(out / "analysis.md");
  std::printf("%s", md.c_str());
  for (const char* term : {"| A |", "| B |", "| A*B |", "| A^2 |", "| B^2 |"})
    EXPECT_NE(md.find(term), std::string::npos) << term;
  EXPECT_NE(md.find("R^2 = "), std::string::npos);
  EXPECT_NE(md.find("Target energy = 0.02: the model reaches 0.02 at"), std::string::npos) << md;
  // 4 factorial + 4 axial + 1 centre runs, then the confirmation run 009.
  const std::string csv = read(out / "study.csv");
  EXPECT_NE(csv.find("\n009,no,"), std::string::npos) << csv;
  const auto row = md.find("| 009 | bed.fill.height = ");
  ASSERT_NE(row, std::string::npos) << md;
  EXPECT_EQ(md.find("exit", row), std::string::npos) << "the confirmation run completed";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(dir.path() / "log");
  const std::string log = read(dir.path() / "log");
  EXPECT_EQ(log.find("started"), std::string::npos) << log;
  EXPECT_NE(log.find("run 009 ("), std::string::npos) << log;
  EXPECT_EQ(read(out / "analysis.md"), md);
}

}  // namespace
}  // namespace tilth::study

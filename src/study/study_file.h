// study/study_file: a study file (STUDY.yaml) as plain data. A study names a scene, the
// settings to vary (scene keys or parameters, as --set takes them) and their values, a
// design that turns them into runs, the responses to read from each run's summary.json,
// and the run the others are measured against (docs/studies.md).
#pragma once

#include <string>
#include <vector>

#include "core/error.h"

namespace tilth::study {

// One setting the study varies: a --set key and the values it takes, each as written.
// In a designed experiment (Design::coded) the two values are the low and the high level, a
// number with an optional unit ("1e10 N/m^3"); the design's coded -1 .. +1 map onto them
// linearly, and runs beyond +-1 (axial runs, a path) go past them.
struct Factor {
  std::string key;  // e.g. "time.coupling", "depth", "bed.dt"
  SourceLocation where;
  std::vector<std::string> values;
  std::vector<SourceLocation> value_where;
  double low = 0.0, high = 0.0;  // designed experiments: the levels' numbers
  std::string unit;              // and their unit as written ("" for plain numbers)
  // The value at coded level x, as --set takes it ("2.5e+10 N/m^3").
  std::string value_at(double coded) const;
};

// A response: a name for the tables and a path into summary.json.
struct Response {
  std::string name;  // e.g. "draft"
  std::string path;  // e.g. "signals.hitch.draft.mean" (dots inside names are fine)
  SourceLocation where;
};

enum class Design {
  kGrid,        // every combination of the factors' values
  kOneAtATime,  // the baseline, then each factor's other values with the rest at baseline
  // Designed experiments on low / high levels (study/doe), analysed by a response model:
  kFactorial,         // 2^k full factorial (+ centre runs)
  kPlackettBurman,    // screening, main effects
  kCentralComposite,  // response surface (quadratic)
  kBoxBehnken,        // response surface (quadratic)
  kSteepestAscent,    // 2^k first-order design, then runs along its path of steepest ascent
};

// The name a study file gives the design ("central_composite").
const char* design_name(Design d);
bool is_coded(Design d);

struct StudyFile {
  std::string file;   // the study file as given
  std::string name;   // `name:`, else the file's stem
  std::string scene;  // path of the scene, resolved against the study file's folder
  SourceLocation scene_where;
  std::vector<Factor> factors;
  Design design = Design::kGrid;
  SourceLocation design_where;
  // One-at-a-time: the baseline value of each factor (index into its values; default 0).
  std::vector<std::size_t> baseline;
  std::vector<Response> responses;
  // The reference run: the value of every factor (index into its values).
  std::vector<std::size_t> reference;
  SourceLocation reference_where;
  std::vector<std::pair<std::string, std::string>> fixed;  // --set for every run
  // Designed experiments: centre runs, the axial distance (central composite), the path
  // (steepest ascent: steps, each moving the largest-effect factor by `path_step` coded
  // units), and the response analysed with an optional target (the setting that reaches it
  // is run as a confirmation run; steepest ascent heads towards it).
  std::size_t centre_runs = 0;
  // The key that makes centre runs differ (e.g. bed.fill.seed: centre run j gets j + 1), so
  // that they measure pure error; tilth repeats identical runs exactly. Empty: none, and
  // then at most one centre run.
  std::string replicate_by;
  bool face_centred = false;
  std::size_t path_steps = 0;
  double path_step = 1.0;
  std::size_t analysed = 0;  // index into responses
  bool has_target = false;
  double target = 0.0;
  SourceLocation analysis_where;
  bool coded() const { return is_coded(design); }
  int threads = 0;    // per run; 0: the cores shared out between the jobs
  double end = -1.0;  // s, --end for every run; < 0: the scene's time.end
};

// Reads and validates the study file's form (keys, types, empty lists, a reference that is
// one of the values); the scene-level checks (keys that exist, responses the summary has)
// are validate_against_scene(). Throws InputError with file:line:column.
StudyFile load_study(const std::string& path);

}  // namespace tilth::study

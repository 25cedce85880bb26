// Running a study's runs as processes (runner.h).
#include "study/runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "core/byte_io.h"
#include "core/error.h"
#include "couple/bed_source.h"
#include "couple/log_columns.h"
#include "model/model.h"
#include "post/json.h"
#include "scene/spec.h"

namespace fs = std::filesystem;

namespace tilth::study {

namespace {

// summary.json values a response may name besides the signals (api/summary.cpp).
const std::set<std::string> kSummaryValues = {"time.dem_dt_s",
                                              "time.rayleigh_time_s",
                                              "time.stable_dt_s",
                                              "time.mbd_dt_s",
                                              "time.end_s",
                                              "run.steps",
                                              "run.simulated_s",
                                              "run.wall_s",
                                              "run.threads",
                                              "run.max_mesh_sweep",
                                              "machine.mass_kg",
                                              "bed.particles",
                                              "bed.wall_s",
                                              "bed.settle_simulated_s",
                                              "bed.kinetic_energy_J",
                                              "bed.surface_m",
                                              "bed.particle_density_kg_m3",
                                              "bed.bulk_density_kg_m3",
                                              "bed.bulk_density_min_kg_m3",
                                              "bed.bulk_density_max_kg_m3",
                                              "bed.memory_bytes",
                                              "bed.clumps",
                                              "bed.clump_mass_kg"};
const char* const kSignalStats[] = {"mean",     "min", "max",
                                    "max_at_s", "rms", "steadiness.separation"};

// The study-file location of an override's key, for errors the scene reports at "--set".
SourceLocation override_place(const StudyFile& s, const std::string& origin) {
  for (const Factor& f : s.factors)
    if (origin.rfind("--set " + f.key + "=", 0) == 0) return f.where;
  return {s.file, 0, 0};
}

// The summary's metrics (scene metrics:, docs/scene-format.md) a response may name.
std::set<std::string> metric_values(const scene::MetricsSpec& metrics) {
  std::set<std::string> v;
  if (metrics.throwing)
    for (const char* k :
         {"throwing_width_m", "throwing_uniformity", "throwing_thrown_kg",
          "throwing_beyond_bins_kg", "throwing_short_of_origin_kg", "landed_in_stretch_kg",
          "landed_outside_stretch_kg", "landed_pieces", "not_landed_kg", "left_domain_kg"})
      v.insert(std::string("metrics.") + k);
  if (const auto& sb = metrics.seedbed) {
    for (const char* k :
         {"straw_burying_rate", "straw_on_surface_before_kg", "straw_on_surface_after_kg",
          "straw_in_squares_before_kg", "straw_in_squares_after_kg", "surface_flatness_m",
          "surface_flatness_before_m", "tillage_depth_m", "tillage_stability_pct",
          "soil_fine_share", "soil_clods", "soil_clods_mass_kg", "soil_largest_clod_m"})
      v.insert(std::string("metrics.") + k);
    for (const scene::SeedbedLineSpec& b : sb->bands) {
      v.insert("metrics.tillage_depth_bands_m." + b.name);
      v.insert("metrics.tillage_stability_bands_pct." + b.name);
    }
    std::vector<std::string> kinds = {"both"};
    if (!sb->standing.empty() && !sb->lying.empty())
      kinds.insert(kinds.end(), {"standing", "lying"});
    for (const std::string& kind : kinds)
      for (const char* layer : {"upper", "middle", "lower", "below"})
        v.insert("metrics.straw_by_layer_kg." + kind + "." + layer);
    if (!sb->fertiliser.empty())
      for (const char* k :
           {"fertiliser_depth_mean_m", "fertiliser_depth_min_m", "fertiliser_depth_max_m"})
        v.insert(std::string("metrics.") + k);
  }
  if (!metrics.mixing_index) return v;
  v.insert({"metrics.mixing_index", "metrics.mixing_index_cv"});
  for (const scene::MixingSpaceSpec& sp : metrics.mixing_index->spaces) {
    v.insert("metrics.mixing_index_spaces." + sp.name);
    v.insert("metrics.mixing_index_counts." + sp.name + ".wet");
    v.insert("metrics.mixing_index_counts." + sp.name + ".dry");
  }
  return v;
}

std::string response_problem(const std::string& path, const std::vector<std::string>& columns,
                             const std::set<std::string>& metrics) {
  if (kSummaryValues.count(path) || metrics.count(path)) return "";
  if (path.rfind("metrics.", 0) == 0) {
    std::string list;
    for (const std::string& m : metrics) list += (list.empty() ? "" : ", ") + m;
    return metrics.empty() ? "the scene computes no metrics (scene metrics:)"
                           : fmt::format("the scene's metrics are {}", list);
  }
  const std::string sig = "signals.";
  if (path.rfind(sig, 0) == 0) {
    const std::string rest = path.substr(sig.size());
    for (const std::string& c : columns)
      if (rest.size() > c.size() + 1 && rest.compare(0, c.size(), c) == 0 &&
          rest[c.size()] == '.') {
        const std::string stat = rest.substr(c.size() + 1);
        for (const char* k : kSignalStats)
          if (stat == k) return "";
        return fmt::format(
            "'{}' is not a statistic of a signal (mean, min, max, max_at_s, rms, "
            "steadiness.separation)",
            stat);
      }
    std::string list;
    for (std::size_t k = 1; k < columns.size(); ++k) list += (k > 1 ? ", " : "") + columns[k];
    return fmt::format("the scene's log has no such signal; it has {}", list);
  }
  if (path.rfind("params.", 0) == 0 && path.size() > 16 &&
      path.compare(path.size() - 9, 9, ".value_si") == 0)
    return "";
  return "summary.json has no such value (signals.NAME.STAT, run.wall_s, bed.surface_m, "
         "time.dem_dt_s, params.NAME.value_si, metrics.NAME, ... : docs/scene-format.md, "
         "summary.json)";
}

// Descends `n` along `path`, taking at each level the longest key that is a prefix.
YAML::Node find(YAML::Node n, std::string path) {
  while (!path.empty()) {
    if (!n.IsMap()) return YAML::Node();
    std::string best;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string k = it->first.as<std::string>();
      if (path.compare(0, k.size(), k) == 0 && (path.size() == k.size() || path[k.size()] == '.') &&
          k.size() > best.size())
        best = k;
    }
    if (best.empty()) return YAML::Node();
    n = n[best];
    path = path.size() > best.size() ? path.substr(best.size() + 1) : "";
  }
  return n;
}

std::string settings_text(const StudyFile& s, const Run& r) {
  std::string t;
  for (const scene::Override& o : r.overrides(s)) t += o.key + "=" + o.value + "\n";
  return t;
}

// study_run.json's format; a record of another is not trusted (the run goes again).
constexpr int kRecordFormat = 1;

// FNV-1a of a run's summary.json (hex), or "" when there is none: a record holds it so that
// a summary changed or damaged after the run is not read as its results.
std::string summary_checksum(const fs::path& dir) {
  std::ifstream in(dir / "summary.json", std::ios::binary);
  if (!in) return "";
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return fmt::format("{:016x}", fnv1a(text.data(), text.size()));
}

// study_run.json of a run folder: what ran, how it ended, its summary's checksum.
void write_record(const fs::path& dir, const StudyFile& s, const Run& r, const RunResult& res) {
  post::Json j = post::Json::object();
  j["format"] = kRecordFormat;
  j["summary_fnv1a"] = summary_checksum(dir);
  j["settings"] = settings_text(s, r);
  j["exit_code"] = res.exit_code;
  j["wall_s"] = res.wall_s;
  j["max_rss_mb"] = res.max_rss_mb;
  post::write_atomically((dir / "study_run.json").string(), j.dump());
}

// A finished run of an earlier session with the same settings, or nothing.
bool read_record(const fs::path& dir, const StudyFile& s, const Run& r, RunResult& res) {
  const fs::path p = dir / "study_run.json";
  if (!fs::exists(p)) return false;
  try {
    const YAML::Node j = YAML::LoadFile(p.string());
    if (!j["format"] || j["format"].as<int>() != kRecordFormat) {
      std::cerr << fmt::format("study: {} is not a record this build reads: the run goes again\n",
                               p.string());
      return false;
    }
    if (j["settings"].as<std::string>() != settings_text(s, r)) return false;
    if (j["summary_fnv1a"].as<std::string>() != summary_checksum(dir)) {
      std::cerr << fmt::format(
          "study: {} does not match its record (changed or damaged since "
          "the run): the run goes again\n",
          (dir / "summary.json").string());
      return false;
    }
    res.exit_code = j["exit_code"].as<int>();
    res.wall_s = j["wall_s"].as<double>();
    res.max_rss_mb = j["max_rss_mb"].as<double>();
  } catch (const YAML::Exception&) {
    return false;  // half-written or foreign: run again
  }
  return true;
}

void collect(const StudyFile& s, const fs::path& dir, RunResult& res) {
  res.done = true;
  const std::string summary = (dir / "summary.json").string();
  // A run that did not complete has no results: its summary's statistics are of a partial
  // window.
  for (const Response& r : s.responses)
    res.responses.push_back(res.exit_code == 0 ? summary_value(summary, r.path)
                                               : std::numeric_limits<double>::quiet_NaN());
  if (res.exit_code != 0 && fs::exists(summary)) {
    try {
      const YAML::Node j = YAML::LoadFile(summary);
      if (j["message"]) res.message = j["message"].as<std::string>();
    } catch (const YAML::Exception&) {
    }
  }
  if (res.exit_code != 0 && res.message.empty()) {
    // No summary (bad input is found before it is written): the log's last line.
    std::ifstream log(dir / "run.log");
    std::string line;
    while (std::getline(log, line))
      if (!line.empty()) res.message = line;
  }
}

// Runs `args` (args[0] the program) with stdout and stderr into `log`; returns the child.
pid_t spawn(std::vector<std::string> args, const std::string& log) {
  const pid_t pid = fork();
  if (pid < 0)
    throw std::runtime_error(fmt::format("study: fork failed: {}", std::strerror(errno)));
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    std::fprintf(stderr, "study: cannot run %s: %s\n", argv[0], std::strerror(errno));
    _exit(127);
  }
  return pid;
}

model::Model compile_run(const StudyFile& s, const Run& r) {
  const scene::Document doc = scene::Document::load(s.scene, r.overrides(s));
  return model::compile(scene::parse_scene(doc));
}

// A study file that gained or lost values numbers its runs anew: a finished run whose record
// names the settings of a run of this design is moved into that run's folder, wherever it
// was, so it is not run again. Folders that match no run are left under runs/unused/.
void gather_finished(const StudyFile& s, const std::vector<Run>& runs, const std::string& out) {
  const fs::path root = fs::path(out) / "runs";
  if (!fs::exists(root)) return;
  std::map<std::string, std::string> wanted;  // settings -> run name
  for (const Run& r : runs) wanted[settings_text(s, r)] = r.name;
  // Folders set aside earlier (runs/unused/) are looked at too: a designed experiment's
  // follow-up runs are not runs of its design until its analysis asks for them again.
  const fs::path unused = root / "unused";
  struct Move {
    fs::path from, to;
  };
  std::vector<Move> moves;
  for (const fs::path& dir : {root, unused}) {
    if (!fs::exists(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (!e.is_directory() || name == "unused" || name == ".moving") continue;
      const fs::path rec = e.path() / "study_run.json";
      std::string settings;
      try {
        if (fs::exists(rec)) settings = YAML::LoadFile(rec.string())["settings"].as<std::string>();
      } catch (const YAML::Exception&) {
      }
      const auto it = wanted.find(settings);
      const bool set_aside = dir == unused;
      if (it != wanted.end()) {
        if (set_aside || it->second != name) moves.push_back({e.path(), root / it->second});
      } else if (!set_aside) {
        // Into unused/ under a name no other folder there has.
        fs::path to = unused / name;
        for (int n = 1; fs::exists(to); ++n) to = unused / fmt::format("{}.{}", name, n);
        moves.push_back({e.path(), to});
      }
    }
  }
  if (moves.empty()) return;
  // Two steps (aside, then into place), so that folders swapping names do not collide.
  const fs::path aside = root / ".moving";
  fs::create_directories(aside);
  for (std::size_t k = 0; k < moves.size(); ++k) {
    const fs::path tmp = aside / std::to_string(k);
    fs::rename(moves[k].from, tmp);
    moves[k].from = tmp;
  }
  for (const Move& m : moves) {
    fs::create_directories(m.to.parent_path());
    fs::remove_all(m.to);  // a run folder without a record (a run that was stopped)
    fs::rename(m.from, m.to);
  }
  fs::remove_all(aside);
}

volatile sig_atomic_t g_stop = 0;
extern "C" void on_stop(int) { g_stop = 1; }

}  // namespace

void validate_against_scene(const StudyFile& s, const std::vector<Run>& runs) {
  std::vector<std::string> columns;
  std::set<std::string> metrics;
  for (const Run& r : runs) {
    try {
      model::Model m = compile_run(s, r);
      couple::check_signal_names(m);
      if (r.index == 0) {
        columns = couple::log_columns(m);
        metrics = metric_values(m.scene.metrics);
      }
    } catch (const InputError& e) {
      throw InputError(override_place(s, e.where().file),
                       fmt::format("run {} ({}): {}", r.name, r.label(s), e.what()));
    }
  }
  for (const Response& resp : s.responses)
    if (const std::string why = response_problem(resp.path, columns, metrics); !why.empty())
      throw InputError(resp.where,
                       fmt::format("responses.{}: '{}': {}", resp.name, resp.path, why));
}

void plan_beds(const StudyFile& s, std::vector<Run>& runs, const std::string& out) {
  const model::Model base = model::compile(scene::load_scene(s.scene, {}));
  if (!base.bed || base.bed->spec.file.empty()) return;  // no bed file: each run makes its own
  std::vector<std::string> recipes;  // distinct recipes other than the scene's own
  for (Run& r : runs) {
    r.bed_file.clear();
    const model::Model m = compile_run(s, r);
    if (!m.bed || m.bed->recipe == base.bed->recipe) continue;
    auto it = std::find(recipes.begin(), recipes.end(), m.bed->recipe);
    const auto k = static_cast<std::size_t>(it - recipes.begin());
    if (it == recipes.end()) recipes.push_back(m.bed->recipe);
    r.bed_file = fs::absolute(fs::path(out) / "beds" / fmt::format("bed_{:02d}.tbed", k)).string();
  }
}

int prepare_beds(const StudyFile& s, const std::vector<Run>& runs, const RunnerOptions& o) {
  std::set<std::string> done;
  int prepared = 0;
  for (const Run& r : runs) {
    const model::Model m = compile_run(s, r);
    if (!m.bed || m.bed->spec.file.empty() || done.count(m.bed->spec.file)) continue;
    done.insert(m.bed->spec.file);
    if (couple::saved_bed_usable(*m.bed)) continue;
    fs::create_directories(fs::path(o.out) / "beds");
    const std::string log =
        (fs::path(o.out) / "beds" / fmt::format("prepare_{}.log", r.name)).string();
    std::vector<std::string> args = {o.tilth, "prepare", s.scene, "--threads",
                                     std::to_string(o.jobs * o.threads)};
    for (const scene::Override& ov : r.overrides(s))
      args.insert(args.end(), {"--set", ov.key + "=" + ov.value});
    if (o.say)
      o.say(fmt::format("bed for run {} ({}): preparing {}", r.name, r.label(s), m.bed->spec.file));
    const pid_t pid = spawn(args, log);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    ++prepared;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (o.say)
      o.say(
          fmt::format("bed for run {}: {}", r.name,
                      ok ? std::string("prepared")
                         : fmt::format("preparation failed (see {}); its runs will say why", log)));
  }
  return prepared;
}

double summary_value(const std::string& summary_file, const std::string& path) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!fs::exists(summary_file)) return nan;
  try {
    const YAML::Node n = find(YAML::LoadFile(summary_file), path);
    if (!n || !n.IsScalar()) return nan;
    return n.as<double>();
  } catch (const YAML::Exception&) {
    return nan;
  }
}

std::vector<RunResult> run_study(const StudyFile& s, const std::vector<Run>& runs,
                                 const RunnerOptions& o) {
  g_stop = 0;
  std::vector<RunResult> results(runs.size());
  std::vector<std::size_t> todo;
  gather_finished(s, runs, o.out);
  for (const Run& r : runs) {
    const fs::path dir = fs::path(o.out) / "runs" / r.name;
    RunResult& res = results[r.index];
    if (read_record(dir, s, r, res)) {
      res.resumed = true;
      collect(s, dir, res);
      if (o.say)
        o.say(fmt::format("run {} ({}): done earlier, exit {}", r.name, r.label(s), res.exit_code));
    } else {
      todo.push_back(r.index);
    }
  }
  // A study stopped by a signal stops its runs too (they would be run again on resume).
  struct sigaction sa {};
  sa.sa_handler = on_stop;
  struct sigaction old_int {
  }, old_term{};
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);
  struct Running {
    std::size_t run;
    std::chrono::steady_clock::time_point start;
  };
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  while ((next < todo.size() || !running.empty())) {
    while (!g_stop && next < todo.size() && static_cast<int>(running.size()) < o.jobs) {
      const Run& r = runs[todo[next++]];
      const fs::path dir = fs::path(o.out) / "runs" / r.name;
      fs::remove_all(dir);
      fs::create_directories(dir);
      std::vector<std::string> args = {
          o.tilth, "run", s.scene, "--out", dir.string(), "--threads", std::to_string(o.threads)};
      if (s.end > 0.0) args.insert(args.end(), {"--end", fmt::format("{:.17g}", s.end)});
      for (const scene::Override& ov : r.overrides(s))
        args.insert(args.end(), {"--set", ov.key + "=" + ov.value});
      const std::string log = (dir / "run.log").string();
      const pid_t pid = spawn(args, log);
      running[pid] = {r.index, std::chrono::steady_clock::now()};
      if (o.say) o.say(fmt::format("run {} ({}): started", r.name, r.label(s)));
    }
    if (running.empty()) break;
    int status = 0;
    rusage ru{};
    const pid_t pid = wait4(-1, &status, 0, &ru);
    if (pid < 0) {
      if (errno == EINTR) {
        if (g_stop)
          for (const auto& [p, _] : running) kill(p, SIGTERM);
        continue;
      }
      throw std::runtime_error(fmt::format("study: wait failed: {}", std::strerror(errno)));
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const Run& r = runs[it->second.run];
    RunResult& res = results[r.index];
    res.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.start).count();
    res.max_rss_mb = static_cast<double>(ru.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB
    res.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    running.erase(it);
    const fs::path dir = fs::path(o.out) / "runs" / r.name;
    // Not results, so no record and the run goes again on resume: a run stopped by the
    // study's own stop, and a program that could not be started (the child's exit 127).
    const bool not_started = WIFEXITED(status) && WEXITSTATUS(status) == 127;
    if (!(g_stop && !WIFEXITED(status)) && !not_started) write_record(dir, s, r, res);
    if (not_started)
      throw std::runtime_error(
          fmt::format("study: could not start {} for run {} (see {}); "
                      "the runs done so far are kept",
                      o.tilth, r.name, (dir / "run.log").string()));
    collect(s, dir, res);
    if (o.say)
      o.say(fmt::format("run {} ({}): exit {} in {:.1f} s, {:.0f} MB", r.name, r.label(s),
                        res.exit_code, res.wall_s, res.max_rss_mb));
  }
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  if (g_stop) throw std::runtime_error("study: stopped by a signal; run it again to resume");
  return results;
}

}  // namespace tilth::study

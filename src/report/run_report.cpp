#include "report/run_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "core/error.h"
#include "core/units.h"
#include "post/json.h"
#include "report/csv.h"
#include "report/page.h"
#include "report/series.h"

namespace fs = std::filesystem;

namespace tilth::report {

namespace {

constexpr std::size_t kThinBuckets = 1500;  // per time chart: at most 3000 points
constexpr std::size_t kAngleBins = 72;      // 5 degrees

// The node at `keys` below `n`, or an undefined node when any is missing (yaml-cpp throws
// on a subscript of a missing node).
YAML::Node at(const YAML::Node& n, std::initializer_list<std::string> keys) {
  YAML::Node cur;
  cur.reset(n);
  for (const std::string& k : keys) {
    const YAML::Node& c = cur;  // a const look-up adds no key
    if (!c.IsMap() || !c[k]) return YAML::Node(YAML::NodeType::Undefined);
    // reset, not =: assigning a YAML::Node writes into the node it refers to.
    cur.reset(c[k]);
  }
  return cur;
}

YAML::Node load_json(const fs::path& path) {
  try {
    return YAML::LoadFile(path.string());  // JSON is YAML (1.2)
  } catch (const YAML::Exception& e) {
    throw InputError({path.string(), e.mark.line + 1, e.mark.column + 1},
                     fmt::format("cannot read it: {}", e.msg));
  }
}

std::string text(const YAML::Node& n, const std::string& fallback = "") {
  if (!n || !n.IsScalar()) return fallback;
  return n.as<std::string>();
}

double number(const YAML::Node& n, double fallback = std::nan("")) {
  if (!n || !n.IsScalar()) return fallback;
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    return fallback;
  }
}

// A setting as written ("0.1 s"), in SI; NaN when absent or not a plain quantity.
double quantity(const YAML::Node& n) {
  if (!n || !n.IsScalar()) return std::nan("");
  try {
    return parse_quantity(n.as<std::string>()).value;
  } catch (const UnitParseError&) {
    return std::nan("");
  }
}

std::string num(double v, int digits = 6) {
  return std::isfinite(v) ? fmt::format("{:.{}g}", v, digits) : "-";
}

// The unit of a log.csv column (docs/scene-format.md, DIR/log.csv).
std::string column_unit(const std::string& c) {
  auto ends = [&](const char* s) {
    const std::string e(s);
    return c.size() >= e.size() && c.compare(c.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".torque")) return "N m";
  if (ends(".force") || ends(".draft") || ends(".vertical") || ends(".soil_fx") ||
      ends(".soil_fy") || ends(".soil_fz"))
    return "N";
  if (ends(".angle")) return "rad (m if prismatic)";
  if (ends(".speed") && c.rfind("hitch.", 0) == 0) return "m/s";
  if (ends(".speed")) return "rad/s (m/s if prismatic)";
  if (ends(".gap") || ends(".position") || ends(".height") || ends(".sinkage")) return "m";
  if (ends("kinetic_energy")) return "J";
  if (ends("_mass")) return "kg";
  return "1";
}

bool is_effort(const std::string& c) { return column_unit(c) == "N m" || column_unit(c) == "N"; }

std::string run_table(const YAML::Node& s) {
  std::vector<std::vector<std::string>> rows = {
      {"scene", text(at(s, {"scene"}))},
      {"status",
       text(at(s, {"status"})) + (at(s, {"message"}) ? ": " + text(at(s, {"message"})) : "")},
      {"tilth version", text(at(s, {"tilth_version"}))},
      {"simulated", num(number(at(s, {"run", "simulated_s"}))) + " s"},
      {"steps", text(at(s, {"run", "steps"}), "-")},
      {"wall time", num(number(at(s, {"run", "wall_s"})), 4) + " s (stepping loop)"},
      {"threads", text(at(s, {"run", "threads"}), "-")}};
  if (at(s, {"time", "dem_dt_s"}))
    rows.push_back(
        {"DEM time step", num(number(at(s, {"time", "dem_dt_s"}))) + " s (Rayleigh time " +
                              num(number(at(s, {"time", "rayleigh_time_s"})), 4) + " s)"});
  if (at(s, {"time", "mbd_dt_s"}))
    rows.push_back({"Bullet time step", num(number(at(s, {"time", "mbd_dt_s"}))) + " s"});
  if (at(s, {"bed", "particles"})) rows.push_back({"particles", text(at(s, {"bed", "particles"}))});
  return table({"", ""}, rows);
}

std::string params_table(const YAML::Node& s) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& p : at(s, {"params"}))
    rows.push_back({p.first.as<std::string>(), text(at(p.second, {"text"})),
                    text(at(p.second, {"overridden"})) == "true" ? "set on the command line" : ""});
  return rows.empty() ? "<p>The scene has no parameters.</p>\n"
                      : table({"parameter", "value", ""}, rows);
}

std::string metrics_table(const YAML::Node& s) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& m : at(s, {"metrics"})) {
    const YAML::Node& v = m.second;
    rows.push_back({m.first.as<std::string>(), v.IsScalar() ? text(v) : YAML::Dump(v)});
  }
  return table({"metric", "value"}, rows);
}

std::string warnings_html(const YAML::Node& s) {
  if (!at(s, {"warnings"}) || at(s, {"warnings"}).size() == 0) return "<p>None.</p>\n";
  std::string h = "<ul>";
  for (const auto& w : at(s, {"warnings"})) h += "<li class=\"warn\">" + escape(text(w)) + "</li>";
  return h + "</ul>\n";
}

std::string wall_table(const YAML::Node& s) {
  const YAML::Node parts = at(s, {"run", "wall_by_part_s"});
  if (!parts) return "<p>Not recorded (a run by an older tilth).</p>\n";
  const double total = number(at(s, {"run", "wall_s"}), 0.0);
  std::vector<std::vector<std::string>> rows;
  for (const auto& p : parts) {
    const double v = number(p.second, 0.0);
    const double pc = total > 0.0 ? 100.0 * v / total : 0.0;
    rows.push_back({escape(p.first.as<std::string>()), fmt::format("{:.3f} s", v),
                    fmt::format("{:.1f} %", pc),
                    fmt::format("<span class=\"bar\" style=\"width:{:.0f}px\"></span>", 3.0 * pc)});
  }
  std::string h = table({"part", "wall time", "share", ""}, rows, true);
  if (at(s, {"bed", "wall_s"}))
    h += fmt::format("<p>Before the loop: the bed was {} in {:.3g} s.</p>\n",
                     text(at(s, {"bed", "source"})) == "loaded" ? "loaded" : "prepared",
                     number(at(s, {"bed", "wall_s"})));
  return h;
}

// One chart per logged signal, and the table of their statistics over the window.
std::string signals_html(Page& page, const YAML::Node& s, const CsvTable& log,
                         const std::vector<std::vector<double>>& cols) {
  const double from = number(at(s, {"signals_from_s"}), 0.0);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t c = 1; c < log.header.size(); ++c) {
    const YAML::Node st = at(s, {"signals", log.header[c]});
    rows.push_back({log.header[c], column_unit(log.header[c]), num(number(at(st, {"mean"}))),
                    num(number(at(st, {"min"}))), num(number(at(st, {"max"}))),
                    num(number(at(st, {"rms"}))), text(at(st, {"steadiness", "steady"}), "-")});
  }
  std::string h = fmt::format(
      "<p>{} rows, t = {} .. {} s. Statistics over t &ge; {} s (the dashed line in the plots); "
      "long series are thinned to each interval's lowest and highest values, so peaks stay.</p>\n",
      log.rows.size(), num(cols[0].empty() ? 0.0 : cols[0].front()),
      num(cols[0].empty() ? 0.0 : cols[0].back()), num(from));
  h += table({"signal", "unit", "mean", "min", "max", "rms", "steady"}, rows);
  for (std::size_t c = 1; c < log.header.size(); ++c) {
    XY xy = min_max_thin(cols[0], cols[c], kThinBuckets);
    Chart ch(log.header[c], "t [s]", column_unit(log.header[c]));
    ch.x = std::move(xy.x);
    ch.series.push_back({log.header[c], std::move(xy.y)});
    ch.x_mark = from;
    h += page.chart(std::move(ch));
  }
  return h;
}

// The efforts against the angle of each driven joint that turns (a crank, a rotor).
std::string crank_html(Page& page, const YAML::Node& s, const CsvTable& log,
                       const std::vector<std::vector<double>>& cols) {
  const double from = number(at(s, {"signals_from_s"}), 0.0);
  std::string h;
  for (const auto& d : at(s, {"settings", "machine", "drives"})) {
    const std::string joint = text(at(d.second, {"joint"}));
    const auto a = log.column(joint + ".angle");
    if (!a) continue;
    for (std::size_t c = 1; c < log.header.size(); ++c) {
      if (!is_effort(log.header[c])) continue;
      const CrankCycle cyc = fold_by_angle(cols[0], cols[*a], cols[c], from, kAngleBins);
      if (cyc.turns < 1.0) continue;  // not a joint that turns, or under a turn in the window
      Chart ch(fmt::format("{} against {} angle ({:.1f} turns from t = {} s)", log.header[c], joint,
                           cyc.turns, num(from)),
               fmt::format("{} angle [deg]", joint), column_unit(log.header[c]));
      ch.x = cyc.angle_deg;
      ch.series = {
          {"mean", cyc.mean}, {"min", cyc.min, false, true}, {"max", cyc.max, false, true}};
      h += page.chart(std::move(ch));
    }
  }
  return h;
}

std::string frames_html(Page& page, const fs::path& dir, const YAML::Node& s) {
  std::vector<std::string> files;
  if (fs::is_directory(dir / "frames"))
    for (const auto& e : fs::directory_iterator(dir / "frames"))
      if (e.path().extension() == ".png") files.push_back("frames/" + e.path().filename().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) return "";
  // Frame k is at k * output.frames.every (couple/simulation.cpp).
  double every = quantity(at(s, {"settings", "output", "frames", "every"}));
  if (!std::isfinite(every))  // an expression of parameters: spread over the run
    every = number(at(s, {"run", "simulated_s"}), 0.0) /
            std::max(1.0, static_cast<double>(files.size()) - 1.0);
  std::vector<double> times;
  for (const std::string& f : files) {
    const std::string stem = fs::path(f).stem().string();
    times.push_back(every * std::strtod(stem.c_str(), nullptr));
  }
  return page.frames(files, times);
}

std::string bed_html(Page& page, const YAML::Node& s) {
  const YAML::Node b = at(s, {"bed"});
  std::vector<std::vector<std::string>> rows = {
      {"source", text(at(b, {"source"}))},
      {"particles", text(at(b, {"particles"}))},
      {"settled", text(at(b, {"settled"}))},
      {"settling simulated", num(number(at(b, {"settle_simulated_s"}))) + " s"},
      {"surface", num(number(at(b, {"surface_m"}))) + " m"},
      {"particle density", num(number(at(b, {"particle_density_kg_m3"}))) + " kg/m^3"},
      {"bulk density (mean of cubes)", num(number(at(b, {"bulk_density_kg_m3"}))) + " kg/m^3"},
      {"bulk density min .. max", num(number(at(b, {"bulk_density_min_kg_m3"}))) + " .. " +
                                      num(number(at(b, {"bulk_density_max_kg_m3"}))) + " kg/m^3"},
      {"file", text(at(s, {"settings", "bed", "file"}), "(none)")}};
  if (at(b, {"clumps"})) rows.push_back({"clumps", text(at(b, {"clumps"}))});
  std::string h = table({"", ""}, rows);
  if (at(b, {"source"}) && text(at(b, {"source"})) == "loaded")
    h += "<p>The bed was loaded from its file (made earlier by <code>tilth prepare</code> or a "
         "run): the settling curve is in that run's report; the densities were measured again "
         "on loading.</p>\n";
  const YAML::Node curve = at(b, {"settle_curve"});
  if (curve && at(curve, {"t_s"}).size() > 0) {
    std::vector<double> t, ke;
    for (const auto& v : at(curve, {"t_s"})) t.push_back(v.as<double>());
    for (const auto& v : at(curve, {"kinetic_energy_per_particle_J"})) ke.push_back(v.as<double>());
    Chart ch("Settling: kinetic energy per particle", "simulated time [s]", "J");
    ch.x = t;
    ch.series.push_back({"kinetic energy", ke});
    ch.log_y = true;
    h += page.chart(std::move(ch));
  }
  const YAML::Node cubes = at(b, {"bulk_density_cubes_kg_m3"});
  if (cubes && cubes.size() > 0) {
    std::vector<double> k, v, target;
    const double want = quantity(at(s, {"settings", "bed", "fill", "bulk_density"}));
    for (std::size_t i = 0; i < cubes.size(); ++i) {
      k.push_back(static_cast<double>(i));
      v.push_back(cubes[i].as<double>());
      target.push_back(want);
    }
    Chart ch("Bulk density in each measuring cube (x fastest, then y, then z)", "cube", "kg/m^3");
    ch.x = k;
    ch.series.push_back({"bulk density", v, true});
    if (std::isfinite(want))
      ch.series.push_back({"target (bed.fill.bulk_density)", target, false, true});
    h += page.chart(std::move(ch));
  }
  return h;
}

}  // namespace

std::string write_run_report(const std::string& folder) {
  const fs::path dir(folder);
  if (!fs::exists(dir / "summary.json"))
    throw InputError({folder, 0, 0}, "no summary.json here: not the output folder of a tilth run");
  const YAML::Node s = load_json(dir / "summary.json");
  Page page(text(at(s, {"name"}), "tilth run"));
  page.section("Run", run_table(s));
  page.section("Parameters", params_table(s));
  if (at(s, {"metrics"})) page.section("Metrics", metrics_table(s));
  page.section("Warnings", warnings_html(s));
  page.section("Where the wall time went", wall_table(s));
  if (fs::exists(dir / "log.csv")) {
    const std::string log_path = (dir / "log.csv").string();
    const CsvTable log = read_csv(log_path);
    const auto cols = numeric_columns(log, log_path);
    page.section("Signals", signals_html(page, s, log, cols));
    if (std::string crank = crank_html(page, s, log, cols); !crank.empty())
      page.section("Against the crank angle", crank);
  }
  if (std::string frames = frames_html(page, dir, s); !frames.empty())
    page.section("Frames", frames);
  if (at(s, {"bed"})) page.section("Bed preparation", bed_html(page, s));
  page.section(
      "Scene settings",
      "<details><summary>the whole scene after --set (summary.json settings)</summary><pre>" +
          escape(YAML::Dump(at(s, {"settings"}))) + "</pre></details>\n");
  const std::string out = (dir / "report.html").string();
  post::write_atomically(out, page.html());
  return out;
}

std::string write_report(const std::string& folder) {
  return fs::exists(fs::path(folder) / "study.csv") ? write_study_report(folder)
                                                    : write_run_report(folder);
}

}  // namespace tilth::report

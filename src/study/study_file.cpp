// Reading a study file (study_file.h): the YAML tree through scene::Document, so every
// error points at file:line:column.
#include "study/study_file.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "core/units.h"
#include "scene/document.h"

namespace tilth::study {

namespace {

constexpr int kFormatVersion = 1;

// A scalar as written ("1", "2.5e-4 s"); a list or mapping is an error at its place.
std::string scalar(const scene::Document& doc, const YAML::Node& n, const std::string& path,
                   const char* what) {
  if (!n.IsScalar())
    throw InputError(doc.where(n, path), fmt::format("{}: expected {}", path, what));
  return n.as<std::string>();
}

// Index of `value` among the factor's values, or an error at `at`.
std::size_t value_index(const Factor& f, const std::string& value, const SourceLocation& at,
                        const std::string& path) {
  for (std::size_t k = 0; k < f.values.size(); ++k)
    if (f.values[k] == value) return k;
  std::string list;
  for (const std::string& v : f.values) list += (list.empty() ? "" : ", ") + v;
  throw InputError(
      at, fmt::format("{}: '{}' is not one of the values of {} ({})", path, value, f.key, list));
}

// A mapping factor -> value (reference, baseline): every key must be a factor, and with
// `all`, every factor must be given.
std::vector<std::size_t> pick(const scene::Document& doc, const YAML::Node& n,
                              const std::string& path, const std::vector<Factor>& factors,
                              bool all) {
  if (!n.IsMap())
    throw InputError(doc.where(n, path),
                     fmt::format("{}: expected a mapping of varied keys to one of their values, "
                                 "e.g. {{{}: {}}}",
                                 path, factors[0].key, factors[0].values[0]));
  std::vector<std::size_t> idx(factors.size(), 0);
  std::vector<bool> given(factors.size(), false);
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string key = doc.key_name(it->first, path);
    const std::string sub = path + "." + key;
    std::size_t f = 0;
    while (f < factors.size() && factors[f].key != key) ++f;
    if (f == factors.size())
      throw InputError(doc.where(it->first, sub),
                       fmt::format("{}: '{}' is not a key the study varies", path, key));
    idx[f] = value_index(factors[f], scalar(doc, it->second, sub, "a value"),
                         doc.where(it->second, sub), sub);
    given[f] = true;
  }
  if (all)
    for (std::size_t f = 0; f < factors.size(); ++f)
      if (!given[f])
        throw InputError(doc.where(n, path),
                         fmt::format("{}: no value for '{}' (the reference names one value of "
                                     "every varied key)",
                                     path, factors[f].key));
  return idx;
}

// A whole scalar read as a finite number ("2.75", "1e-3"); nothing when it is not one.
std::optional<double> plain_number(const std::string& t) {
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end == t.c_str() || *end != 0 || !std::isfinite(v)) return std::nullopt;
  return v;
}

// A level of a designed experiment: a number and an optional unit, "1e10 N/m^3" -> (1e10,
// "N/m^3"); the unit is checked by the scene when the runs are validated.
std::pair<double, std::string> level(const std::string& v, const SourceLocation& at,
                                     const std::string& path) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || !std::isfinite(x))
    throw InputError(at, fmt::format("{}: a designed experiment's levels are numbers with an "
                                     "optional unit, e.g. 1e10 N/m^3 (got '{}')",
                                     path, v));
  std::string unit(end);
  unit.erase(0, unit.find_first_not_of(' '));
  unit.erase(unit.find_last_not_of(' ') + 1);
  return {x, unit};
}

struct DesignName {
  const char* name;
  Design design;
};
constexpr DesignName kDesigns[] = {
    {"grid", Design::kGrid},
    {"one_at_a_time", Design::kOneAtATime},
    {"factorial", Design::kFactorial},
    {"plackett_burman", Design::kPlackettBurman},
    {"central_composite", Design::kCentralComposite},
    {"box_behnken", Design::kBoxBehnken},
    {"steepest_ascent", Design::kSteepestAscent},
};

std::string design_list() {
  std::string l;
  for (const DesignName& d : kDesigns) l += (l.empty() ? "" : ", ") + std::string(d.name);
  return l;
}

// A whole number in [lo, hi] at `path`.
std::size_t count(const scene::Document& doc, const YAML::Node& n, const std::string& path,
                  std::size_t lo, std::size_t hi) {
  const std::string t = scalar(doc, n, path, "a whole number");
  char* end = nullptr;
  const long v = std::strtol(t.c_str(), &end, 10);
  if (end == t.c_str() || *end != 0 || v < static_cast<long>(lo) || v > static_cast<long>(hi))
    throw InputError(
        doc.where(n, path),
        fmt::format("{}: expected a whole number from {} to {} (got '{}')", path, lo, hi, t));
  return static_cast<std::size_t>(v);
}

// design: NAME, or {type: NAME, centre: N, axial: rotatable | face_centred, steps: N, step: X}.
void read_design(const scene::Document& doc, const YAML::Node& n, StudyFile& s) {
  s.design_where = doc.where(n, "design");
  const YAML::Node type = n.IsMap() ? n["type"] : n;
  if (n.IsMap() && !type)
    throw InputError(s.design_where, fmt::format("design: needs a type ({})", design_list()));
  const std::string d = scalar(doc, type, n.IsMap() ? "design.type" : "design", "a design name");
  bool found = false;
  for (const DesignName& dn : kDesigns)
    if (d == dn.name) s.design = dn.design, found = true;
  if (!found)
    throw InputError(doc.where(type, "design"),
                     fmt::format("design: '{}' is not a design tilth runs ({})", d, design_list()));
  if (!n.IsMap()) return;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string key = doc.key_name(it->first, "design");
    const std::string sub = "design." + key;
    const bool centre_ok = s.coded();
    if (key == "type") continue;
    if (key == "centre" && centre_ok) {
      s.centre_runs = count(doc, it->second, sub, 0, 20);
    } else if (key == "replicate_by" && centre_ok) {
      s.replicate_by = scalar(doc, it->second, sub, "a scene key, e.g. bed.fill.seed");
    } else if (key == "axial" && s.design == Design::kCentralComposite) {
      const std::string a = scalar(doc, it->second, sub, "rotatable or face_centred");
      if (a != "rotatable" && a != "face_centred")
        throw InputError(doc.where(it->second, sub),
                         fmt::format("{}: '{}': rotatable or face_centred", sub, a));
      s.face_centred = a == "face_centred";
    } else if (key == "steps" && s.design == Design::kSteepestAscent) {
      s.path_steps = count(doc, it->second, sub, 1, 50);
    } else if (key == "step" && s.design == Design::kSteepestAscent) {
      const std::string t = scalar(doc, it->second, sub, "a number of coded units");
      const std::optional<double> v = plain_number(t);
      if (!v || !(*v > 0.0))
        throw InputError(
            doc.where(it->second, sub),
            fmt::format("{}: expected a step above 0 in coded units (got '{}')", sub, t));
      s.path_step = *v;
    } else {
      throw InputError(doc.where(it->first, sub),
                       fmt::format("design: '{}' is not a setting of a {} design (centre, "
                                   "replicate_by: designed experiments; axial: "
                                   "central_composite; steps, step: steepest_ascent)",
                                   key, d));
    }
  }
  // Identical runs give identical results: more than one centre run measures nothing unless
  // something that is not a factor makes them differ.
  if (s.centre_runs > 1 && s.replicate_by.empty())
    throw InputError(doc.where(n["centre"], "design.centre"),
                     fmt::format("design.centre: {} centre runs with the same settings would give "
                                 "the same result {} times (tilth repeats a run exactly); name "
                                 "design.replicate_by (e.g. bed.fill.seed) to make them differ "
                                 "and measure pure error, or use centre: 1",
                                 s.centre_runs, s.centre_runs));
  if (!s.replicate_by.empty() && s.centre_runs < 2)
    throw InputError(doc.where(n["replicate_by"], "design.replicate_by"),
                     "design.replicate_by: needs centre: 2 or more (the runs it makes differ)");
}

}  // namespace

const char* design_name(Design d) {
  for (const DesignName& dn : kDesigns)
    if (dn.design == d) return dn.name;
  return "?";
}

bool is_coded(Design d) { return d != Design::kGrid && d != Design::kOneAtATime; }

std::string Factor::value_at(double coded) const {
  const double v = 0.5 * (low + high) + coded * 0.5 * (high - low);
  return unit.empty() ? fmt::format("{:.6g}", v) : fmt::format("{:.6g} {}", v, unit);
}

StudyFile load_study(const std::string& path) {
  const scene::Document doc = scene::Document::load(path, {});
  const YAML::Node& root = doc.root();
  StudyFile s;
  s.file = path;
  s.name = std::filesystem::path(path).stem().string();
  std::set<std::string> known = {"tilth_study", "name",     "scene",     "design",
                                 "vary",        "baseline", "reference", "responses",
                                 "set",         "threads",  "end",       "analysis"};
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = doc.key_name(it->first, "");
    if (!known.count(key))
      throw InputError(doc.where(it->first, key),
                       fmt::format("unknown key '{}' in a study file (known: tilth_study, name, "
                                   "scene, design, vary, baseline, reference, responses, "
                                   "analysis, set, threads, end)",
                                   key));
  }
  auto require = [&](const char* key) {
    if (!root[key] || root[key].IsNull())
      throw InputError({path, 1, 1}, fmt::format("{}: required value is missing", key));
    return root[key];
  };
  const YAML::Node version = require("tilth_study");
  if (scalar(doc, version, "tilth_study", "a format version") != std::to_string(kFormatVersion))
    throw InputError(doc.where(version, "tilth_study"),
                     fmt::format("tilth_study: this tilth reads study format {}", kFormatVersion));
  if (root["name"]) s.name = scalar(doc, root["name"], "name", "a name");

  const YAML::Node scene = require("scene");
  s.scene_where = doc.where(scene, "scene");
  s.scene = (std::filesystem::path(doc.folder()) / scalar(doc, scene, "scene", "a scene file"))
                .lexically_normal()
                .string();
  // The non-throwing form: a name past the system's limit is "no such file", not an error
  // escaping the reader (found by fuzz_study).
  std::error_code missing;
  if (!std::filesystem::is_regular_file(s.scene, missing))
    throw InputError(s.scene_where, fmt::format("scene: no such file '{}'", s.scene));

  if (root["design"]) read_design(doc, root["design"], s);

  const YAML::Node vary = require("vary");
  if (!vary.IsMap() || vary.size() == 0)
    throw InputError(doc.where(vary, "vary"),
                     "vary: expected a mapping of keys to lists of values, e.g. "
                     "{time.coupling: [1, 2, 4]}");
  for (auto it = vary.begin(); it != vary.end(); ++it) {
    Factor f;
    f.key = doc.key_name(it->first, "vary");
    const std::string sub = "vary." + f.key;
    f.where = doc.where(it->first, sub);
    const YAML::Node list = it->second;
    if (!list.IsSequence() || list.size() == 0)
      throw InputError(doc.where(list, sub),
                       fmt::format("{}: expected a non-empty list of values, e.g. [1, 2, 4]", sub));
    std::set<std::string> seen;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string item = fmt::format("{}.{}", sub, k);
      const std::string v = scalar(doc, list[k], item, "a value");
      if (!seen.insert(v).second)
        throw InputError(doc.where(list[k], item), fmt::format("{}: '{}' is listed twice", sub, v));
      f.values.push_back(v);
      f.value_where.push_back(doc.where(list[k], item));
    }
    if (s.coded()) {
      if (f.values.size() != 2)
        throw InputError(doc.where(list, sub),
                         fmt::format("{}: a {} design takes two levels, [low, high]", sub,
                                     design_name(s.design)));
      const auto [lo, ulo] = level(f.values[0], f.value_where[0], sub + ".0");
      const auto [hi, uhi] = level(f.values[1], f.value_where[1], sub + ".1");
      if (ulo != uhi)
        throw InputError(f.value_where[1], fmt::format("{}: the high level's unit '{}' is not "
                                                       "the low level's '{}'",
                                                       sub, uhi, ulo));
      if (!(hi > lo))
        throw InputError(f.value_where[1],
                         fmt::format("{}: the high level must be above the low level", sub));
      f.low = lo, f.high = hi, f.unit = ulo;
    }
    s.factors.push_back(std::move(f));
  }
  if (s.coded()) {
    const std::size_t k = s.factors.size();
    const auto [lo, hi] =
        s.design == Design::kPlackettBurman ? std::pair<std::size_t, std::size_t>{2, 23}
        : s.design == Design::kBoxBehnken   ? std::pair<std::size_t, std::size_t>{3, 5}
        : s.design == Design::kFactorial    ? std::pair<std::size_t, std::size_t>{1, 6}
                                            : std::pair<std::size_t, std::size_t>{2, 5};
    if (k < lo || k > hi)
      throw InputError(doc.where(vary, "vary"),
                       fmt::format("vary: a {} design here takes {} to {} factors, not {}",
                                   design_name(s.design), lo, hi, k));
    if (s.design == Design::kSteepestAscent && s.path_steps == 0) s.path_steps = 5;
  }
  s.baseline.assign(s.factors.size(), 0);
  if (root["baseline"]) {
    if (s.design != Design::kOneAtATime)
      throw InputError(doc.where(root["baseline"], "baseline"),
                       "baseline: only a one_at_a_time design has a baseline");
    s.baseline = pick(doc, root["baseline"], "baseline", s.factors, false);
  }

  if (s.coded() && root["reference"])
    throw InputError(doc.where(root["reference"], "reference"),
                     "reference: a designed experiment's reference is its first centre run (or, "
                     "without centre runs, its first run); it names none");
  const YAML::Node ref = s.coded() ? YAML::Node() : require("reference");
  if (!s.coded()) {
    s.reference_where = doc.where(ref, "reference");
    s.reference = pick(doc, ref, "reference", s.factors, true);
  }
  if (s.design == Design::kOneAtATime) {
    // The reference must be a run of the design: at most one factor off its baseline.
    int off = 0;
    for (std::size_t f = 0; f < s.factors.size(); ++f) off += s.reference[f] != s.baseline[f];
    if (off > 1)
      throw InputError(s.reference_where,
                       "reference: a one_at_a_time design runs the baseline and one key off it "
                       "at a time; this reference changes two or more keys, so no run has it");
  }

  const YAML::Node resp = require("responses");
  if (!resp.IsMap() || resp.size() == 0)
    throw InputError(doc.where(resp, "responses"),
                     "responses: expected a mapping of names to summary.json paths, e.g. "
                     "{draft: signals.hitch.draft.mean}");
  for (auto it = resp.begin(); it != resp.end(); ++it) {
    Response r;
    r.name = doc.key_name(it->first, "responses");
    const std::string sub = "responses." + r.name;
    r.where = doc.where(it->second, sub);
    r.path = scalar(doc, it->second, sub, "a summary.json path");
    s.responses.push_back(std::move(r));
  }

  if (root["analysis"]) {
    const YAML::Node& an = root["analysis"];
    s.analysis_where = doc.where(an, "analysis");
    if (!s.coded())
      throw InputError(s.analysis_where,
                       fmt::format("analysis: a {} study is not analysed by a response model "
                                   "(designs that are: factorial, plackett_burman, "
                                   "central_composite, box_behnken, steepest_ascent)",
                                   design_name(s.design)));
    if (!an.IsMap())
      throw InputError(s.analysis_where,
                       "analysis: expected {response: NAME, target: VALUE}, target optional");
    for (auto it = an.begin(); it != an.end(); ++it) {
      const std::string key = doc.key_name(it->first, "analysis");
      const std::string sub = "analysis." + key;
      if (key == "response") {
        const std::string name = scalar(doc, it->second, sub, "a response name");
        std::size_t k = 0;
        while (k < s.responses.size() && s.responses[k].name != name) ++k;
        if (k == s.responses.size())
          throw InputError(doc.where(it->second, sub),
                           fmt::format("{}: '{}' is not one of the study's responses", sub, name));
        s.analysed = k;
      } else if (key == "target") {
        const std::string t = scalar(doc, it->second, sub, "a number");
        const std::optional<double> v = plain_number(t);
        if (!v)
          throw InputError(
              doc.where(it->second, sub),
              fmt::format("{}: expected a number in the response's units (got '{}')", sub, t));
        s.target = *v;
        s.has_target = true;
      } else {
        throw InputError(doc.where(it->first, sub),
                         fmt::format("analysis: unknown key '{}' (response, target)", key));
      }
    }
  }

  if (root["set"]) {
    const YAML::Node& set = root["set"];
    if (!set.IsMap())
      throw InputError(doc.where(set, "set"),
                       "set: expected a mapping of keys to values given to every run");
    for (auto it = set.begin(); it != set.end(); ++it) {
      const std::string key = doc.key_name(it->first, "set");
      s.fixed.emplace_back(key, scalar(doc, it->second, "set." + key, "a value"));
    }
  }
  if (root["threads"]) {
    const std::string t = scalar(doc, root["threads"], "threads", "a whole number");
    char* end = nullptr;
    const long v = std::strtol(t.c_str(), &end, 10);
    if (end == t.c_str() || *end != 0 || v < 0 || v > 1024)
      throw InputError(doc.where(root["threads"], "threads"),
                       "threads: must be a whole number of threads per run, 0 to share the "
                       "cores between the jobs");
    s.threads = static_cast<int>(v);
  }
  if (root["end"]) {
    const std::string e = scalar(doc, root["end"], "end", "a time");
    try {
      const Quantity q = parse_quantity(e);
      if (!(q.dimension == dim::kTime) || !(q.value > 0.0)) throw UnitParseError{};
      s.end = q.value;
    } catch (const UnitParseError&) {
      throw InputError(doc.where(root["end"], "end"),
                       fmt::format("end: expected a time above 0, e.g. 1.2 s (got '{}')", e));
    }
  }
  return s;
}

}  // namespace tilth::study

#include "scene/parse_metrics.h"

#include <algorithm>

#include <fmt/format.h>

namespace tilth::scene {

namespace {

// A sampling space must lie inside the bin, in x and y.
void check_inside_bin(Reader& sr, const MixingIndexSpec& m, const MixingSpaceSpec& s,
                      const BedSpec& bed) {
  const double x0 = s.x - 0.5 * m.length, x1 = s.x + 0.5 * m.length;
  const double y0 = s.y - 0.5 * m.width, y1 = s.y + 0.5 * m.width;
  // Why a tolerance: a space filling the bin exactly must not fail on the last digit.
  const double tol = 1e-9;
  if (x0 < bed.bin_lo.x() - tol || x1 > bed.bin_hi.x() + tol)
    sr.fail("x", fmt::format("the space spans x = {:g} .. {:g} m, outside the bin's {:g} .. {:g} m",
                             x0, x1, bed.bin_lo.x(), bed.bin_hi.x()));
  if (y0 < bed.bin_lo.y() - tol || y1 > bed.bin_hi.y() + tol)
    sr.fail("y", fmt::format("the space spans y = {:g} .. {:g} m, outside the bin's {:g} .. {:g} m",
                             y0, y1, bed.bin_lo.y(), bed.bin_hi.y()));
}

MixingIndexSpec read_mixing_index(Reader r, const std::optional<BedSpec>& bed) {
  MixingIndexSpec m;
  m.where = r.where();
  if (!bed) r.fail("spaces", "the mixing index counts a bed's particles: the scene needs a bed:");
  if (!bed->liquid)
    r.fail("spaces",
           "the mixing index tells wet from dry particles by their liquid content: the bed "
           "needs bed.liquid");
  m.length = r.quantity_or("length", dim::kLength, m.length, Range::positive());
  m.width = r.quantity_or("width", dim::kLength, m.width, Range::positive());
  m.depth = r.quantity_or("depth", dim::kLength, m.depth, Range::positive());
  if (r.has("top") && r.string("top") != "surface") m.top = r.quantity("top", dim::kLength);
  m.cells_along = r.integer_or("cells_along", m.cells_along, 1, 10000);
  m.cells_across = r.integer_or("cells_across", m.cells_across, 1, 10000);
  // Why a cap: each cell is a CSV row; a million is far past any grid a study uses.
  if (static_cast<long>(m.cells_along) * m.cells_across > 1000000)
    r.fail("cells_across",
           fmt::format("{} x {} cells is more than a million", m.cells_along, m.cells_across));
  m.materials = r.string_list("materials");
  // Why not a structured binding: clang 14 (the fuzz build) cannot capture one in a lambda.
  for (const auto& entry : m.materials) {
    const std::string& name = entry.first;
    const auto& mats = bed->materials;
    const bool known = std::any_of(mats.begin(), mats.end(),
                                   [&](const MaterialSpec& ms) { return ms.name == name; });
    if (!known) throw InputError(entry.second, fmt::format("'{}' is not a bed material", name));
    if (name == bed->liquid->material)
      throw InputError(entry.second,
                       fmt::format("'{}' is the liquid: only solids are counted", name));
  }
  m.images = r.boolean_or("images", m.images);
  for (auto& [name, sr] : r.named_maps("spaces")) {
    MixingSpaceSpec s;
    s.name = name;
    s.where = sr.where();
    s.x = sr.quantity("x", dim::kLength);
    s.y = sr.quantity_or("y", dim::kLength, 0.5 * (bed->bin_lo.y() + bed->bin_hi.y()));
    check_inside_bin(sr, m, s, *bed);
    sr.finish();
    m.spaces.push_back(s);
  }
  if (m.spaces.empty()) r.fail("spaces", "give at least one sampling space (NAME: {x: ...})");
  if (m.top && *m.top - m.depth < bed->bin_lo.z() - 1e-9)
    r.fail("depth", fmt::format("the layer reaches {:g} m, below the bin's floor at {:g} m",
                                *m.top - m.depth, bed->bin_lo.z()));
  r.finish();
  return m;
}

// A material the bed has (by name), or a failure at `key`.
std::string bed_material(Reader& r, const std::string& key, const BedSpec& bed) {
  std::string name = r.string(key);
  if (std::none_of(bed.materials.begin(), bed.materials.end(),
                   [&](const MaterialSpec& ms) { return ms.name == name; }))
    r.fail(key, fmt::format("'{}' is not a bed material", name));
  return name;
}

ThrowingSpec read_throwing(Reader r, const std::optional<BedSpec>& bed) {
  ThrowingSpec t;
  t.where = r.where();
  if (!bed) r.fail("material", "the throwing metrics count a bed's clumps: the scene needs a bed:");
  t.material = bed_material(r, "material", *bed);
  t.material_where = r.where("material");
  if (std::none_of(bed->templates.begin(), bed->templates.end(),
                   [&](const TemplateSpec& ts) { return ts.material == t.material; }))
    r.fail("material", fmt::format("no template of bed.templates is made of '{}': the throwing "
                                   "metrics count clumps (a stalk)",
                                   t.material));
  t.origin_y = r.quantity("origin_y", dim::kLength);
  const std::string dir = r.choice("direction", {"+y", "-y"}, "-y");
  t.direction = dir == "+y" ? 1.0 : -1.0;
  t.bin_width = r.quantity_or("bin_width", dim::kLength, t.bin_width, Range::positive());
  t.bins = r.integer_or("bins", t.bins, 1, 100000);
  t.share = r.quantity_or("share", dim::kNone, t.share, {0.0, 1.0, true});
  t.along_from = r.quantity("along_from", dim::kLength);
  t.along_length = r.quantity_or("along_length", dim::kLength, t.along_length, Range::positive());
  t.along_bins = r.integer_or("along_bins", t.along_bins, 2, 100000);
  t.rest_speed = r.quantity_or("rest_speed", dim::kVelocity, t.rest_speed, Range::positive());
  t.height = r.quantity_or("height", dim::kLength, t.height, Range::positive());
  t.remove = r.boolean_or("remove", t.remove);
  t.every = r.quantity_or("every", dim::kTime, t.every, Range::positive());
  t.image = r.boolean_or("image", t.image);
  if (t.remove && bed->liquid)
    r.fail("remove",
           "landed clumps cannot leave a wet bed (their liquid would go unaccounted): "
           "give remove: false");
  if (t.along_from < bed->bin_lo.x() || t.along_from + t.along_length > bed->bin_hi.x() + 1e-9)
    r.fail("along_from", fmt::format("the stretch x = {:g} .. {:g} m is not inside the bin's "
                                     "{:g} .. {:g} m",
                                     t.along_from, t.along_from + t.along_length, bed->bin_lo.x(),
                                     bed->bin_hi.x()));
  r.finish();
  return t;
}

// A template of bed.templates made of `material`, or a failure at `key`.
std::string straw_template(Reader& r, const std::string& key, const BedSpec& bed,
                           const std::string& material) {
  std::string name = r.string(key);
  const auto t = std::find_if(bed.templates.begin(), bed.templates.end(),
                              [&](const TemplateSpec& ts) { return ts.name == name; });
  if (t == bed.templates.end())
    r.fail(key, fmt::format("'{}' is not a template of bed.templates", name));
  if (t->material != material)
    r.fail(key, fmt::format("template '{}' is made of '{}', not of the straw '{}'", name,
                            t->material, material));
  return name;
}

// Lines along travel (bands, fertiliser rows): NAME: {y: ...}, inside the bin across.
std::vector<SeedbedLineSpec> read_lines(Reader& r, const std::string& key, const BedSpec& bed) {
  std::vector<SeedbedLineSpec> lines;
  for (auto& [name, lr] : r.named_maps(key)) {
    SeedbedLineSpec l;
    l.name = name;
    l.where = lr.where();
    l.y = lr.quantity("y", dim::kLength);
    if (l.y < bed.bin_lo.y() || l.y > bed.bin_hi.y())
      lr.fail("y", fmt::format("y = {:g} m is outside the bin's {:g} .. {:g} m", l.y,
                               bed.bin_lo.y(), bed.bin_hi.y()));
    lr.finish();
    lines.push_back(l);
  }
  return lines;
}

SeedbedSpec read_seedbed(Reader r, const std::optional<BedSpec>& bed) {
  SeedbedSpec s;
  s.where = r.where();
  if (!bed) r.fail("soil", "the seedbed metrics measure a bed: the scene needs a bed:");
  s.soil = bed_material(r, "soil", *bed);
  s.straw = bed_material(r, "straw", *bed);
  if (r.has("standing")) s.standing = straw_template(r, "standing", *bed, s.straw);
  if (r.has("lying")) s.lying = straw_template(r, "lying", *bed, s.straw);
  s.from = r.quantity("from", dim::kLength);
  s.to = r.quantity("to", dim::kLength);
  if (s.from < bed->bin_lo.x() || s.to > bed->bin_hi.x() + 1e-9 || s.to <= s.from)
    r.fail("to", fmt::format("the worked stretch x = {:g} .. {:g} m must run forward inside the "
                             "bin's {:g} .. {:g} m",
                             s.from, s.to, bed->bin_lo.x(), bed->bin_hi.x()));
  s.square = r.quantity_or("square", dim::kLength, s.square, Range::positive());
  if (s.square > s.to - s.from + 1e-9)
    r.fail("square",
           fmt::format("a {:g} m square does not fit the {:g} m stretch", s.square, s.to - s.from));
  s.samples = r.integer_or("samples", s.samples, 1, 1000);
  s.seed = r.integer_or("seed", s.seed, 0, 1 << 30);
  s.pixel = r.quantity_or("pixel", dim::kLength, s.pixel, Range::positive());
  // Why a cap: the top view holds (square / pixel)^2 pixels.
  if (s.square / s.pixel > 4000)
    r.fail("pixel", fmt::format("{:g} m pixels make a top view of more than 4000 x 4000", s.pixel));
  s.foot = r.quantity_or("foot", dim::kLength, s.foot, Range::non_negative());
  s.flight_speed = r.quantity_or("flight_speed", dim::kVelocity, s.flight_speed, Range::positive());
  s.lines = r.integer_or("lines", s.lines, 1, 1000);
  s.line_points = r.integer_or("line_points", s.line_points, 2, 10000);
  s.bands = read_lines(r, "bands", *bed);
  if (s.bands.empty())
    r.fail("bands", "give at least one band (NAME: {y: ...}) for the tillage depth");
  s.band_points = r.integer_or("band_points", s.band_points, 2, 10000);
  s.probe = r.quantity_or("probe", dim::kLength, s.probe, Range::positive());
  s.moved = r.quantity_or("moved", dim::kLength, s.moved, Range::positive());
  s.sieve = r.quantity_or("sieve", dim::kLength, s.sieve, Range::positive());
  if (auto fr = r.optional_map("fertiliser")) {
    s.fertiliser = bed_material(*fr, "material", *bed);
    s.rows = read_lines(*fr, "rows", *bed);
    if (s.rows.empty()) fr->fail("rows", "give at least one fertiliser row (NAME: {y: ...})");
    s.row_points = fr->integer_or("points", s.row_points, 1, 10000);
    s.row_window = fr->quantity_or("window", dim::kLength, s.row_window, Range::positive());
    fr->finish();
  }
  r.finish();
  return s;
}

}  // namespace

MetricsSpec read_metrics(Reader r, const std::optional<BedSpec>& bed) {
  MetricsSpec m;
  if (auto mi = r.optional_map("mixing_index")) m.mixing_index = read_mixing_index(*mi, bed);
  if (auto th = r.optional_map("throwing")) m.throwing = read_throwing(*th, bed);
  if (auto sb = r.optional_map("seedbed")) m.seedbed = read_seedbed(*sb, bed);
  for (auto& [name, pr] : r.named_maps("peaks")) {
    PeakSpec p;
    p.name = name;
    p.where = pr.where();
    p.signal = pr.string("signal");
    p.signal_where = pr.where("signal");
    pr.finish();
    m.peaks.push_back(p);
  }
  r.finish();
  return m;
}

}  // namespace tilth::scene

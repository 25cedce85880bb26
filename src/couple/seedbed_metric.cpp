#include "couple/seedbed_metric.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "dem/random.h"

namespace tilth::couple {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int material_index(const model::Model& m, const std::string& name) {
  const auto& mats = m.bed->dem->materials();
  for (std::size_t k = 0; k < mats.size(); ++k)
    if (mats[k].name == name) return static_cast<int>(k);
  return -1;
}

int template_index(const model::Model& m, const std::string& name) {
  if (name.empty()) return -2;  // matches no clump
  const auto& ts = m.bed->dem->templates();
  for (std::size_t k = 0; k < ts.size(); ++k)
    if (ts[k].name == name) return static_cast<int>(k);
  return -2;
}

// The particles of `s` that `keep` selects, in order.
template <class Keep>
SeedbedSnapshot subset(const SeedbedSnapshot& s, Keep keep) {
  SeedbedSnapshot o;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!keep(i)) continue;
    o.x.push_back(s.x[i]);
    o.y.push_back(s.y[i]);
    o.z.push_back(s.z[i]);
    o.radius.push_back(s.radius[i]);
    o.mass.push_back(s.mass[i]);
    o.speed.push_back(s.speed[i]);
    o.material.push_back(s.material[i]);
    o.id.push_back(s.id[i]);
    o.piece.push_back(s.piece[i]);
    o.templ.push_back(s.templ[i]);
  }
  return o;
}

// The mean soil surface height (read with a foot) over a 10 x 10 grid of the square's cells.
double mean_surface(const metrics::Particles& soil, const metrics::Rect& r, double foot) {
  constexpr int kGrid = 10;
  double sum = 0.0;
  int n = 0;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const double h = metrics::surface_height_at(soil, r.x0 + (i + 0.5) * (r.x1 - r.x0) / kGrid,
                                                  r.y0 + (j + 0.5) * (r.y1 - r.y0) / kGrid, foot);
      if (std::isfinite(h)) {
        sum += h;
        ++n;
      }
    }
  return n ? sum / n : kNaN;
}

std::vector<std::uint8_t> mask(const SeedbedSnapshot& s, int material, int templ) {
  std::vector<std::uint8_t> out(s.size());
  for (std::size_t i = 0; i < s.size(); ++i)
    out[i] = s.material[i] == material && (templ == -1 || s.templ[i] == templ);
  return out;
}

// Accumulates the layer masses of one block into `sum` (element-wise; layers, then below).
void add_layers(const metrics::StrawLayers& l, std::vector<double>& sum) {
  if (sum.empty()) sum.assign(l.mass.size() + 1, 0.0);
  for (std::size_t k = 0; k < l.mass.size(); ++k) sum[k] += l.mass[k];
  sum.back() += l.below;
}

// One past the largest particle id of either snapshot.
std::uint32_t id_bound(const SeedbedSnapshot& a, const SeedbedSnapshot& b) {
  std::uint32_t ids = 0;
  for (const SeedbedSnapshot* s : {&a, &b})
    for (std::uint32_t id : s->id) ids = std::max(ids, id + 1);
  return ids;
}

// Each id's index in `s`, -1 for an id it does not hold (ids below `ids`).
std::vector<std::int64_t> index_by_id(const SeedbedSnapshot& s, std::uint32_t ids) {
  std::vector<std::int64_t> at(ids, -1);
  for (std::size_t i = 0; i < s.size(); ++i) at[s.id[i]] = static_cast<std::int64_t>(i);
  return at;
}

// Tillage depth along the scene's bands, from the soil spheres present at start and end
// (in a periodic bed each sphere's end y is taken as the image nearest its start).
void tillage_of(const scene::SeedbedSpec& spec, const dem::Periodic& per,
                const SeedbedSnapshot& start, const SeedbedSnapshot& now, SeedbedResult& r) {
  const std::vector<std::int64_t> at = index_by_id(now, id_bound(start, now));
  // The same spheres, start (a) and end (b), in one order.
  const SeedbedSnapshot a = subset(start, [&](std::size_t i) { return at[start.id[i]] >= 0; });
  SeedbedSnapshot b;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto k = static_cast<std::size_t>(at[a.id[i]]);
    b.x.push_back(now.x[k]);
    b.y.push_back(a.y[i] + per.dy(now.y[k] - a.y[i]));
    b.z.push_back(now.z[k]);
    b.radius.push_back(now.radius[k]);
    b.mass.push_back(now.mass[k]);
  }
  std::vector<double> all;
  for (const scene::SeedbedLineSpec& band : spec.bands) {
    SeedbedResult::Band out;
    out.name = band.name;
    out.y = band.y;
    std::vector<std::pair<double, double>> points;
    for (int k = 0; k < spec.band_points; ++k) {
      out.x.push_back(spec.from + (k + 0.5) * (spec.to - spec.from) / spec.band_points);
      points.emplace_back(out.x.back(), band.y);
    }
    out.depth = metrics::tillage_depth(a.particles(), b.particles(), points, spec.probe, spec.moved,
                                       spec.foot);
    all.insert(all.end(), out.depth.depth.begin(), out.depth.depth.end());
    r.bands.push_back(out);
  }
  const metrics::TillageDepth overall = metrics::tillage_depth_of(std::move(all));
  r.tillage_depth = overall.mean;
  r.tillage_stability = overall.stability;
}

// Clods of the tilled soil in the squares: soil spheres now in a square that moved more
// than `moved` from where they started, joined by the bonds intact at the end.
void clods_of(const model::Model& m, const scene::SeedbedSpec& spec, const SeedbedSnapshot& start,
              const SeedbedSnapshot& now, int soil, const dem::Bonds* bonds, SeedbedResult& r) {
  const std::uint32_t ids = id_bound(start, now);
  const std::vector<std::int64_t> start_at = index_by_id(start, ids),
                                  now_at = index_by_id(now, ids);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  if (bonds)
    for (std::size_t k = 0; k < bonds->size(); ++k) {
      const std::uint32_t a = bonds->id_a[k], b = bonds->id_b[k];
      if (a < ids && b < ids && now_at[a] >= 0 && now_at[b] >= 0)
        pairs.emplace_back(static_cast<std::uint32_t>(now_at[a]),
                           static_cast<std::uint32_t>(now_at[b]));
    }
  const dem::Periodic& per = m.bed->dem->periodic();
  const double period = per.on ? per.len : 0.0;
  std::vector<double> fine_mass_by_square;
  double fine = 0.0;
  for (const metrics::Rect& sq : r.squares) {
    std::vector<std::uint32_t> in;
    for (std::size_t i = 0; i < now.size(); ++i) {
      if (now.material[i] != soil || !sq.contains(now.x[i], per.on ? per.wrap(now.y[i]) : now.y[i]))
        continue;
      const std::int64_t s = start_at[now.id[i]];
      if (s < 0) continue;
      const double dx = now.x[i] - start.x[s], dy = per.dy(now.y[i] - start.y[s]),
                   dz = now.z[i] - start.z[s];
      if (dx * dx + dy * dy + dz * dz > spec.moved * spec.moved)
        in.push_back(static_cast<std::uint32_t>(i));
    }
    const metrics::ClodSizes c = metrics::clods(now.particles(), in, pairs, spec.sieve, period);
    for (std::size_t k = 0; k < c.size.size(); ++k) {
      if (c.size[k] < spec.sieve) fine += c.clod_mass[k];
      r.largest_clod = std::max(r.largest_clod, c.size[k]);
    }
    r.clod_mass += c.mass;
    r.clods += c.size.size();
  }
  r.fine_share = r.clod_mass > 0.0 ? fine / r.clod_mass : kNaN;
}

}  // namespace

SeedbedSnapshot SeedbedSnapshot::of(const dem::State& bed) {
  SeedbedSnapshot s;
  const auto n = static_cast<long>(bed.n);
  s.x.assign(bed.x.begin(), bed.x.begin() + n);
  s.y.assign(bed.y.begin(), bed.y.begin() + n);
  s.z.assign(bed.z.begin(), bed.z.begin() + n);
  s.radius.assign(bed.radius.begin(), bed.radius.begin() + n);
  s.mass.assign(bed.mass.begin(), bed.mass.begin() + n);
  s.speed.resize(bed.n);
  for (std::size_t i = 0; i < bed.n; ++i)
    s.speed[i] = std::sqrt(bed.vx[i] * bed.vx[i] + bed.vy[i] * bed.vy[i] + bed.vz[i] * bed.vz[i]);
  s.material.assign(bed.material.begin(), bed.material.begin() + n);
  s.id.assign(bed.id.begin(), bed.id.begin() + n);
  std::vector<std::int32_t> templ_of(bed.clumps.next_id, -1);
  for (std::size_t c = 0; c < bed.clumps.size(); ++c)
    templ_of[bed.clumps.id[c]] = bed.clumps.templ[c];
  s.piece.resize(bed.n);
  s.templ.resize(bed.n);
  for (std::size_t i = 0; i < bed.n; ++i) {
    const bool member = bed.is_member(i);
    s.piece[i] =
        member ? static_cast<std::int64_t>(bed.body[i]) : -1 - static_cast<std::int64_t>(bed.id[i]);
    s.templ[i] = member ? templ_of[bed.body[i]] : -1;
  }
  return s;
}

void SeedbedSnapshot::write(ByteWriter& out) const {
  out.put_vector(x);
  out.put_vector(y);
  out.put_vector(z);
  out.put_vector(radius);
  out.put_vector(mass);
  out.put_vector(speed);
  out.put_vector(material);
  out.put_vector(id);
  out.put_vector(piece);
  out.put_vector(templ);
}

void SeedbedSnapshot::read(ByteReader& in) {
  in.get_vector(x);
  in.get_vector(y);
  in.get_vector(z);
  in.get_vector(radius);
  in.get_vector(mass);
  in.get_vector(speed);
  in.get_vector(material);
  in.get_vector(id);
  in.get_vector(piece);
  in.get_vector(templ);
  const std::size_t n = x.size();
  for (std::size_t k : {y.size(), z.size(), radius.size(), mass.size(), speed.size(),
                        material.size(), id.size(), piece.size(), templ.size()})
    if (k != n) in.fail("holds a seedbed start of uneven arrays");
}

std::vector<metrics::Rect> seedbed_squares(const model::Model& m) {
  const scene::SeedbedSpec& spec = *m.scene.metrics.seedbed;
  const scene::BedSpec& bed = *m.scene.bed;
  const double lo = bed.bin_lo.y(), hi = bed.bin_hi.y();
  const double across = std::min(spec.square, hi - lo);
  dem::SplitMix rng{static_cast<std::uint64_t>(spec.seed)};
  std::vector<metrics::Rect> out;
  for (int k = 0; k < spec.samples; ++k) {
    metrics::Rect r;
    r.x0 = rng.uniform(spec.from, spec.to - spec.square);
    r.x1 = r.x0 + spec.square;
    r.y0 = across < hi - lo ? rng.uniform(lo, hi - across) : lo;
    r.y1 = r.y0 + across;
    out.push_back(r);
  }
  return out;
}

SeedbedResult seedbed_of(const model::Model& m, const SeedbedSnapshot& start0,
                         const dem::State& bed, const dem::Bonds* bonds) {
  const scene::SeedbedSpec& spec = *m.scene.metrics.seedbed;
  const int soil = material_index(m, spec.soil), straw = material_index(m, spec.straw);
  const int standing = template_index(m, spec.standing), lying = template_index(m, spec.lying);
  // Only the stretch (and a margin of a square's tenth) is looked at.
  const double margin = 0.1 * spec.square + 0.05;
  auto in_stretch = [&](const SeedbedSnapshot& s) {
    return subset(
        s, [&](std::size_t i) { return s.x[i] > spec.from - margin && s.x[i] < spec.to + margin; });
  };
  const SeedbedSnapshot start = in_stretch(start0);
  const SeedbedSnapshot now = in_stretch(SeedbedSnapshot::of(bed));
  // The soil's surface is that of the soil at rest: a sphere in flight (thrown by a rotor)
  // over a point is not the surface there.
  auto resting_soil = [&](const SeedbedSnapshot& p) {
    return subset(
        p, [&](std::size_t i) { return p.material[i] == soil && p.speed[i] <= spec.flight_speed; });
  };
  const SeedbedSnapshot soil0 = resting_soil(start), soil1 = resting_soil(now);
  // The top views see the straw and what rests over it (not what flies over it).
  const SeedbedSnapshot view0 = subset(start, [&](std::size_t i) {
    return start.material[i] == straw || start.speed[i] <= spec.flight_speed;
  });
  const SeedbedSnapshot view1 = subset(now, [&](std::size_t i) {
    return now.material[i] == straw || now.speed[i] <= spec.flight_speed;
  });

  SeedbedResult r;
  r.squares = seedbed_squares(m);
  r.by_kind = !spec.standing.empty() && !spec.lying.empty();
  const std::vector<std::uint8_t> straw0 = mask(view0, straw, -1), straw1 = mask(view1, straw, -1);
  const std::vector<std::uint8_t> all_straw = mask(now, straw, -1);
  const std::vector<std::uint8_t> standing_straw = mask(now, straw, standing),
                                  lying_straw = mask(now, straw, lying);
  double before = 0.0, after = 0.0;
  std::vector<double> sum_standing, sum_lying, sum_both;
  for (const metrics::Rect& sq : r.squares) {
    r.straw_before.push_back(
        metrics::straw_on_surface(view0.particles(), view0.piece, straw0, sq, spec.pixel));
    r.straw_after.push_back(
        metrics::straw_on_surface(view1.particles(), view1.piece, straw1, sq, spec.pixel));
    before += r.straw_before.back();
    after += r.straw_after.back();
    const double top = mean_surface(soil1.particles(), sq, spec.foot);
    add_layers(metrics::straw_by_layer(now.particles(), all_straw, sq, top), sum_both);
    if (r.by_kind) {
      add_layers(metrics::straw_by_layer(now.particles(), standing_straw, sq, top), sum_standing);
      add_layers(metrics::straw_by_layer(now.particles(), lying_straw, sq, top), sum_lying);
    }
  }
  r.burying_rate = metrics::burying_rate(before, after);
  auto straw_in = [&](const SeedbedSnapshot& p) {
    double kg = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.material[i] == straw)
        for (const metrics::Rect& sq : r.squares)
          if (sq.contains(p.x[i], p.y[i])) kg += p.mass[i];
    return kg;
  };
  r.straw_in_before = straw_in(start);
  r.straw_in_after = straw_in(now);
  // Why a warning: the rate cannot tell straw buried from straw carried out of the squares
  // (thrown ahead, swept away); a tenth gone is said.
  if (r.straw_in_before > 0.0 && r.straw_in_after < 0.9 * r.straw_in_before)
    r.warnings.push_back(fmt::format(
        "straw_burying_rate: of the straw in the sampled squares at the start ({:.4g} kg), "
        "{:.0f} % is still in them at any depth: the rest was carried out of them, and the "
        "rate counts it as buried",
        r.straw_in_before, 100.0 * r.straw_in_after / r.straw_in_before));
  const double n_sq = static_cast<double>(r.squares.size());
  for (auto* v : {&sum_standing, &sum_lying, &sum_both})
    for (double& x : *v) x /= n_sq;
  r.layers = {sum_standing, sum_lying, sum_both};

  const scene::BedSpec& bs = *m.scene.bed;
  std::vector<std::vector<double>> lines_before, lines_after;
  for (int l = 0; l < spec.lines; ++l) {
    const double x = spec.from + (l + 0.5) * (spec.to - spec.from) / spec.lines;
    lines_before.emplace_back();
    lines_after.emplace_back();
    for (int k = 0; k < spec.line_points; ++k) {
      const double y =
          bs.bin_lo.y() + (k + 0.5) * (bs.bin_hi.y() - bs.bin_lo.y()) / spec.line_points;
      SeedbedResult::Height h{l, x, y,
                              metrics::surface_height_at(soil0.particles(), x, y, spec.foot),
                              metrics::surface_height_at(soil1.particles(), x, y, spec.foot)};
      lines_before.back().push_back(h.before);
      lines_after.back().push_back(h.after);
      r.heights.push_back(h);
    }
  }
  r.flatness = metrics::surface_flatness(lines_after);
  r.flatness_before = metrics::surface_flatness(lines_before);

  tillage_of(spec, m.bed->dem->periodic(), soil0, soil1, r);
  clods_of(m, spec, soil0, soil1, soil, bonds, r);

  if (!spec.fertiliser.empty()) {
    r.fertiliser = true;
    const int fert = material_index(m, spec.fertiliser);
    const SeedbedSnapshot f = subset(now, [&](std::size_t i) { return now.material[i] == fert; });
    std::vector<double> depths;
    dem::SplitMix rng{static_cast<std::uint64_t>(spec.seed) + 7919};
    for (const scene::SeedbedLineSpec& row : spec.rows) {
      std::vector<double> xs;
      for (int k = 0; k < spec.row_points; ++k) xs.push_back(rng.uniform(spec.from, spec.to));
      const metrics::FertiliserDepth d = metrics::fertiliser_depth(
          soil1.particles(), f.particles(), row.y, xs, spec.row_window, spec.probe, spec.foot);
      depths.insert(depths.end(), d.depth.begin(), d.depth.end());
    }
    r.fertiliser_depth = metrics::fertiliser_depth_of(std::move(depths));
  }
  return r;
}

void add_seedbed_metrics(const SeedbedResult& r, post::Json& metrics) {
  metrics["straw_burying_rate"] = r.burying_rate;
  double before = 0.0, after = 0.0;
  for (double v : r.straw_before) before += v;
  for (double v : r.straw_after) after += v;
  metrics["straw_on_surface_before_kg"] = before;
  metrics["straw_on_surface_after_kg"] = after;
  metrics["straw_in_squares_before_kg"] = r.straw_in_before;
  metrics["straw_in_squares_after_kg"] = r.straw_in_after;
  auto layers = [](const std::vector<double>& v) {
    post::Json o = post::Json::object();
    const char* names[] = {"upper", "middle", "lower", "below"};
    for (std::size_t k = 0; k < v.size() && k < 4; ++k) o[names[k]] = v[k];
    return o;
  };
  post::Json& by_layer = metrics["straw_by_layer_kg"];
  by_layer = post::Json::object();
  by_layer["both"] = layers(r.layers.both);
  if (r.by_kind) {
    by_layer["standing"] = layers(r.layers.standing);
    by_layer["lying"] = layers(r.layers.lying);
  }
  metrics["surface_flatness_m"] = r.flatness;
  metrics["surface_flatness_before_m"] = r.flatness_before;
  metrics["tillage_depth_m"] = r.tillage_depth;
  metrics["tillage_stability_pct"] = r.tillage_stability;
  post::Json& bands = metrics["tillage_depth_bands_m"];
  bands = post::Json::object();
  post::Json& stab = metrics["tillage_stability_bands_pct"];
  stab = post::Json::object();
  for (const SeedbedResult::Band& b : r.bands) {
    bands[b.name] = b.depth.mean;
    stab[b.name] = b.depth.stability;
  }
  metrics["soil_fine_share"] = r.fine_share;
  metrics["soil_clods"] = static_cast<long>(r.clods);
  metrics["soil_clods_mass_kg"] = r.clod_mass;
  metrics["soil_largest_clod_m"] = r.largest_clod;
  if (r.fertiliser) {
    metrics["fertiliser_depth_mean_m"] = r.fertiliser_depth.mean;
    metrics["fertiliser_depth_min_m"] = r.fertiliser_depth.shallowest;
    metrics["fertiliser_depth_max_m"] = r.fertiliser_depth.deepest;
  }
}

void write_seedbed_csv(const SeedbedResult& r, const std::string& dir) {
  std::string h = "line,x_m,y_m,before_m,after_m\n";
  for (const SeedbedResult::Height& p : r.heights)
    h += fmt::format("{},{:.6g},{:.6g},{:.6g},{:.6g}\n", p.line, p.x, p.y, p.before, p.after);
  post::write_atomically(dir + "/surface_heights.csv", h);
  std::string s = "square,x0_m,x1_m,y0_m,y1_m,straw_before_kg,straw_after_kg\n";
  for (std::size_t k = 0; k < r.squares.size(); ++k) {
    const metrics::Rect& q = r.squares[k];
    s += fmt::format("{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", k, q.x0, q.x1, q.y0, q.y1,
                     r.straw_before[k], r.straw_after[k]);
  }
  std::string b = "band,y_m,x_m,depth_m\n";
  for (const SeedbedResult::Band& band : r.bands)
    for (std::size_t k = 0; k < band.x.size(); ++k)
      b += fmt::format("{},{:.6g},{:.6g},{:.6g}\n", band.name, band.y, band.x[k],
                       band.depth.depth[k]);
  post::write_atomically(dir + "/seedbed_samples.csv", s);
  post::write_atomically(dir + "/tillage_depth_points.csv", b);
}

}  // namespace tilth::couple

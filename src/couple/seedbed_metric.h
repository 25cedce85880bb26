// SPEC M2's seedbed metrics at a run's end (scene metrics.seedbed): the bed as it was when
// the run started (a SeedbedSnapshot, kept in checkpoints) against the bed at the end, over
// the worked stretch: straw burying rate, straw by depth layer, surface flatness, tillage
// depth and its stability, soil fragmentation, fertiliser depth (metrics/seedbed.h);
// summary.json's entries and the samples and surface heights as CSV.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/byte_io.h"
#include "dem/bonds/bonds.h"
#include "dem/state.h"
#include "metrics/seedbed.h"
#include "model/model.h"
#include "post/json.h"

namespace tilth::couple {

// The particles as the seedbed metrics read them, by index of the moment it was taken.
struct SeedbedSnapshot {
  std::vector<double> x, y, z, radius, mass;
  std::vector<double> speed;  // m/s
  std::vector<std::uint16_t> material;
  std::vector<std::uint32_t> id;
  std::vector<std::int64_t> piece;  // clump id of a member; -1 - id for a free sphere
  std::vector<std::int32_t> templ;  // clump template of a member; -1 for a free sphere

  static SeedbedSnapshot of(const dem::State& bed);
  std::size_t size() const { return x.size(); }
  metrics::Particles particles() const { return {x, y, z, radius, mass}; }
  void write(ByteWriter& out) const;
  void read(ByteReader& in);
};

// Straw by layer (kg per sample block, the samples' mean): upper, middle, lower, below.
struct StrawLayerMeans {
  std::vector<double> standing, lying, both;
};

struct SeedbedResult {
  std::vector<metrics::Rect> squares;  // the random samples
  std::vector<double> straw_before;    // kg on the surface, per square, at the start
  std::vector<double> straw_after;     // kg, at the end
  double burying_rate = 0.0;           // -, (before - after) / before over all squares
  // kg, the straw in the squares at any depth (centres in their footprint), start and end:
  // straw carried out of them counts as buried in the rate, so the balance is given too.
  double straw_in_before = 0.0, straw_in_after = 0.0;
  std::vector<std::string> warnings;  // what the metrics should be read with
  StrawLayerMeans layers;
  bool by_kind = false;  // standing and lying told apart
  // Surface heights along the flatness lines (soil only), before and after.
  struct Height {
    int line = 0;
    double x = 0.0, y = 0.0, before = 0.0, after = 0.0;
  };
  std::vector<Height> heights;
  double flatness = 0.0, flatness_before = 0.0;  // m
  struct Band {
    std::string name;
    double y = 0.0;
    std::vector<double> x;
    metrics::TillageDepth depth;
  };
  std::vector<Band> bands;
  double tillage_depth = 0.0;      // m, mean over the bands' points
  double tillage_stability = 0.0;  // %, U over the bands' points
  double fine_share = 0.0;         // -, mass share of clods below the sieve, all squares
  double clod_mass = 0.0;          // kg, soil in the squares' tilled layer
  std::size_t clods = 0;
  double largest_clod = 0.0;  // m
  bool fertiliser = false;
  metrics::FertiliserDepth fertiliser_depth;  // over every row's points
};

// The squares of the scene's samples: `square` along travel at random in the stretch, as
// wide across (at most the bin's width: a periodic strip narrower than the square samples
// all of it), from the scene's seed.
std::vector<metrics::Rect> seedbed_squares(const model::Model& m);

SeedbedResult seedbed_of(const model::Model& m, const SeedbedSnapshot& start, const dem::State& bed,
                         const dem::Bonds* bonds);

// summary.json metrics: straw_burying_rate (a fraction), straw_on_surface_before_kg and
// _after_kg, straw_in_squares_before_kg and _after_kg, straw_by_layer_kg, surface_flatness_m (and
// _before_m), tillage_depth_m, tillage_stability_pct, tillage_depth_bands_m, soil_fine_share, clod
// counts, and with a fertiliser fertiliser_depth_mean_m, _min_m, _max_m.
void add_seedbed_metrics(const SeedbedResult& r, post::Json& metrics);
// DIR/surface_heights.csv (line, x, y, before, after) and DIR/seedbed_samples.csv.
void write_seedbed_csv(const SeedbedResult& r, const std::string& dir);

}  // namespace tilth::couple

// couple/landing: SPEC M4's landed stalk (metrics.throwing). Every `every` seconds the clumps
// of the counted material that lie on the floor and have come to rest are recorded
// (position, mass, time) and, when the scene says so, taken out of the bed: they no longer
// cost a step, and their mass stays in the metric. Landed, decided here (docs/metrics.md):
// every member sphere slower than rest_speed and the clump's centre within `height` of the
// floor (on the plate, or resting on stalk that lies there); a stalk caught on the machine
// is never landed; a clump seen at rest once counts (a bounce's top this low and this slow
// lands within a few mm of it).
#pragma once

#include <string>
#include <vector>

#include "core/byte_io.h"
#include "dem/state.h"
#include "model/model.h"

namespace tilth::couple {

struct LandedPiece {
  double t = 0.0;     // s, when it was found at rest
  double x = 0.0;     // m, world centre of mass
  double y = 0.0;     // m
  double mass = 0.0;  // kg
};

class Landing {
 public:
  explicit Landing(const model::Model& model);
  // Records (and removes, with `remove`) the clumps that have landed since the last sweep.
  void sweep(dem::State& bed);
  // The clumps of the counted material still in the bed, landed or not (kg): at the run's
  // end, what is still in the air, on the machine or sliding.
  double mass_in_bed(const dem::State& bed) const;
  // The record with the clumps that meet the landed test now added (the run's end: those not
  // yet swept, or, without `remove`, every landed clump where it lies).
  std::vector<LandedPiece> landed_now(const dem::State& bed) const;
  const std::vector<LandedPiece>& landed() const { return landed_; }
  double landed_mass() const { return landed_mass_; }
  std::vector<std::string> columns() const { return {"landed.count", "landed.mass"}; }
  void sample(std::vector<double>& row) const;
  void write_state(ByteWriter& out) const;
  void read_state(ByteReader& in);

 private:
  // Flags by clump id the clumps that meet the landed test.
  std::vector<std::uint8_t> at_rest(const dem::State& bed) const;

  const model::Model& model_;
  int material_ = -1;
  double floor_ = 0.0;       // m, the bin's floor
  double height_ = 0.0;      // m
  double rest_speed_ = 0.0;  // m/s
  bool remove_ = true;
  std::vector<LandedPiece> landed_;
  double landed_mass_ = 0.0;  // kg
};

}  // namespace tilth::couple

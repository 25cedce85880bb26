// dem/factory: particle sources. A stream makes particles of a size distribution in a box
// at a rate for a duration with a set velocity (SPEC M2 fertiliser, M4 stalk factories); a
// nozzle makes droplets at a point, moving with its link, into a cone or a flat fan, while
// open (SPEC M1 spray, its bottom valves opened by crank angle). Both keep an exact
// account: what they have made never lags what is owed by more than one particle, unless
// the space to put it in is full (then `blocked` counts the steps it waited).
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/byte_io.h"
#include "core/vec.h"
#include "dem/model.h"
#include "dem/random.h"
#include "dem/state.h"

namespace tilth::dem {

// Radii: normal(radius, radius_sd) truncated to radius +/- 3 sd (and > 0).
struct SizeDistribution {
  double radius = 0.0;     // m, mean
  double radius_sd = 0.0;  // m
  double sample(SplitMix& rng) const;
  double largest() const { return radius + 3.0 * radius_sd; }
};

struct StreamSpec {
  int material = 0;
  SizeDistribution size;
  // >= 0: the stream makes rigid clumps of this template (Model::templates) in uniformly
  // random orientations instead of spheres (material and size then unused).
  int templ = -1;
  Box region;              // m: new particles lie wholly inside, not touching others
  double rate = 0.0;       // particles per second (> 0), or
  double mass_rate = 0.0;  // kg/s (> 0; one of the two)
  double start = 0.0;      // s
  double duration = std::numeric_limits<double>::infinity();  // s
  Vec3 velocity = Vec3::Zero();                               // m/s of every new particle
  std::uint64_t seed = 1;
  // Clumps: the region bounds their centres of mass, not their spheres (a factory smaller
  // than its particle, as SPEC M4's 100 mm deep ones for a 126 mm stalk).
  bool centres_only = false;
};

enum class SprayPattern : std::uint8_t {
  kCone,     // droplet directions uniform over the solid angle of a cone of full `angle`
  kFlatFan,  // directions uniform in angle within `angle`, in the plane of axis and fan_axis
};

struct NozzleSpec {
  int material = 0;
  SizeDistribution size;
  double mass_rate = 0.0;  // kg/s while open
  double speed = 0.0;      // m/s, exit speed relative to the nozzle
  SprayPattern pattern = SprayPattern::kCone;
  double angle = 0.0;  // rad, full cone or fan angle (< pi)
  std::uint64_t seed = 1;
};

// Where a nozzle is this step (from its link), and whether its valve is open.
struct NozzlePose {
  Vec3 position = Vec3::Zero();
  Vec3 axis = -Vec3::UnitZ();     // unit, spray direction
  Vec3 fan_axis = Vec3::UnitX();  // unit, perpendicular to axis: the fan's spread (flat fan)
  Vec3 velocity = Vec3::Zero();   // m/s of the nozzle point (droplets inherit it)
  bool open = true;
};

// What a source has made so far.
struct SourceTally {
  std::uint64_t made = 0;     // particles
  double mass = 0.0;          // kg
  std::uint64_t blocked = 0;  // steps on which a particle was owed but had no room
};

class Stream {
 public:
  Stream(const Model& model, const StreamSpec& spec);
  // Makes the particles owed at state.time; returns how many it made now.
  std::size_t emit(State& state);
  const SourceTally& tally() const { return tally_; }
  const StreamSpec& spec() const { return spec_; }
  // Moves the region (same size or not) and sets the new particles' velocity: a stream
  // carried by a machine link (couple/sources.cpp), called before emit.
  void carry(const Box& region, const Vec3& velocity) {
    spec_.region = region;
    spec_.velocity = velocity;
  }
  // Checkpoints: the random stream, the radius drawn ahead and the tally.
  void write_state(ByteWriter& out) const;
  void read_state(ByteReader& in);

 private:
  // Places one clump of the template (random orientation) where it touches nothing.
  bool place_clump(State& state, std::vector<std::uint32_t>& nearby);

  const Model* model_;  // outlives the stream (the run's model)
  StreamSpec spec_;
  double density_ = 0.0;
  SplitMix rng_;
  double next_radius_;  // drawn ahead: the mass account needs the next particle's mass
  SourceTally tally_;
};

class Nozzle {
 public:
  Nozzle(const Model& model, const NozzleSpec& spec);
  // One step of dt at `pose`: owes mass_rate dt while open, makes what fits.
  std::size_t emit(State& state, const NozzlePose& pose, double dt);
  const SourceTally& tally() const { return tally_; }
  double owed() const { return owed_; }  // kg due so far (while open)
  // Checkpoints: the random stream, the radius drawn ahead, what is owed and the tally.
  void write_state(ByteWriter& out) const;
  void read_state(ByteReader& in);

 private:
  NozzleSpec spec_;
  double density_;
  SplitMix rng_;
  double next_radius_;
  double owed_ = 0.0;
  SourceTally tally_;
};

// True while `angle` (rad, any turn) lies in the window [from, to) taken modulo one turn
// (a window may wrap through 0: from 300 deg to 60 deg). SPEC M1: each bottom valve is open
// during a 120 deg window of the crank.
bool angle_window_open(double angle, double from, double to);
// An incremental encoder's count at a joint angle: floor(angle / turn * counts), modulo
// counts (0 .. counts-1), the way a controller reading it would see the angle.
int encoder_count(double angle, int counts);
// Whether count is in [from, to) of a turn of `counts` (from > to: across the zero).
bool count_window_open(int count, int counts, int from, int to);

// A random unit direction within `angle` (full) of `axis`, by the pattern's rule.
Vec3 spray_direction(SprayPattern pattern, double angle, const Vec3& axis, const Vec3& fan_axis,
                     SplitMix& rng);

}  // namespace tilth::dem

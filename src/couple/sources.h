// couple/sources: the scene's particle sources in a run. Streams (bed.sources) make their
// particles on their own, in place or carried by a machine link; nozzles (machine.nozzles)
// follow their link and open while their window joint's angle is in the window. Called once
// per DEM step, before it.
#pragma once

#include <string>
#include <vector>

#include "core/byte_io.h"
#include "couple/link_walls.h"
#include "dem/bed/factory.h"
#include "dem/state.h"
#include "mbd/multibody.h"
#include "model/model.h"

namespace tilth::couple {

// Log columns SOURCE.made and SOURCE.mass of the model's streams and nozzles, in order.
std::vector<std::string> source_columns(const model::Model& model);

class Sources {
 public:
  explicit Sources(const model::Model& model);
  bool empty() const { return streams_.empty() && nozzles_.empty(); }
  // A stream added during the run (the public API's add_source): made like the scene's,
  // fixed in the world, not in log.csv (its columns are fixed at the start).
  void add_stream(const dem::StreamSpec& spec);
  // Makes what is owed before the next DEM step of dt; `machine` may be null (no nozzles).
  // With `walls` (the coupled links), a nozzle whose orifice a part passes over stops the
  // run (InputError at the nozzle): droplets would start inside the part.
  void emit(dem::State& bed, const mbd::Multibody* machine, double dt,
            const LinkWalls* walls = nullptr);
  // Log columns: SOURCE.made and SOURCE.mass per source, and their values now.
  std::vector<std::string> columns() const;
  void sample(std::vector<double>& row) const;
  // Checkpoints: each stream's and nozzle's random stream, drawn radius and tally.
  void write_state(ByteWriter& out) const;
  void read_state(ByteReader& in);

 private:
  std::size_t emit_nozzles(dem::State& bed, const mbd::Multibody& machine, double dt,
                           const LinkWalls* walls);
  // Places the region of stream k that moves with a link at the link's pose (sources.cpp).
  void carry_stream(std::size_t k, const mbd::Multibody& machine, double time);

  const model::Model& model_;
  std::vector<dem::Stream> streams_;
  std::vector<dem::Nozzle> nozzles_;
  // Streams carried by a link (their region and velocity, in the link's frame, are the
  // model's): the link's orientation when this run (or resume) first placed them, and
  // whether the region was checked inside the domain (at the stream's start).
  struct Carried {
    bool placed = false;
    bool checked = false;
    Mat3 start = Mat3::Identity();
  };
  std::vector<Carried> carried_;
};

}  // namespace tilth::couple

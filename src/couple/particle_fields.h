// What a particle is, beyond where: the depth layer it started in (SPEC M2), its kind
// (material, or clump template), its intact bond count. Shared by the frames' colours and
// the ParaView fields so that both say the same thing.
#pragma once

#include <cstdint>
#include <vector>

#include "core/byte_io.h"
#include "dem/bonds/bonds.h"
#include "dem/state.h"

namespace tilth::couple {

// SPEC M2's layers: 0-50, 50-100, 100-150 mm below the surface (the bed's, surface_height),
// then deeper (3); by each particle's centre where it started.
class StartLayers {
 public:
  static constexpr double kLayer = 0.05;  // m
  static constexpr int kDeepest = 3;
  // Remembers each particle's height by id the first time it is called with particles;
  // later calls keep those heights (particles added since count as at the surface).
  void remember(const dem::State& bed);
  int layer(const dem::State& bed, std::size_t i) const;
  // Checkpoints: the remembered heights (none yet: empty).
  void write_state(ByteWriter& out) const;
  void read_state(ByteReader& in);

 private:
  std::vector<double> start_z_;  // m, by particle id
  double start_surface_ = 0.0;   // m
};

// Kind index per particle: its material for a free sphere, material count + template for
// a clump member (straw and soil differ even when one material makes both).
std::vector<std::int32_t> particle_kinds(const dem::State& bed, std::size_t material_count);
// Largest template index + 1 among the bed's clumps (0 without clumps).
std::size_t clump_template_count(const dem::State& bed);

// Intact bonds per particle (by index); zeros when `bonds` is null.
std::vector<std::int32_t> bond_counts(const dem::State& bed, const dem::Bonds* bonds);

}  // namespace tilth::couple

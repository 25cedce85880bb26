// The bed half of the Model: the scene's bed section compiled into a dem::Model (materials,
// pair table, bin walls, time step) plus the recipe that makes and names a settled bed.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/vec.h"
#include "dem/bed/bed.h"
#include "dem/bed/factory.h"
#include "dem/bed/strew.h"
#include "dem/bed/tube.h"
#include "dem/bonds/bond_law.h"
#include "dem/model.h"
#include "dem/timestep.h"
#include "scene/bed_spec.h"
#include "scene/spec.h"

namespace tilth::model {

// bed.bonds compiled: the law's parameters and which pairs get bonded, when.
struct BondModel {
  dem::BondParams params;
  int material = -1;     // index into dem->materials(): particles of it are bonded
  int cross = -1;        // and particles of this one to them (not to each other); -1: none
  dem::BondReach reach;  // which pairs are close enough
  double at = 0.0;       // s, when the bonds form
};

struct BedModel {
  scene::BedSpec spec;
  std::shared_ptr<const dem::Model> dem;  // const for the whole run
  double prepare_dt = 0.0;                // s, the step it is prepared with (prepare_dt or dt)
  std::vector<dem::ParticleKind> kinds;   // what the fill makes (for the step estimate)
  dem::StepEstimate step;                 // Rayleigh and Hertz estimates, chosen dt
  bool dt_auto = false;
  int fill_material = -1;                // index into dem->materials() (fill or tube)
  std::size_t fill_count = 0;            // spheres the lattice fill (or the tube) makes
  std::optional<BondModel> bonds;        // only with bed.bonds
  std::vector<dem::StreamSpec> streams;  // bed.sources, in scene order
  std::vector<dem::StrewFill> strews;    // bed.strew, in scene order (templates in dem)
  // Everything that decides the settled bed, as text: a saved bed is reused only when its
  // recipe is the same.
  std::string recipe;
};

// The lattice the fill makes (region, radii, density, seed).
dem::LatticeFill lattice_fill(const BedModel& bed);
// The tube bed.tube makes (needs spec.tube).
dem::TubeFill tube_fill(const BedModel& bed);

// Checks names against the material table and the time step against its stable limit;
// throws InputError pointing into the scene.
// `nozzles`: the machine's (their droplets are particles of the bed too).
BedModel compile_bed(const scene::BedSpec& spec, const Vec3& gravity,
                     std::span<const scene::NozzleSpec> nozzles = {});

}  // namespace tilth::model

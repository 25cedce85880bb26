// Where a run's settled bed comes from: the saved bed file when its recipe matches the
// scene's, otherwise prepared now (lattice fill, settling, bulk-density adjustment) and
// saved for the next run. Bed preparation is paid once (SPEC, "Across all machines").
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "dem/state.h"
#include "model/bed_model.h"

namespace tilth::couple {

// What preparation did and measured (for the log and summary.json).
struct BedReport {
  bool reused = false;  // loaded from the bed file
  std::size_t particles = 0;
  double settle_time = 0.0;       // s simulated while settling
  double wall_time = 0.0;         // s spent preparing (or loading)
  bool settled = false;           // kinetic energy fell below the bound
  double kinetic_energy = 0.0;    // J, at the end
  double surface = 0.0;           // m, mean height of the top particles
  double particle_density = 0.0;  // kg/m^3, after adjustment
  double bulk_density = 0.0;      // kg/m^3, mean over the measuring cubes
  double bulk_density_min = 0.0, bulk_density_max = 0.0;
  std::size_t cubes = 0;
  std::size_t bytes = 0;                      // memory of the state
  std::uint64_t removed_while_preparing = 0;  // particles that left the domain while settling
  std::size_t clumps = 0;                     // clumps in the bed (bed.strew)
  double clump_mass = 0.0;                    // kg, their mass
  double clump_area = 0.0;                    // m^2, the area they were strewn on (prepared)
  std::vector<double> bulk_density_cubes;     // kg/m^3, each measuring cube (x fastest)
  // Settling of a bed prepared in this run: simulated time (s) and kinetic energy per
  // particle (J) at each check; empty for a loaded bed.
  std::vector<double> settle_t, settle_ke;
};

// The bed's surface: the 99th percentile of the tops (z + r) of the free spheres (clump
// members, the straw, left out; all particles when there are only clumps), so that a few
// particles resting on top do not set it (m).
double surface_height(const dem::State& bed);

// True when the bed file exists and was made by this recipe (or the bed has no fill).
bool saved_bed_usable(const model::BedModel& bed);

// The bed has no fill and its file does not exist: InputError at bed.file.
[[noreturn]] void throw_no_bed_file(const model::BedModel& bed);

// A bed read from a file brings its own particle sizes: refuse a bed.dt above their
// stable limit (InputError at bed.dt, or at bed.file when dt is auto).
void check_loaded_time_step(const model::BedModel& bed, const dem::State& state);

// A bed read from a file brings its own clumps: refuse those whose template index or
// sphere count the scene's bed.templates do not match (InputError at bed.file).
void check_loaded_clumps(const model::BedModel& bed, const dem::State& state);

// `force`: prepare even when a matching bed file exists. `progress` gets a line now and then.
std::unique_ptr<dem::State> obtain_bed(
    const model::BedModel& bed, bool force, BedReport& report,
    const std::function<void(const std::string&)>& progress = {});

// Fill, settle and adjust as the bed's fill says (no files).
std::unique_ptr<dem::State> prepare_bed(
    const model::BedModel& bed, BedReport& report,
    const std::function<void(const std::string&)>& progress = {});

}  // namespace tilth::couple

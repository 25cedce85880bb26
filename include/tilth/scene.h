// Public API (docs/api.md): a scene file, loaded and checked, with its parameters; it
// prepares its bed and makes simulations. No Bullet, yaml-cpp or DEM header behind it.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace tilth {

class Simulation;

// "KEY=VALUE" as `tilth run --set`: a scene parameter by name, or any value by its dotted
// path (e.g. {"machine.drives.crank.speed", "150 rpm"}); applied in order.
using Settings = std::vector<std::pair<std::string, std::string>>;

struct Parameter {
  std::string name;
  std::string value;        // as written (or as set), e.g. "100 mm"
  bool overridden = false;  // set by Settings, not the file
};

// What preparing (or loading) the bed gave: tilth prepare's report.
struct BedInfo {
  std::size_t particles = 0;
  bool reused = false;        // read from bed.file, not prepared
  double surface = 0.0;       // m, z of the surface (99th percentile of the particle tops)
  double bulk_density = 0.0;  // kg/m^3
  double wall_time = 0.0;     // s
  bool settled = true;        // below the settling bound (a prepared bed)
  std::string file;           // bed.file, or "" when the scene saves none
};

// Where a simulation writes (empty: no files at all) and whether it continues a run.
struct SimulationOptions {
  // Output folder: log.csv, summary.json, frames, checkpoints, as `tilth run --out`;
  // created if missing. Empty: nothing is written (scripts reading the state directly).
  std::string out;
  // A run's output folder to continue from its latest checkpoint (`tilth run --resume`);
  // the scene and settings must be those it was started with. Implies out = resume.
  std::string resume;
  // false with resume: continue in memory and write nothing, so a run's folder can be
  // looked into from a checkpoint without its summary.json and log.csv being rewritten.
  bool files = true;
};

class Scene {
 public:
  // Loads, checks and compiles the scene (URDF, meshes, materials, units). Throws
  // InputError with file:line:column on anything that cannot be used.
  explicit Scene(const std::string& path, const Settings& settings = {});
  ~Scene();
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;

  const std::string& name() const;
  const std::string& path() const;
  std::vector<Parameter> parameters() const;
  double end_time() const;   // s, time.end (after settings)
  double time_step() const;  // s, the base step (the DEM's when there is a bed)
  long steps() const;        // base steps to end_time
  bool has_machine() const;
  bool has_bed() const;
  std::vector<std::string> joints() const;     // the machine's joints, URDF order
  std::vector<std::string> drives() const;     // the scene's drives (machine.drives)
  std::vector<std::string> materials() const;  // the bed's materials, index order

  // Fills and settles the bed and saves it to bed.file (tilth prepare), or reads the saved
  // one when it still fits the scene and `force` is false. Throws InputError when the scene
  // has no bed fill.
  BedInfo prepare_bed(bool force = false) const;

  // A simulation at t = 0 (the bed prepared or read as `tilth run` does), or continued
  // from a checkpoint (options.resume). Each holds what it needs of the scene: the Scene
  // may go out of scope before it.
  Simulation simulation(const SimulationOptions& options = {}) const;

  struct Impl;

 private:
  std::shared_ptr<const Impl> impl_;
};

}  // namespace tilth

// Public API (docs/api.md): a running simulation of a scene. Advance it, read the machine
// and the bed between steps, change a drive's speed or add a particle source, and write
// the run's outputs at its end.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace tilth {

// One joint of the machine now.
struct JointReading {
  std::string name;
  double position = 0.0;  // rad or m
  double velocity = 0.0;  // rad/s or m/s
  // N*m or N: what the joint's drive applied over the last machine step (the log's
  // JOINT.torque); 0 for a joint without a drive.
  double torque = 0.0;
  bool driven = false;
};

// The machine now (a view: valid while its Simulation lives).
class Machine {
 public:
  std::vector<std::string> joint_names() const;
  JointReading joint(const std::string& name) const;  // throws InputError for an unknown one
  double draft() const;           // N, the hitch's force along travel (the log's hitch.draft)
  double vertical_force() const;  // N, the hitch's vertical force (+z up)
  double hitch_position() const;  // m, travelled since the start
  // m, the link's origin in the world, and its rotation (row-major) (throws for unknown).
  std::array<double, 3> link_position(const std::string& link) const;
  std::array<double, 9> link_rotation(const std::string& link) const;

 private:
  friend class Simulation;
  explicit Machine(const Simulation* sim) : sim_(sim) {}
  const Simulation* sim_;
};

// The bed's particle arrays (structure of arrays, as the engine holds them), without a
// copy: the spans are valid until the next advance() or add_source(); particles are
// re-ordered by the engine as they move (sorting for memory locality), so follow one
// particle by its id(), not its index.
class Bed {
 public:
  std::size_t size() const;
  std::span<const double> x() const, y() const, z() const;     // m
  std::span<const double> vx() const, vy() const, vz() const;  // m/s
  std::span<const double> radius() const;                      // m
  std::span<const double> mass() const;                        // kg
  std::span<const std::uint16_t> material() const;             // index into Scene::materials()
  std::span<const std::uint32_t> id() const;                   // stable id, never reused
  // kg of liquid each particle holds; empty when the scene has no bed.liquid.
  std::span<const double> liquid() const;
  // Intact bonds of each particle (a count made now, so a copy); zeros without bonds.
  std::vector<int> bond_counts() const;
  std::size_t removed() const;  // particles that left the domain so far

 private:
  friend class Simulation;
  explicit Bed(const Simulation* sim) : sim_(sim) {}
  const Simulation* sim_;
};

// A stream of new spheres from a box fixed in the world (a scene's bed.sources entry).
struct ParticleSource {
  std::string material;              // one of Scene::materials()
  double radius = 0.0;               // m
  double radius_sd = 0.0;            // m, normal spread of the radius
  std::array<double, 3> lo{}, hi{};  // m, the box new spheres lie wholly inside
  double rate = 0.0;                 // spheres per s, or
  double mass_rate = 0.0;            // kg/s (exactly one of the two > 0)
  std::array<double, 3> velocity{};  // m/s of every new sphere
  double duration = 0.0;             // s from now; 0: to the run's end
  std::uint64_t seed = 1;
};

class Simulation {
 public:
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  // Steps until the simulated time reaches `until` (s, absolute; at most the scene's
  // end); returns early when the stop check says so (interrupted()). Throws
  // NumericalError with the diagnosis (an output folder then holds summary.json
  // "failed" and the bed at the failure) and OutputError when a file cannot be written.
  void advance(double until);
  double time() const;  // s
  long steps() const;   // base steps taken
  double end_time() const;
  bool interrupted() const;

  bool has_machine() const;
  bool has_bed() const;
  Machine machine() const;  // throws InputError when the scene has no machine
  Bed bed() const;          // throws InputError when the scene has no bed

  // From the next step on (rad/s or m/s, by the drive's joint). A drive on a shaft keeps
  // its phase. Recorded in summary.json's warnings; checkpoints stop (a resume could not
  // repeat the change) and those written before are removed.
  void set_drive_speed(const std::string& drive, double speed);
  // Particles from the next step on, fixed in the world; recorded like a drive change.
  // Throws InputError for an unknown material, a box outside the domain, or no rate.
  void add_source(const ParticleSource& source);

  // Asked after every step: a non-empty answer stops advance() at the end of the coupling
  // interval, and is the reason summary.json gives (e.g. "stopped by SIGTERM").
  void set_stop_check(std::function<std::string()> check);
  // Called with the simulated time after every logged row.
  void set_progress(std::function<void(double)> progress);

  // summary.json as it stands (JSON text): scene, settings, status, steps, wall times,
  // the signals' statistics; the metrics once finish() has run.
  std::string summary() const;
  // Ends the run: the final checkpoint when due, the scene's metrics (mixing index,
  // throwing) and summary.json ("complete", or "interrupted" after a stop), the report
  // when the scene asks for one. Without an output folder only the metrics are computed
  // (summary() shows them). Warnings (e.g. signals not steady) are returned.
  std::vector<std::string> finish();
  // Resumed from a checkpoint that had reached time.end already: nothing to advance.
  bool already_complete() const;
  // Still images (frames/) and ParaView entries (paraview/) written so far.
  int frames_written() const;
  int paraview_written() const;
  // The output folder ("" for none).
  const std::string& out() const;
  // The latest checkpoint written ("" for none, or after a change from the API): what
  // `tilth run SCENE --resume OUT` continues from.
  std::string last_checkpoint() const;

  struct Impl;

 private:
  friend class Scene;
  friend class Machine;
  friend class Bed;
  explicit Simulation(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace tilth

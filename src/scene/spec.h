// SceneSpec: what a scene file says, as plain structs in SI units, before any model is
// built. Each entry keeps where it was written so later checks can point at it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/units.h"
#include "core/vec.h"
#include "scene/bed_spec.h"
#include "scene/document.h"
#include "scene/metrics_spec.h"

namespace tilth::scene {

struct TimeSpec {
  double end = 0.0;             // s, simulated time
  bool end_overridden = false;  // set by --end or --set (not the scene's own time.end)
  double mbd_dt = 1e-3;         // s, Bullet step (with a bed: coupling * bed dt)
  bool mbd_dt_given = false;    // the scene wrote time.mbd_dt
  int coupling = 1;             // DEM steps per Bullet step, when there is a bed
  SourceLocation coupling_where;
  int solver_iterations = 50;  // Bullet multibody constraint solver iterations
  double loop_erp = 0.2;       // 1, loop-closure error reduction per step
};

// A joint held at a set speed by a motor with an effort limit.
struct DriveSpec {
  std::string name;
  std::string joint;
  SourceLocation joint_where;
  // A shaft: several joints keyed to one rigid shaft turning at `speed`, each held at its
  // start angle + speed * t (their phases are in the URDF's joint frames). Empty: `joint`.
  std::vector<std::pair<std::string, SourceLocation>> shaft_joints;
  Quantity speed;  // rad/s (revolute) or m/s (prismatic), checked against the joint
  SourceLocation speed_where;
  std::optional<Quantity> max_effort;  // N*m (max_torque) or N (max_force)
  SourceLocation effort_where;
};

// Passive behaviour of a joint: spring towards `rest` and viscous damping.
struct JointSpec {
  std::string joint;
  SourceLocation where;
  std::optional<Quantity> stiffness;  // N*m/rad or N/m
  std::optional<Quantity> damping;    // N*m*s/rad or N*s/m
  std::optional<Quantity> rest;       // rad or m
};

// A pin joint that closes a kinematic loop: point_a on link_a coincides with point_b on
// link_b (points in the links' URDF frames).
struct LoopSpec {
  std::string name;
  SourceLocation where;
  std::string link_a, link_b;
  SourceLocation link_a_where, link_b_where;
  Vec3 point_a = Vec3::Zero();  // m
  Vec3 point_b = Vec3::Zero();  // m
};

enum class VerticalMode { kHeld, kFloat };

// The tractor: pulls the root link along `direction` at `speed`; vertically holds it at
// `height` or lets it float under `down_force`.
struct HitchSpec {
  double speed = 0.0;              // m/s
  Vec3 direction = Vec3::UnitX();  // unit, horizontal
  VerticalMode vertical = VerticalMode::kHeld;
  std::optional<double> height;  // m, of the root link origin (held); default: its start
  double down_force = 0.0;       // N (float)
  double max_draft = 1e6;        // N, the tractor's pulling limit
  double max_vertical = 1e6;     // N, the hitch's holding limit (held)
};

// A link whose collision meshes touch the bed, and the bed material they are made of.
struct ContactSpec {
  std::string link;
  SourceLocation where;
  std::string material;
  SourceLocation material_where;
};

// machine.patterns.NAME: a circular pattern, as CAD has it: `count` copies in all of a link
// on a fixed joint, turned evenly about its parent link's joint axis (M4: the throwing
// wheel's blades from one blade, so the blade count is a scene parameter, not a model).
struct PatternSpec {
  std::string name;
  SourceLocation where;
  std::string link;
  SourceLocation link_where;
  int count = 1;
  SourceLocation count_where;
};

// machine.nozzles.NAME: droplets from a point on a link into a cone or flat fan, while
// open (always, or while a joint's angle is inside a window).
struct NozzleSpec {
  std::string name;
  SourceLocation where;
  std::string link;
  SourceLocation link_where;
  std::string material;  // a bed material (the liquid's, usually)
  SourceLocation material_where;
  Vec3 position = Vec3::Zero();      // m, in the link frame
  Vec3 direction = -Vec3::UnitZ();   // spray axis, in the link frame
  Vec3 fan_axis = Vec3::UnitY();     // flat fan: the spread direction, in the link frame
  std::string pattern = "flat_fan";  // or "cone"
  double angle = 1.134464;           // rad, full angle (65 deg, SPEC M1)
  double mass_rate = 0.0;            // kg/s while open
  double radius = 0.005;             // m, droplet radius (SPEC M1 liquid particle)
  double radius_sd = 0.0;            // m
  double speed = 0.0;                // m/s, exit speed relative to the nozzle
  std::string window_joint;          // empty: always open
  SourceLocation window_where;
  double window_from = 0.0, window_to = 0.0;  // rad
  std::string valve;                          // a valve of machine.valves (instead of a window)
  SourceLocation valve_where;
  std::uint64_t seed = 1;
};

// machine.valves.SET: valves switched in turn by an encoder on a joint (SPEC M1: a
// 2000-count encoder on the crank, one 120 deg window per valve). Each valve is open while
// the count (angle / turn * counts, modulo counts) is in [from, to) (from > to: across the
// zero); the windows of a set tile the turn, so exactly one valve is open at any angle.
struct ValveSpec {
  std::string name;
  SourceLocation where;
  int from = 0, to = 0;  // encoder counts
};
struct ValveSetSpec {
  std::string name;
  SourceLocation where;
  std::string joint;
  SourceLocation joint_where;
  int counts = 0;  // per turn
  std::vector<ValveSpec> valves;
};

struct MachineSpec {
  std::string urdf;  // resolved path
  SourceLocation urdf_where;
  Vec3 position = Vec3::Zero();  // m, start position of the root link origin
  SourceLocation position_where;
  // height_from: surface: position.z and hitch.height are measured from the bed's surface
  // at the start (99th percentile of the particle tops), not from z = 0.
  bool height_from_surface = false;
  SourceLocation height_from_where;
  Vec3 rpy = Vec3::Zero();  // rad, start orientation of the root link
  // machine.repeat_y: the model is one strip of a machine that repeats across every
  // repeat_y (m; 0: it does not); a bed periodic in y must be a whole number of strips wide.
  double repeat_y = 0.0;
  SourceLocation repeat_y_where;
  std::vector<DriveSpec> drives;
  std::vector<JointSpec> joints;
  std::vector<LoopSpec> loops;
  std::vector<ContactSpec> contacts;
  std::vector<PatternSpec> patterns;
  std::vector<NozzleSpec> nozzles;
  std::vector<ValveSetSpec> valves;
  HitchSpec hitch;
};

struct GroundSpec {
  double height = 0.0;       // m
  double friction = 0.8;     // 1, Coulomb coefficient against machine parts
  double restitution = 0.0;  // 1
};

// Still images during a run: DIR/frames/NNNNNN.png every `every` seconds.
struct FramesSpec {
  double every = 0.1;              // s
  int width = 1280;                // px
  int height = 720;                // px
  std::string camera = "follow";   // side, top, iso, follow, or "explicit" (eye/target below)
  Vec3 eye = Vec3::Zero();         // m (explicit camera)
  Vec3 target = Vec3::Zero();      // m (explicit camera)
  Vec3 up = Vec3::UnitZ();         // (explicit camera)
  double fov = 0.6108652;          // rad, vertical field of view (35 deg)
  std::string color = "material";  // particles: material, kind, layer, liquid, speed, bond
  SourceLocation color_where;
  std::optional<std::array<double, 2>> slab;  // m, cut-away: particles with lo <= n.c <= hi
  Vec3 slab_normal = Vec3::UnitY();
};

// A rolling part (roller, wheel) whose slip and sinkage are logged.
struct RollerSpec {
  std::string link;
  SourceLocation where;
  double radius = 0.0;  // m, rolling radius about the link's joint axis
};

// A box whose particles' mass is logged (`region.NAME.mass`), fixed in space or carried by
// a machine link (its coordinates then in the link's frame).
struct RegionSpec {
  std::string name;
  SourceLocation where;
  std::array<Vec3, 2> box{};  // m, lo and hi
  std::string link;           // "" = fixed in space
  SourceLocation link_where;
};

struct OutputSpec {
  std::vector<RollerSpec> rollers;
  std::vector<RegionSpec> regions;
  double snapshot_every = 0.0;  // s; > 0: DIR/snapshots/NNNNNN.tbed of the bed at this interval
  double log_every = 0.01;      // s
  SourceLocation log_every_where;
  double stats_from = 0.0;  // s: summary statistics cover the logged rows from this time on
  // m: a contact link closer than this to a side or end wall of the bin during the statistics
  // window is warned about; 0: 3 working depths to the end walls, 1 to the side walls
  // (couple/wall_clearance.h; the depth is how deep the link is below the surface).
  double wall_margin = 0.0;
  // Signals whose steadiness over the window is checked (warned when not steady); absent:
  // the drive torques and forces and the hitch draft and vertical force.
  std::optional<std::vector<std::pair<std::string, SourceLocation>>> steady_signals;
  int steady_batches = 10;  // batches per half of the window (post/steady.h)
  std::optional<FramesSpec> frames;
  // s; > 0: DIR/paraview/ holds the bed and the machine's meshes as a ParaView time series
  // at this interval (couple/paraview_probe.h).
  double paraview_every = 0.0;
  bool report = false;  // DIR/report.html at the end of the run (report/run_report.h)
  // s of simulated time between checkpoints (DIR/checkpoints/, couple/checkpoint.h);
  // kCheckpointAuto: as often as costs at most 2 % of the wall time; 0: none.
  double checkpoint_every = -1.0;
  static constexpr double kCheckpointAuto = -1.0;
};

struct SceneSpec {
  std::string file;
  std::string name;
  std::vector<Param> params;
  YAML::Node settings;  // the whole tree after overrides, for summary.json
  Vec3 gravity{0.0, 0.0, -9.81};
  TimeSpec time;
  std::optional<MachineSpec> machine;  // absent: a bed without a machine
  std::optional<BedSpec> bed;          // absent: a machine without soil
  std::optional<GroundSpec> ground;
  OutputSpec output;
  MetricsSpec metrics;  // what summary.json's `metrics` holds at the end
  // What the run should say but not refuse (summary.json `warnings`, and stderr).
  std::vector<std::string> warnings;
};

// Reads and validates a scene; throws InputError (file:line:col) on the first problem.
SceneSpec parse_scene(const Document& doc);
SceneSpec load_scene(const std::string& path, const std::vector<Override>& overrides = {});

}  // namespace tilth::scene

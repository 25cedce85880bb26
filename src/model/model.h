// Model: the scene compiled against its machine: indices instead of names, SI values
// checked against joint types. Built once, never changed during a run (DESIGN.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/bed_model.h"
#include "model/kinematics.h"
#include "model/link_pattern.h"
#include "model/machine.h"
#include "scene/spec.h"

namespace tilth::model {

struct Drive {
  std::string name;
  int joint = -1;           // index into Machine::joints
  double speed = 0.0;       // rad/s or m/s
  double max_effort = 0.0;  // N*m or N
  // On a shaft (DriveSpec::shaft_joints): held at its start angle + speed * t, not only at
  // the speed, so that the joints keep their phases; index into Model::shafts, or -1.
  int shaft = -1;
};

// A drive's shaft: its joints' drives (indices into Model::drives); logged as their sum.
struct Shaft {
  std::string name;
  std::vector<int> drives;
};

struct PassiveJoint {
  int joint = -1;
  double stiffness = 0.0;  // N*m/rad or N/m
  double damping = 0.0;    // N*m*s/rad or N*s/m (URDF damping unless the scene sets it)
  double rest = 0.0;       // rad or m
};

struct Loop {
  std::string name;
  LinkPoint a, b;
};

// A link whose meshes are a DEM wall of bed material `material`.
struct CoupledLink {
  int link = -1;      // index into Machine::links
  int material = -1;  // index into the bed's materials
};

// A nozzle on a link (scene machine.nozzles): where it sits, what it sprays, its valve.
struct NozzleModel {
  std::string name;
  SourceLocation where;                       // the scene's machine.nozzles.NAME
  int link = -1;                              // index into Machine::links
  Vec3 position = Vec3::Zero();               // m, link frame
  Vec3 direction = -Vec3::UnitZ();            // link frame, unit
  Vec3 fan_axis = Vec3::UnitY();              // link frame
  int window_joint = -1;                      // -1: always open
  double window_from = 0.0, window_to = 0.0;  // rad
  // A valve of machine.valves: open while the encoder on window_joint counts in
  // [count_from, count_to) of encoder_counts per turn; 0: the angle window above.
  int encoder_counts = 0;
  int count_from = 0, count_to = 0;
  std::string valve;
  dem::NozzleSpec spray;
};

struct Model {
  scene::SceneSpec scene;
  Machine machine;
  std::vector<Drive> drives;
  std::vector<Shaft> shafts;
  std::vector<PassiveJoint> passive;
  std::vector<Loop> loops;
  Iso3 root_start = Iso3::Identity();  // world pose of the root link at t = 0
  std::vector<double> q0;              // joint positions at t = 0 (URDF zero)
  std::vector<double> qdot0;           // joint velocities at t = 0, loop-consistent
  std::vector<double> loop_gap0;       // m, each loop's gap at t = 0

  std::optional<BedModel> bed;  // the granular bed, when the scene has one
  std::vector<CoupledLink> coupled;
  // machine.patterns: the links each made (copies appended to machine.links).
  std::vector<PatternLinks> patterns;
  std::vector<NozzleModel> nozzles;
  // Per bed stream (bed->streams): the machine link it moves with, -1 for a fixed stream.
  std::vector<int> stream_links;
  // Per bed.clamps entry: the machine link that holds it, -1 for a clamp fixed in space.
  std::vector<int> clamp_links;
  std::vector<int> roller_links;  // URDF link of each scene output.rollers entry
  std::vector<int> region_links;  // link carrying each output.regions box, -1: fixed in space

  bool has_machine() const { return scene.machine.has_value(); }
  long mbd_steps() const;
  // The finest step: the DEM's when there is a bed, else Bullet's (s), and how many of them
  // reach scene.time.end.
  double base_dt() const;
  long base_steps() const;  // steps to reach scene.time.end
};

// Checks every name and unit the scene gives against the machine and builds the Model;
// throws InputError pointing into the scene (or URDF).
Model compile(const scene::SceneSpec& scene);

}  // namespace tilth::model

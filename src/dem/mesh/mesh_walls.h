// Moving triangle-mesh walls in the DEM step: each MeshBody is a MeshWall (geometry and
// pose/twist, src/dem/mesh) with a material, contact history and the wrench of the step.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/vec.h"
#include "dem/mesh/mesh_contact.h"
#include "dem/mesh/mesh_wall.h"
#include "dem/mesh/wrench.h"
#include "dem/model.h"
#include "dem/state.h"

namespace tilth::dem {

struct MeshBody {
  MeshWall wall;                        // set_motion() before every step
  std::string label;                    // what the mesh is, for messages (e.g. "link 'tine'")
  int material = 0;                     // index into Model::materials
  Vec3 torque_point = Vec3::Zero();     // m, world: the wrench's torque is about this point
  Wrench wrench;                        // N, N m: all particles on this mesh, last step
  std::size_t contacts = 0;             // contacts in the last step
  std::vector<std::uint32_t> touching;  // particles (indices) in contact in the last step
  double liquid = 0.0;  // kg, liquid held as a film (with bed.liquid: dem/liquid/liquid_parts.h)
  // Tangential history of open contacts, keyed (particle id << 32 | feature key), sorted.
  struct History {
    std::uint64_t key;
    double s[3];  // m
  };
  std::vector<History> history, next;
  // Contacts held past a face (overlap beyond R, mesh_contact.h "Held patches") over the
  // run: particle-steps, and the deepest overlap d / R with its time.
  std::uint64_t held_steps = 0;
  double held_deepest = 0.0, held_deepest_time = 0.0;  // -, s
};

struct MeshWalls {
  std::vector<MeshBody> bodies;
  // Work buffers (grow, never shrink; one query scratch and contact buffer per thread).
  struct PerThread {
    MeshQueryScratch scratch;
    std::vector<MeshContact> buffer = std::vector<MeshContact>(16);
    std::vector<MeshBody::History> next;  // new history entries found by this thread
    std::vector<std::uint32_t> held;      // the patches one particle touched last step
  };
  std::vector<PerThread> threads;
  std::vector<std::uint32_t> candidates;  // particles in a mesh's bounding box
  std::vector<double> image_y;            // m, y of each candidate's image (periodic.h)
  // Per candidate: force on the mesh (3), torque about torque_point (3), contacts (1).
  std::vector<double> sums;

  // Adds a mesh wall of `material`; reference_in_mesh as in MeshWall. Returns its index.
  std::size_t add(std::shared_ptr<const TriangleMesh> mesh, int material,
                  const Vec3& reference_in_mesh = Vec3::Zero(), std::string label = {});
};

// Limits of a sphere-mesh contact. The mesh query sees a sphere in front of a face, and
// holds one whose centre crossed a face it (or an edge or corner around it) touched in the
// last step while the centre is less than R behind the face (mesh_contact.h "Held
// patches"): past d = 2 R, or sooner where the face ends, it silently goes through the part.
// kMeshOverlapLimit: largest d / (2 R) accepted. kMeshCrossingLimit: largest
// (d + v_n dt) / (2 R) accepted, the overlap one step on at the present approach speed v_n.
inline constexpr double kMeshOverlapLimit = 0.9;
inline constexpr double kMeshCrossingLimit = 1.0;
// kMeshSweepLimit: largest |v_t| dt / R accepted (v_t: the sliding part of the relative
// velocity at the contact), how far the part's surface moves past the particle in one step.
// Why: a 2000 r/min rotor at 2.5e-4 s slides a whole radius per step; at 0.26 radius per
// step its torque came out 85 % low (scenes/studies/rotor_time_step.yaml, docs/trade-off.md).
inline constexpr double kMeshSweepLimit = 0.5;
// Above this sweep the run warns: that rotor's torque was 14 % low at 0.045 radius per step,
// within 2 % at 0.022.
inline constexpr double kMeshSweepWarn = 0.03;

// The riskiest sphere-mesh contact of a step (the one nearest a limit above), and the
// deepest overlap of all: enough to say which particle met which part where, when a limit
// stops the run.
struct MeshOverlap {
  double deepest = 0.0;            // -, largest d / (2 R) of the step, any contact
  double risk = 0.0;               // -, max of fraction, ahead and sweep over their limits
  double fraction = 0.0;           // -, d / (2 R) of the riskiest contact
  double ahead = 0.0;              // -, its (d + v_n dt) / (2 R)
  std::uint32_t particle = kNone;  // its particle (index into the State), kNone: none
  std::size_t body = 0;            // index into MeshWalls::bodies
  Vec3 point = Vec3::Zero();       // m, world: contact point (middle of the overlap)
  double approach = 0.0;           // m/s, normal speed v_n of the sphere into the part
  double sweep = 0.0;              // -, its |v_t| dt / R (v_t: the sliding relative velocity)
  double speed = 0.0;              // m/s, its |v_t|
  double max_sweep = 0.0;          // -, largest |v_t| dt / R of the step, any contact
  double max_sweep_speed = 0.0;    // m/s, the |v_t| of that contact
  std::uint64_t held = 0;          // contacts of the step held past a face
  double held_deepest = 0.0;       // -, their deepest d / R
  bool exceeded() const { return risk > 1.0; }
};

// Forces of all mesh walls on the particles (added to State::f*, t*) and the wrench of
// each mesh; returns the riskiest contact. Called by dem::step.
MeshOverlap mesh_forces(const Model& model, State& state, MeshWalls& meshes);

}  // namespace tilth::dem

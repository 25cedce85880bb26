// Why a DEM step stopped: the deepest contacts of a force pass, and the diagnoses that turn
// an overlap or speed past its bound into a NumericalError naming the particle, the part,
// the likely cause and what to change (docs/reliability.md).
#pragma once

#include <cstdint>

#include "dem/mesh/mesh_walls.h"
#include "dem/model.h"
#include "dem/state.h"

namespace tilth::dem {

// Deepest sphere-sphere contact seen by a force pass when it exceeded the overlap bound
// (named in the error message).
struct Worst {
  double ov = -1.0;                    // -, d / (R_i + R_j)
  std::uint32_t a = kNone, b = kNone;  // particle ids
};

// Where a pass stands: overlap, worst contact, and (fused kick) displacement and trouble.
struct PassResult {
  double max_ov = 0.0;  // -, largest overlap fraction (pairs and planes)
  MeshOverlap mesh;     // riskiest contact against a mesh wall (mesh/mesh_walls.h)
  Worst worst;
  double disp2 = 0.0;  // m^2, largest squared displacement since the build (fused kick)
  int bad = 0;         // speed / NaN flag of the fused kick
};

// Throws the diagnosis of a pass whose overlap (pairs, planes or a mesh wall) passed its
// bound: the wall sweep, a mesh overlap or crossing, the bed's own weight, or the time step.
[[noreturn]] void overlap_failure(const Model& model, const State& s, const PassResult& r,
                                  const MeshWalls* meshes);

// Throws the diagnosis of a particle with a non-finite state or a speed past the bound.
[[noreturn]] void speed_failure(const Model& model, const State& s);

}  // namespace tilth::dem

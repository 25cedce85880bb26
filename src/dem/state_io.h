// The binary form of everything a DEM run changes, for checkpoints (couple/checkpoint.h):
// the particles with every optional field, the neighbour lists with their contact history,
// the clumps, the bonds, and the mesh walls' contact history. Read back, the next step is
// bit for bit the step the run would have taken (tests/app/resume_test.cpp). Scratch that a
// step rebuilds before reading it is not saved.
#pragma once

#include "core/byte_io.h"
#include "dem/bonds/bonds.h"
#include "dem/mesh/mesh_walls.h"
#include "dem/state.h"

namespace tilth::dem {

void write_state(ByteWriter& out, const State& state);
// Replaces `state`; throws InputError on a truncated or inconsistent record.
void read_state(ByteReader& in, State& state);

void write_bonds(ByteWriter& out, const Bonds& bonds);
void read_bonds(ByteReader& in, Bonds& bonds, const State& state);

// The walls' changing part: contact history, last wrench and contacts, liquid film. The
// meshes themselves and their poses come from the scene and the machine.
void write_mesh_walls(ByteWriter& out, const MeshWalls& walls);
void read_mesh_walls(ByteReader& in, MeshWalls& walls, const State& state);

}  // namespace tilth::dem

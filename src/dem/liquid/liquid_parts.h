// dem/liquid/liquid_parts: liquid that meets a machine part (a mesh wall). SPEC M1 moves
// liquid only between particles; a droplet that hits a part is caught by it (its liquid
// becomes the part's film) and the film is wiped off onto the solids that touch the part.
// Liquid mass is conserved: what leaves one holder enters another (docs/physics.md,
// "Liquid on machine parts").
#pragma once

#include "dem/mesh/mesh_walls.h"
#include "dem/model.h"
#include "dem/state.h"

namespace tilth::dem {

// One step, after the forces of the current positions (MeshBody::touching is this step's):
// - a liquid particle touching a part gives it all its liquid at once and is spent (removed
//   by the next neighbour rebuild, counted in State::spent). Why at once and not at SPEC's
//   absorption rate: with the agent's G = 1e4 Pa a droplet at 5 m/s sinks past its own
//   radius into steel (Hertz: d/R = 1.4) within the 1 ms t_a needs (a face holds it there,
//   mesh_contact.h, but its force is Hertz's far past its range); its restitution against
//   anything, 0.01, says it does not rebound.
// - the film gives dt / t_a of itself per step (SPEC's absorption constant) to the solid
//   particles touching the part, in equal shares, each up to saturation; what they cannot
//   take stays on the part. The liquid arrives with the part's velocity at the particle.
void exchange_liquid_with_parts(const Model& model, State& s, MeshWalls& meshes);

// kg, liquid held as films on all the parts.
double liquid_on_parts(const MeshWalls& meshes);

}  // namespace tilth::dem

// tilth's public C++ API (docs/api.md): the one header an outside program includes.
//   tilth::Scene scene("scenes/tine_draft.yaml", {{"depth", "50 mm"}});
//   tilth::Simulation sim = scene.simulation();
//   sim.advance(0.5);
//   double draft = sim.machine().draft();
#pragma once

#include "tilth/errors.h"
#include "tilth/scene.h"
#include "tilth/simulation.h"

namespace tilth {

// The library's version, e.g. "0.1.0" (checkpoints resume only with the same one).
const char* version();

}  // namespace tilth

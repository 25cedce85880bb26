// Reads the bonded-particle parts of a bed: bed.tube (a hollow tube of spheres, the straw
// of SPEC M3) and bed.bonds (which particles are bonded, with what law).
#pragma once

#include "scene/bed_spec.h"
#include "scene/reader.h"

namespace tilth::scene {

TubeSpec read_tube(Reader r);
BondsSpec read_bonds(Reader r);

}  // namespace tilth::scene

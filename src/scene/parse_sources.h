// Reads particle sources: bed.sources.NAME (streams) and machine.nozzles.NAME.
#pragma once

#include <string>

#include "scene/bed_spec.h"
#include "scene/reader.h"
#include "scene/spec.h"

namespace tilth::scene {

SourceSpec read_source(const std::string& name, Reader r);
NozzleSpec read_nozzle(const std::string& name, Reader r);
// machine.valves.SET; refuses windows that do not tile the encoder's turn.
ValveSetSpec read_valve_set(const std::string& name, Reader r);

}  // namespace tilth::scene

// Reads the rigid-clump parts of a bed: bed.templates (clump shapes) and bed.strew (clumps
// laid on the bed's surface when it is prepared).
#pragma once

#include "scene/bed_spec.h"
#include "scene/reader.h"

namespace tilth::scene {

TemplateSpec read_template(const std::string& name, Reader r);
StrewSpec read_strew(const std::string& name, Reader r);

}  // namespace tilth::scene

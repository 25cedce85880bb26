// Reads the scene's metrics: section (scene/metrics_spec.h), checked against its bed.
#pragma once

#include "scene/reader.h"
#include "scene/spec.h"

namespace tilth::scene {

// Throws InputError (file:line:col) when a metric does not fit the bed (no liquid, a
// sampling space outside the bin, a material the bed does not have).
MetricsSpec read_metrics(Reader r, const std::optional<BedSpec>& bed);

}  // namespace tilth::scene

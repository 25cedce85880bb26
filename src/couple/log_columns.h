// couple/log_columns: the columns of a run's log.csv, from the model alone (the Simulation
// writes them; the program checks scene keys that name them before anything is written).
#pragma once

#include <string>
#include <vector>

#include "model/model.h"

namespace tilth::couple {

// "t" first, then the machine's joints, drives, hitch, loops and contact links' soil forces,
// the rollers, the bed, the liquid, the bonds and the sources (docs/scene-format.md, log.csv).
std::vector<std::string> log_columns(const model::Model& model);

// output.steady.signals and metrics.peaks must name columns of the log: throws InputError
// at the first that does not.
void check_signal_names(const model::Model& model);

}  // namespace tilth::couple

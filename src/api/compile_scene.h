// A scene file and its overrides as the model a run uses: read, checked, compiled. One
// place for what "loading a scene" means, for the public Scene and the program's commands
// that still work on the internals (tilth check, tilth prepare).
#pragma once

#include <string>
#include <vector>

#include "model/model.h"
#include "scene/document.h"

namespace tilth::api {

// Throws InputError with file:line:column on anything that cannot be used.
model::Model compile_scene(const std::string& path, const std::vector<scene::Override>& overrides);

}  // namespace tilth::api

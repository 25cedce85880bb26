// Loads STL (or any format assimp reads) into a TriangleMesh with shared vertices.
#pragma once

#include <string>

#include "core/vec.h"
#include "model/machine.h"

namespace tilth::model {

// `scale` per axis (STL has no units: the URDF scale turns mm into m). Throws InputError
// naming the file (and `referenced_from`, the URDF place that named it) on failure.
TriangleMesh load_mesh(const std::string& path, const Vec3& scale,
                       const SourceLocation& referenced_from);

}  // namespace tilth::model

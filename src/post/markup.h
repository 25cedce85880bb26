// Text for XML and HTML: element content and attribute values (names from scenes and
// URDF files, paths, messages).
#pragma once

#include <string>

namespace tilth::post {

// &, <, > and " as entities; everything else as is.
std::string escape_markup(const std::string& text);

}  // namespace tilth::post

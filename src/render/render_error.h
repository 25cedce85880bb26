// The one exception type of the renderer: no GL context, a shader that does not compile,
// an image size OSMesa cannot hold, or a GL error while drawing.
#pragma once

#include <stdexcept>

namespace tilth::render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tilth::render

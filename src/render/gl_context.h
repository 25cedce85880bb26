// Internal to tilth_render: the OSMesa GL 4.5 core context (no X display) that renders
// into a caller-owned RGBA8 buffer, and shader compilation with readable errors.
#pragma once

// Why osmesa.h alone: it includes GL/gl.h, which includes GL/glext.h; with
// GL_GLEXT_PROTOTYPES (set for this library only) that declares the GL 2+ entry points.
#include <GL/osmesa.h>

#include <cstdint>
#include <string>

#include "render/render_error.h"

namespace tilth::render {

class GlContext {
 public:
  GlContext();  // creates a core-profile context; throws RenderError
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes the context current on this thread, drawing into `rgba` (4*w*h bytes, rows
  // bottom first). Throws RenderError if the size exceeds OSMesa's limits.
  void make_current(std::uint8_t* rgba, int w, int h);

  const std::string& version() const { return version_; }    // GL_VERSION
  const std::string& renderer() const { return renderer_; }  // GL_RENDERER
  float max_point_size() const { return max_point_size_; }   // px

 private:
  OSMesaContext ctx_ = nullptr;
  std::uint8_t dummy_[4] = {0, 0, 0, 0};
  std::string version_;
  std::string renderer_;
  float max_point_size_ = 1.0f;
};

// Compiles and links a vertex + fragment program; throws RenderError with the log.
GLuint compile_program(const char* vertex_src, const char* fragment_src, const char* name);

// Throws RenderError naming `what` if glGetError reports an error.
void check_gl(const char* what);

}  // namespace tilth::render

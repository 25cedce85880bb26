// OSMesa context creation (OSMesaCreateContextAttribs, GL core profile; measured facts in
// shared/STACK.md) and GLSL program compilation.
#include "render/gl_context.h"

#include <cstdio>
#include <string>
#include <vector>

namespace tilth::render {

namespace {

std::string gl_string(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s != nullptr ? std::string(s) : std::string();
}

GLuint compile_shader(GLenum type, const char* src, const char* name) {
  const GLuint sh = glCreateShader(type);
  glShaderSource(sh, 1, &src, nullptr);
  glCompileShader(sh);
  GLint ok = GL_FALSE;
  glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint len = 0;
    glGetShaderiv(sh, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<std::size_t>(len > 0 ? len : 1) + 1, '\0');
    glGetShaderInfoLog(sh, len, nullptr, log.data());
    glDeleteShader(sh);
    throw RenderError(std::string("render: ") + name +
                      (type == GL_VERTEX_SHADER ? " vertex" : " fragment") +
                      " shader does not compile: " + log.data());
  }
  return sh;
}

}  // namespace

GlContext::GlContext() {
  // Why a 3.3 core request: OSMesa (llvmpipe) then returns its highest core version, 4.5.
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (ctx_ == nullptr)
    throw RenderError(
        "render: OSMesaCreateContextAttribs failed to create a GL 3.3+ core context "
        "(is Mesa's libOSMesa with llvmpipe installed?)");
  make_current(dummy_, 1, 1);
  version_ = gl_string(GL_VERSION);
  renderer_ = gl_string(GL_RENDERER);
  int major = 0, minor = 0;
  if (version_.empty() || std::sscanf(version_.c_str(), "%d.%d", &major, &minor) != 2 ||
      major * 10 + minor < 33) {
    OSMesaDestroyContext(ctx_);
    ctx_ = nullptr;
    throw RenderError("render: OSMesa context has GL_VERSION '" + version_ +
                      "', need 3.3+ core (was libGL linked as well as libOSMesa?)");
  }
  GLfloat range[2] = {1.0f, 1.0f};
  glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, range);
  max_point_size_ = range[1];
}

GlContext::~GlContext() {
  if (ctx_ != nullptr) OSMesaDestroyContext(ctx_);
}

void GlContext::make_current(std::uint8_t* rgba, int w, int h) {
  GLint max_w = 0, max_h = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_w);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_h);
  if (w <= 0 || h <= 0 || (max_w > 0 && w > max_w) || (max_h > 0 && h > max_h))
    throw RenderError("render: image size " + std::to_string(w) + "x" + std::to_string(h) +
                      " is outside 1x1.." + std::to_string(max_w) + "x" + std::to_string(max_h));
  if (OSMesaMakeCurrent(ctx_, rgba, GL_UNSIGNED_BYTE, w, h) != GL_TRUE)
    throw RenderError("render: OSMesaMakeCurrent failed for " + std::to_string(w) + "x" +
                      std::to_string(h));
}

GLuint compile_program(const char* vertex_src, const char* fragment_src, const char* name) {
  const GLuint vs = compile_shader(GL_VERTEX_SHADER, vertex_src, name);
  GLuint fs = 0;
  try {
    fs = compile_shader(GL_FRAGMENT_SHADER, fragment_src, name);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  const GLuint prog = glCreateProgram();
  glAttachShader(prog, vs);
  glAttachShader(prog, fs);
  glLinkProgram(prog);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(prog, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint len = 0;
    glGetProgramiv(prog, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<std::size_t>(len > 0 ? len : 1) + 1, '\0');
    glGetProgramInfoLog(prog, len, nullptr, log.data());
    glDeleteProgram(prog);
    throw RenderError(std::string("render: ") + name + " program does not link: " + log.data());
  }
  return prog;
}

void check_gl(const char* what) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04x", e);
    throw RenderError(std::string("render: GL error ") + buf + " in " + what);
  }
}

}  // namespace tilth::render

// The off-screen renderer's public API: a Frame (spheres, posed meshes, box outlines,
// camera, cut-away slab, overlay text and colour bar) rendered by a Renderer into an Image
// or a PNG file. Inputs are neutral spans and structs, so any module can fill them.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/vec.h"
#include "render/camera.h"
#include "render/colour_map.h"
#include "render/image.h"
#include "render/render_error.h"

namespace tilth::render {

// Spheres (particles, clump members) as non-owning spans; the data must outlive render().
// Colour: per-sphere `rgb` if given; else `scalar` through `map`; else `colour`.
struct SphereSet {
  std::span<const double> x;       // m, centre x (n)
  std::span<const double> y;       // m, centre y (n)
  std::span<const double> z;       // m, centre z (n)
  std::span<const double> radius;  // m (n), or one value for every sphere (1)
  std::span<const Rgb8> rgb;       // per-sphere colour (n) or empty
  std::span<const double> scalar;  // per-sphere value (n) or empty, e.g. speed m/s
  ColourMap map = ColourMap::viridis;
  double scalar_min = 0.0;  // colour range; scalar_min >= scalar_max: taken from the data
  double scalar_max = 0.0;
  Rgb8 colour{190, 150, 105};               // used when neither rgb nor scalar is given
  std::string label;                        // colour-bar title, e.g. "speed [m/s]"
  std::vector<std::string> category_names;  // legend for ColourMap::categorical
  bool use_slab = true;                     // false: the frame's slab does not cut this set
};

// A triangle mesh (a machine link) in its local frame, drawn at `pose` (local -> world).
struct MeshInstance {
  std::span<const Vec3> vertices;                 // m, local frame (nv)
  std::span<const std::array<int, 3>> triangles;  // vertex indices (nt)
  Iso3 pose = Iso3::Identity();
  Rgb8 colour{150, 155, 165};
  bool translucent = false;
  double alpha = 0.35;  // opacity when translucent
};

// A box's 12 edges as lines (e.g. the soil bin's walls), optionally translucent faces.
struct BoxOutline {
  Vec3 lo = Vec3::Zero();  // m, box frame
  Vec3 hi = Vec3::Zero();  // m, box frame
  Iso3 pose = Iso3::Identity();
  Rgb8 colour{40, 40, 40};
  double face_alpha = 0.0;  // > 0: also draw the faces with this opacity
};

// Cut-away: only spheres whose centre c satisfies lo <= n.c <= hi are drawn (n is
// normalised here), e.g. normal (0,1,0), lo/hi = -0.02/0.02 m for a slice along travel x.
struct Slab {
  Vec3 normal{0.0, 1.0, 0.0};
  double lo = -std::numeric_limits<double>::infinity();  // m
  double hi = std::numeric_limits<double>::infinity();   // m
};

struct Overlay {
  std::string text;        // top-left, one line per '\n', e.g. "t = 1.250 s"
  bool colour_bar = true;  // bar (or legend) for the first sphere set coloured by scalar
  int scale = 0;           // font pixel size; 0: about height / 300
};

struct Frame {
  int width = 1280;  // px
  int height = 720;  // px
  Camera camera;
  Rgb8 background{235, 235, 235};
  std::vector<SphereSet> spheres;
  std::vector<MeshInstance> meshes;
  std::vector<BoxOutline> boxes;
  std::optional<Slab> slab;
  Overlay overlay;
};

// What the last render did and where its time went (s, wall clock).
struct RenderStats {
  std::size_t spheres_in = 0;     // spheres in all sets
  std::size_t spheres_drawn = 0;  // after slab and view culling
  std::size_t sprites = 0;        // drawn as point sprites
  std::size_t quads = 0;          // drawn as instanced billboards (large or at the border)
  std::size_t triangles = 0;      // mesh and face triangles
  double prepare_s = 0.0;         // CPU: cull, classify, colour, eye-space transform
  double gl_s = 0.0;              // upload, draw, glFinish
  double image_s = 0.0;           // flip into the Image and draw the overlay
};

// Bounding box of everything in the frame (spheres with radii, boxes, posed meshes),
// for camera_preset(); an empty frame gives a unit box at the origin.
Aabb content_bounds(const Frame& frame);

// "t = 1.250 s" (three decimals).
std::string time_label(double t_s);

// Owns one OSMesa context (created once, reused for every frame, shaders compiled once).
// Use one Renderer from one thread at a time. Needs no X display.
class Renderer {
 public:
  Renderer();  // throws RenderError if no GL 3.3+ core context can be made
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders the frame; the image is frame.width x frame.height, row 0 at the top.
  Image render(const Frame& frame);
  // render() then write_png() (atomic: temporary file, then rename).
  void render_png(const Frame& frame, const std::filesystem::path& path, int compression_level = 2);

  const RenderStats& last_stats() const;
  std::string gl_info() const;   // "GL_VERSION | GL_RENDERER"
  float max_point_size() const;  // px, sprites larger than this become billboards

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tilth::render

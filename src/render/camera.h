// Cameras for the off-screen renderer: presets (side, top, iso, follow) fitted to a
// bounding box, or an explicit eye/target/up/fov; view and projection matrices.
#pragma once

#include <Eigen/Core>

#include "core/vec.h"

namespace tilth::render {

// Axis-aligned box in world coordinates (m).
struct Aabb {
  Vec3 lo = Vec3::Zero();  // m
  Vec3 hi = Vec3::Zero();  // m
  Vec3 centre() const { return 0.5 * (lo + hi); }
  Vec3 size() const { return hi - lo; }
};

struct Camera {
  Vec3 eye{0.0, -5.0, 1.0};    // m
  Vec3 target{0.0, 0.0, 0.0};  // m, the point looked at (image centre)
  Vec3 up{0.0, 0.0, 1.0};      // world direction that is up in the image
  double fov_y_deg = 35.0;     // vertical field of view (perspective)
  bool orthographic = false;
  double ortho_height = 1.0;  // m, visible height of the image (orthographic)
  // Clip planes; <= 0 means "fit to the drawn content" (recommended).
  double near_m = 0.0;
  double far_m = 0.0;
};

enum class CameraPreset { side, top, iso, follow };

// World axes used by the presets: travel (x by default) and up (z by default).
struct PresetAxes {
  Vec3 travel{1.0, 0.0, 0.0};
  Vec3 up{0.0, 0.0, 1.0};
};

// A preset camera that frames `box` at the given aspect (width/height).
// side: looks across travel (from -lateral), top: looks down, iso: from behind-left-above.
// follow: looks at `follow_target` from behind-left-above at a distance that frames a box
// of size `box.size()` around it, so a moving machine stays in the same place in the image.
Camera camera_preset(CameraPreset preset, const Aabb& box, double aspect,
                     const Vec3& follow_target = Vec3::Zero(), const PresetAxes& axes = {},
                     double fov_y_deg = 35.0);

// Parses "side", "top", "iso", "follow"; throws std::invalid_argument otherwise.
CameraPreset parse_camera_preset(const char* name);

// Right-handed look-at view matrix (world -> eye; the eye looks along -z).
Eigen::Matrix4d view_matrix(const Camera& cam);

// OpenGL projection (eye -> clip) for the camera with the given clip planes.
Eigen::Matrix4d projection_matrix(const Camera& cam, double aspect, double near_m, double far_m);

}  // namespace tilth::render

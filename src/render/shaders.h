// Internal to tilth_render: GLSL 4.50 sources. Spheres are ray-cast impostors (exact
// ray-sphere hit per pixel, depth written from the hit point); meshes are flat-shaded.
#pragma once

namespace tilth::render::glsl {

// Per-sphere attributes: centre in eye space and radius (m), colour (normalised bytes).
// Point sprites: the sprite's half-size bounds the far radial extent of the perspective
// silhouette, f * sin(a) / (cos(t + a) * cos(t)), with a the sphere's angular radius and t
// its angle off the view axis (the farthest silhouette point from the projected centre).
inline constexpr const char* kSpriteVertex = R"(#version 450 core
layout(location = 0) in vec4 a_sphere;
layout(location = 1) in vec4 a_colour;
uniform mat4 u_proj;
uniform float u_fpx;
uniform int u_ortho;
flat out vec3 v_centre;
flat out float v_radius;
flat out vec3 v_colour;
flat out int v_tiny;
void main() {
  vec3 c = a_sphere.xyz;
  float r = a_sphere.w;
  // The vertex sits on the eye ray through the centre at depth (-z) depth - r, the least
  // depth of any point of the sphere: every hit lies deeper, so the fragment depth only
  // grows (layout depth_greater then holds and lets the rasteriser test early).
  vec3 front = u_ortho == 1 ? c + vec3(0.0, 0.0, r) : c * ((-c.z - r) / -c.z);
  gl_Position = u_proj * vec4(front, 1.0);
  float half_px;
  if (u_ortho == 1) {
    half_px = r * u_fpx;
  } else {
    float len = length(c);
    float sa = r / len;
    float ct = -c.z / len;
    float st = sqrt(max(1.0 - ct * ct, 0.0));
    float ca = sqrt(max(1.0 - sa * sa, 0.0));
    half_px = u_fpx * sa / max((ct * ca - st * sa) * ct, 1e-6);
  }
  // Pixels are generated where their centre lies in the square; 0.5 px covers rounding.
  gl_PointSize = 2.0 * half_px + 0.5;
  v_tiny = half_px < 1.5 ? 1 : 0;
  v_centre = c;
  v_radius = r;
  v_colour = a_colour.rgb;
}
)";

// Instanced billboard (4 vertices, triangle strip) for spheres too large for a sprite or
// near the image border: a square perpendicular to the eye ray, in the plane through the
// sphere's nearest point, with half-size the tangent cone's radius there.
inline constexpr const char* kQuadVertex = R"(#version 450 core
layout(location = 0) in vec4 a_sphere;
layout(location = 1) in vec4 a_colour;
uniform mat4 u_proj;
uniform int u_ortho;
flat out vec3 v_centre;
flat out float v_radius;
flat out vec3 v_colour;
flat out int v_tiny;
void main() {
  vec3 c = a_sphere.xyz;
  float r = a_sphere.w;
  vec2 corner = vec2((gl_VertexID & 1) == 1 ? 1.0 : -1.0, (gl_VertexID & 2) == 2 ? 1.0 : -1.0);
  vec3 w = u_ortho == 1 ? vec3(0.0, 0.0, 1.0) : -normalize(c);
  vec3 helper = abs(w.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 u = normalize(cross(helper, w));
  vec3 v = cross(w, u);
  // In the plane through the nearest point (distance d - r) the cone's radius is
  // r * (d - r) / sqrt(d^2 - r^2); the whole sphere lies behind that plane.
  float d = length(c);
  float h = u_ortho == 1 ? r : r * (d - r) / sqrt(max(d * d - r * r, 1e-12));
  vec3 p = c + r * w + 1.02 * h * (corner.x * u + corner.y * v);
  gl_Position = u_proj * vec4(p, 1.0);
  v_centre = c;
  v_radius = r;
  v_colour = a_colour.rgb;
  v_tiny = 0;
}
)";

// Shared lighting: key light from the upper right of the view, ambient, a little specular.
#define TILTH_GLSL_SHADE                                             \
  "vec3 shade(vec3 base, vec3 n, vec3 view) {\n"                     \
  "  vec3 l = normalize(vec3(0.35, 0.55, 0.75));\n"                  \
  "  float diff = max(dot(n, l), 0.0);\n"                            \
  "  float spec = pow(max(dot(reflect(-l, n), view), 0.0), 32.0);\n" \
  "  return base * (0.3 + 0.7 * diff) + vec3(0.2 * spec);\n"         \
  "}\n"

// Ray from the eye through this pixel (ortho: parallel rays), hit with the sphere.
// Why the cross-product form: b^2 - c loses the radius to rounding at large distances.
inline constexpr const char* kSphereFragment = "#version 450 core\n" TILTH_GLSL_SHADE R"(
flat in vec3 v_centre;
flat in float v_radius;
flat in vec3 v_colour;
flat in int v_tiny;
uniform mat4 u_proj;
uniform vec2 u_viewport;
uniform int u_ortho;
layout(depth_greater) out float gl_FragDepth;
out vec4 frag_colour;
void main() {
  vec2 ndc = gl_FragCoord.xy / u_viewport * 2.0 - 1.0;
  vec3 o;
  vec3 d;
  if (u_ortho == 1) {
    o = vec3((ndc.x - u_proj[3][0]) / u_proj[0][0], (ndc.y - u_proj[3][1]) / u_proj[1][1], 0.0);
    d = vec3(0.0, 0.0, -1.0);
  } else {
    o = vec3(0.0);
    d = normalize(vec3(ndc.x / u_proj[0][0], ndc.y / u_proj[1][1], -1.0));
  }
  vec3 q = v_centre - o;
  float tc = dot(q, d);
  vec3 perp = q - tc * d;
  float disc = v_radius * v_radius - dot(perp, perp);
  if (disc < 0.0) {
    // Why: a sphere under ~3 px could fall between pixel centres and vanish.
    if (v_tiny == 0) discard;
    disc = 0.0;
  }
  float t = tc - sqrt(disc);
  vec3 p = o + t * d;
  vec3 n = normalize(p - v_centre);
  vec4 clip = u_proj * vec4(p, 1.0);
  gl_FragDepth = 0.5 * (clip.z / clip.w) + 0.5;
  frag_colour = vec4(shade(v_colour, n, -d), 1.0);
}
)";

// Mesh and line vertices arrive in eye space (posed and transformed on the CPU in double).
inline constexpr const char* kMeshVertex = R"(#version 450 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_proj;
out vec3 v_pos;
void main() {
  v_pos = a_pos;
  gl_Position = u_proj * vec4(a_pos, 1.0);
}
)";

// Flat shading from the screen-space derivatives of the eye-space position; two-sided.
inline constexpr const char* kMeshFragment = "#version 450 core\n" TILTH_GLSL_SHADE R"(
in vec3 v_pos;
uniform vec4 u_colour;
uniform int u_unlit;
uniform int u_ortho;
out vec4 frag_colour;
void main() {
  if (u_unlit == 1) {
    frag_colour = u_colour;
    return;
  }
  vec3 n = normalize(cross(dFdx(v_pos), dFdy(v_pos)));
  vec3 view = u_ortho == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-v_pos);
  if (dot(n, view) < 0.0) n = -n;
  frag_colour = vec4(shade(u_colour.rgb, n, view), u_colour.a);
}
)";

#undef TILTH_GLSL_SHADE

}  // namespace tilth::render::glsl

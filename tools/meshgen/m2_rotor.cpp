// The M2 device's meshes and URDF: the rotor (tube and blades) and the frame (fertilising
// shovels with their tubes, the levelling board and the bar that carries them).
#include "m2_rotor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace tilth::meshgen {

namespace {

constexpr double kDeg = kPi / 180.0;
const std::string kMeshDir = "meshes/m2_rotor/";
constexpr double kRootInTube = 2.0;    // mm, the blades reach this far into the tube's wall
constexpr double kTubeWall = 6.0;      // mm, the rotor tube's wall (assumed)
constexpr double kTubeWallFert = 2.0;  // mm, the fertiliser tube's wall (assumed)
// mm, how far the strip's parts run past its seams: more than the reach of any particle of
// the M2 bed (12 mm straw spheres and their skin), and room for the neighbours' blades whose
// front parts reach across (the widest, 65 mm).
constexpr double kStripMargin = 70.0;

// A point at radius r (mm) and angle a (rad, in the rotor's turning sense from straight
// down): the up-cut rotor turns about -y, so a grows from -z towards +x.
Vec3 at(double r, double a, double y) { return Vec3(r * std::sin(a), y, -r * std::cos(a)); }

// One blade: the plate, swept through stations from the tube out to the tip (its edge
// leading, the double bevel to the full plate behind it), and, for a curved blade, the front
// part swept along y from the plate's face.
void add_blade(TriMesh& m, const BladeShape& b, const BladePlace& p, double r_root) {
  // Why this bevel: a double bevel from `edge` to `thick` with edge_angle between its faces.
  const double bevel = 0.5 * (b.thick - b.edge) / std::tan(0.5 * b.edge_angle_deg * kDeg);
  const double phase = p.phase_deg * kDeg;
  // Stations: the radial shank needs few (its edge is straight); the spiral one per 3 deg
  // of its turn (chords within 0.1 mm of the curve at 310 mm, against 8 mm soil spheres).
  std::vector<double> radii;
  const int n_shank = 3;
  const int n_spiral =
      std::max(3, static_cast<int>(std::ceil(blade_edge_lag(b, b.rho_b) / (3.0 * kDeg))));
  for (int i = 0; i < n_shank; ++i) radii.push_back(r_root + (b.rho_a - r_root) * i / n_shank);
  for (int i = 0; i <= n_spiral; ++i) radii.push_back(b.rho_a + (b.rho_b - b.rho_a) * i / n_spiral);
  std::vector<std::vector<Vec3>> plate;
  const double e = 0.5 * b.edge, t = 0.5 * b.thick;
  for (double r : radii) {
    const double lead = phase - blade_edge_lag(b, r);
    const double bev = lead - bevel / r, trail = lead - b.plate_width / r;
    plate.push_back({at(r, lead, p.y - e), at(r, bev, p.y - t), at(r, trail, p.y - t),
                     at(r, trail, p.y + t), at(r, bev, p.y + t), at(r, lead, p.y + e)});
  }
  add_swept_section(m, plate);
  if (p.bend == 0 || b.working_width <= 0.0) return;
  // The front part: radially front_thick inside the tip circle, from the plate's face out to
  // the working width; its edge falls back front_slide_deg against the shaft's line.
  const double tip = phase - blade_edge_lag(b, b.rho_b);
  const double R = b.rho_b, ri = R - b.front_thick, span = b.working_width - b.thick;
  const double fall = std::tan(b.front_slide_deg * kDeg) / R;  // rad per mm along y
  std::vector<std::vector<Vec3>> front;
  const int n_front = 4;
  for (int i = 0; i <= n_front; ++i) {
    const double s = span * i / n_front;
    const double y = p.y + p.bend * (t + s);
    const double lead = tip - fall * s, trail = lead - b.plate_width / R;
    front.push_back({at(ri, lead, y), at(R, lead, y), at(R, trail, y), at(ri, trail, y)});
  }
  add_swept_section(m, front);
}

// A point of the shovel's front profile and the profile's parameter along it.
struct ProfilePt {
  double x, z;
};

// The shovel's front ridge in x-z (mm, frame), from the tip up to the frame bar: the
// ground-breaking edge (SPEC's sine-exponential curve from r_a to r_b, which k = -1 makes a
// straight line), its chord inclined tau_a below the horizontal towards the tip ahead (the
// arc's own slope where they meet is within a few degrees of it), then the arc of
// shovel_arc_r about the axis, then upright to the bar.
std::vector<ProfilePt> shovel_profile(const M2Layout& lay, double surface_z, double bar_z) {
  const double tau = lay.edge_tau_a_deg * kDeg;
  // The edge's chord from r_a to r_b (theta where r = r_b): the curve's own length.
  std::vector<ProfilePt> edge_curve;
  const int n_edge = 8;
  double theta_b = 0.0;
  {
    // Bisection for r(theta) = r_b on [0, tau_a) (r grows with theta for k = -1).
    double lo = 0.0, hi = tau - 1e-9;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (sine_exponential_radius(lay.edge_r_a, lay.edge_tau_a_deg, lay.edge_k, mid) < lay.edge_r_b
           ? lo
           : hi) = mid;
    }
    theta_b = 0.5 * (lo + hi);
  }
  // The curve in its polar frame (pole at the origin, theta from +u), then placed so that its
  // start is the tip and its chord falls tau_a below the horizontal towards the back.
  std::vector<ProfilePt> polar;
  for (int i = 0; i <= n_edge; ++i) {
    const double th = theta_b * i / n_edge;
    const double r = sine_exponential_radius(lay.edge_r_a, lay.edge_tau_a_deg, lay.edge_k, th);
    polar.push_back({r * std::cos(th), r * std::sin(th)});
  }
  const double cx = polar.back().x - polar.front().x, cz = polar.back().z - polar.front().z;
  const double chord = std::hypot(cx, cz);
  // Where the arc meets the edge: the tip at shovel_tip_depth, the edge's top chord*sin(tau)
  // above it, on the arc behind the rotor.
  const double tip_z = surface_z - lay.shovel_tip_depth;
  const double top_z = tip_z + chord * std::sin(tau);
  if (-top_z > lay.shovel_arc_r) throw std::invalid_argument("m2 shovel: edge below the arc");
  const double beta0 = std::acos(-top_z / lay.shovel_arc_r);  // behind straight down
  const ProfilePt top{-lay.shovel_arc_r * std::sin(beta0), top_z};
  // Turn the polar chord onto (top - tip): the tip lies chord*cos(tau) ahead of the top.
  const ProfilePt tip{top.x + chord * std::cos(tau), tip_z};
  const double want = std::atan2(top.z - tip.z, top.x - tip.x), have = std::atan2(cz, cx);
  const double c = std::cos(want - have), s = std::sin(want - have);
  std::vector<ProfilePt> out;
  for (const ProfilePt& q : polar) {
    const double dx = q.x - polar.front().x, dz = q.z - polar.front().z;
    out.push_back({tip.x + c * dx - s * dz, tip.z + s * dx + c * dz});
  }
  const int n_arc = 16;
  for (int i = 1; i <= n_arc; ++i) {
    const double beta = beta0 + (0.5 * kPi - beta0) * i / n_arc;
    out.push_back({-lay.shovel_arc_r * std::sin(beta), -lay.shovel_arc_r * std::cos(beta)});
  }
  out.push_back({-lay.shovel_arc_r, bar_z});
  return out;
}

// The shovel: its rhombic section (horizontal, the front corner on the ridge, 75 deg between
// the side faces) swept up the front profile.
void add_shovel(TriMesh& m, const M2Layout& lay, const std::vector<ProfilePt>& ridge, double y) {
  const double half = 0.5 * lay.shovel_width;
  const double depth = half / std::tan(0.5 * lay.shovel_angle_deg * kDeg);  // front to side corner
  std::vector<std::vector<Vec3>> st;
  for (const ProfilePt& q : ridge)
    st.push_back({Vec3(q.x, y, q.z), Vec3(q.x - depth, y + half, q.z),
                  Vec3(q.x - 2 * depth, y, q.z), Vec3(q.x - depth, y - half, q.z)});
  add_swept_section(m, st);
}

// A hollow tube of bore d_in and wall w along a polyline path (mm), as `sectors` convex
// pieces each swept along the path (sections perpendicular to the path's local direction,
// turned about y only: the path lies in a plane y = const).
void add_tube(TriMesh& m, const std::vector<ProfilePt>& path, double y, double d_in, double w,
              int sectors) {
  const double ri = 0.5 * d_in, ro = ri + w;
  for (int k = 0; k < sectors; ++k) {
    const double a0 = 2 * kPi * k / sectors, a1 = 2 * kPi * (k + 1) / sectors;
    std::vector<std::vector<Vec3>> st;
    for (std::size_t i = 0; i < path.size(); ++i) {
      // The section's normal in-plane: the mean of the neighbouring segments' directions.
      const ProfilePt& p0 = path[i == 0 ? 0 : i - 1];
      const ProfilePt& p1 = path[std::min(i + 1, path.size() - 1)];
      const double dx = p1.x - p0.x, dz = p1.z - p0.z, l = std::hypot(dx, dz);
      const Vec3 u(-dz / l, 0.0, dx / l), v(0.0, 1.0, 0.0);  // across the path, in and out of plane
      const Vec3 c(path[i].x, y, path[i].z);
      auto pt = [&](double r, double a) { return c + r * (std::cos(a) * u + std::sin(a) * v); };
      st.push_back({pt(ri, a0), pt(ro, a0), pt(ro, a1), pt(ri, a1)});
    }
    add_swept_section(m, st);
  }
}

// The rotor over y0 .. y1: the tube (a cavity inside) and the blades reaching into its wall.
TriMesh rotor_mesh(const M2Layout& lay, double y0, double y1,
                   const std::vector<BladePlace>& blades) {
  TriMesh rotor;
  const double ro = 0.5 * lay.shaft_d;
  add_prism_y(rotor, regular_polygon({0, 0}, ro, lay.segments), y0, y1);
  add_cavity_prism_y(rotor, regular_polygon({0, 0}, ro - kTubeWall, lay.segments), y0 + 1.0,
                     y1 - 1.0);
  for (const BladePlace& b : blades) add_blade(rotor, lay.blades.of(b.kind), b, ro - kRootInTube);
  return rotor;
}

// The frame over y0 .. y1: the bar behind the rotor, the shovels at `shovels` hanging from
// it with their fertiliser tubes, and the levelling board.
TriMesh frame_mesh(const M2Layout& lay, double y0, double y1, const std::vector<double>& shovels) {
  TriMesh frame;
  const double surface_z = -(lay.blades.deep.rho_b - lay.depth);
  const double bar_x = lay.bar_x, bar_z = lay.bar_z, fb = 0.5 * lay.frame_bar;
  add_box(frame, bar_x - fb, bar_x + fb, y0, y1, bar_z - fb, bar_z + fb);
  const std::vector<ProfilePt> ridge = shovel_profile(lay, surface_z, bar_z - fb);
  const double depth = 0.5 * lay.shovel_width / std::tan(0.5 * lay.shovel_angle_deg * kDeg);
  for (double y : shovels) {
    add_shovel(frame, lay, ridge, y);
    // The fertiliser tube behind the shovel: upright from the bar, then bent to fall
    // tube_bend_deg below the horizontal to its outlet, which sits on the tip's level
    // 1 mm clear of the edge's back face.
    const double ro_t = 0.5 * lay.tube_d + kTubeWallFert;
    const ProfilePt tip = ridge.front();
    const double tau = lay.edge_tau_a_deg * kDeg, slope = lay.tube_bend_deg * kDeg;
    const double z_o = tip.z + ro_t;
    const double back_at = tip.x - 2 * depth - (z_o - tip.z) / std::tan(tau);
    const ProfilePt outlet{back_at - (ro_t + 1.0) / std::sin(tau), z_o};
    const double x_up = -lay.shovel_arc_r - 2 * depth - ro_t - 1.0;  // behind the upright part
    const ProfilePt bend{x_up, outlet.z + (outlet.x - x_up) * std::tan(slope)};
    add_tube(frame, {{x_up, bar_z - fb}, bend, outlet}, y, lay.tube_d, kTubeWallFert, 12);
  }
  const double board_top = surface_z + lay.board_clearance + lay.board_height;
  add_box(frame, lay.board_x - lay.board_thick, lay.board_x, y0, y1,
          surface_z + lay.board_clearance, board_top);
  return frame;
}

}  // namespace

double spiral_start_radius(double R, double S, double b) {
  const double h = 2.0 * R * b - b * b;
  if (!(b > 0.0 && b < 2.0 * R) || h < 0.0)
    throw std::invalid_argument("spiral: depth out of range");
  const double q = R * R + S * S - 2.0 * S * std::sqrt(h);
  if (q <= 0.0) throw std::invalid_argument("spiral: pitch too long for the radius");
  return std::sqrt(q);
}

double spiral_coefficient(double rho_b, double tau_n_deg) {
  return rho_b / std::tan(tau_n_deg * kDeg);
}

double sine_exponential_radius(double r_a, double tau_a_deg, double k, double theta) {
  const double tau = tau_a_deg * kDeg;
  return r_a * std::pow(std::sin(tau + k * theta) / std::sin(tau), 1.0 / k);
}

namespace {}  // namespace

BladeShape curved_blade(double R, double S, double b, double working_width, double tau_n_deg) {
  BladeShape blade;
  blade.rho_b = R;
  blade.rho_a = spiral_start_radius(R, S, b);
  blade.c = spiral_coefficient(R, tau_n_deg);
  blade.working_width = working_width;
  return blade;
}

// SPEC: R, S; b = the tillage depth.
BladeShape deep_blade() { return curved_blade(245.0, 25.4, 150.0, 45.0, 55.0); }

// Why 114.3 mm: SPEC gives no depth for the shallow blade; its published rho_a = 166.4 mm
// needs b = 114.3 +/- 0.3 mm (inside the stubble bands' 95-125 mm), the same soil surface
// 95 mm below the axis as the deep blade at 150 mm (docs/models/m2_rotor.md).
BladeShape shallow_blade() { return curved_blade(210.0, 50.8, 114.3, 65.0, 55.0); }

BladeShape straight_blade() {
  BladeShape b;
  b.rho_b = 310.0;
  b.rho_a = 130.0;  // SPEC gives the spiral's start, not its S and b
  b.c = spiral_coefficient(b.rho_b, 55.0);
  b.working_width = 0.0;
  b.edge_angle_deg = 40.0;  // SPEC
  return b;
}

const BladeShape& M2Blades::of(const std::string& kind) const {
  if (kind == "deep") return deep;
  if (kind == "shallow") return shallow;
  if (kind == "straight") return straight;
  throw std::invalid_argument("m2_rotor: unknown blade kind " + kind);
}

double blade_edge_lag(const BladeShape& b, double r) {
  return r <= b.rho_a ? 0.0 : (std::min(r, b.rho_b) - b.rho_a) / b.c;
}

std::vector<double> m2_seedbed_centres(const M2Layout& lay) {
  // From the centre stubble band outwards: seedbed, stubble, seedbed, ... on each side.
  std::vector<double> c;
  const double period = lay.seedbed_band + lay.stubble_band;
  for (int i = 0; i < lay.seedbed_bands / 2; ++i) {
    const double y = 0.5 * lay.stubble_band + i * period + 0.5 * lay.seedbed_band;
    c.push_back(y);
    c.push_back(-y);
  }
  std::sort(c.begin(), c.end());
  return c;
}

std::vector<BladePlace> m2_blade_layout(const M2Layout& lay) {
  const double t = lay.blades.deep.thick;
  const double h = 0.5 * t;
  std::vector<BladePlace> left;
  // A stubble band from y0 to y1: a left-hand shallow blade at its right edge, a right-hand
  // one at its left, 180 deg apart, and the two straight blades in its middle between them.
  auto stubble = [&](double y0, double y1) {
    left.push_back({"shallow", y0 + h, +1, 45.0});
    left.push_back({"shallow", y1 - h, -1, 225.0});
    left.push_back({"straight", 0.5 * (y0 + y1), 0, 135.0});
    left.push_back({"straight", 0.5 * (y0 + y1), 0, 315.0});
  };
  std::vector<BladePlace> all;
  // The centre band (its own mirror image, turned half a turn).
  stubble(-0.5 * lay.stubble_band, 0.5 * lay.stubble_band);
  all = std::move(left);
  left.clear();
  const double period = lay.seedbed_band + lay.stubble_band;
  for (int i = 0; i < lay.seedbed_bands / 2; ++i) {
    const double s0 = 0.5 * lay.stubble_band + i * period, s1 = s0 + lay.seedbed_band;
    // A seedbed band: two zones, left-hand deep blades 180 deg apart in its right zone
    // (their plates at the band's right edge), right-hand ones 90 deg on in its left zone.
    left.push_back({"deep", s0 + h, +1, 0.0});
    left.push_back({"deep", s0 + h, +1, 180.0});
    left.push_back({"deep", s1 - h, -1, 90.0});
    left.push_back({"deep", s1 - h, -1, 270.0});
    stubble(s1, s1 + lay.stubble_band);
  }
  // The right half: the left's mirror image (y, bend -> -y, -bend), turned half_offset on.
  for (const BladePlace& b : left) {
    all.push_back(b);
    all.push_back({b.kind, -b.y, -b.bend, b.phase_deg + lay.half_offset_deg});
  }
  return all;
}

M2Machine build_m2_machine(M2Extent extent, const M2Layout& lay) {
  M2Machine m;
  m.lay = lay;
  m.extent = extent;
  const double half =
      0.5 * lay.stubble_band + 0.5 * lay.seedbed_bands * (lay.seedbed_band + lay.stubble_band);
  if (extent == M2Extent::whole) {
    m.y_lo = -half;
    m.y_hi = half;
  } else {
    // The first seedbed band left of the centre band and the stubble band beyond it.
    m.y_lo = 0.5 * lay.stubble_band;
    m.y_hi = m.y_lo + lay.seedbed_band + lay.stubble_band;
  }
  for (const BladePlace& b : m2_blade_layout(lay))
    if (b.y > m.y_lo && b.y < m.y_hi) m.blades.push_back(b);
  for (double y : m2_seedbed_centres(lay))
    if (y > m.y_lo && y < m.y_hi) m.shovel_y.push_back(y);

  if (extent == M2Extent::whole) {
    m.rotor = steel_part("rotor", rotor_mesh(lay, m.y_lo, m.y_hi, m.blades));
    m.frame = steel_part("frame", frame_mesh(lay, m.y_lo - 75.0, m.y_hi + 75.0, m.shovel_y));
    return m;
  }
  // The strip's parts as a periodic bed meets them (dem/periodic.h: each particle sees a
  // part through its image nearest the part's middle): the machine over the strip and
  // kStripMargin past both seams, its neighbours' blades and shovels copied in whole where
  // they lie inside that, so that a particle at a seam meets the blade across it, and the
  // tube, bar and board run on without an end. Their mass and inertia are the strip's own.
  const double period = m.y_hi - m.y_lo;
  const double lo = m.y_lo - kStripMargin, hi = m.y_hi + kStripMargin;
  std::vector<BladePlace> blades = m.blades;
  for (const BladePlace& b : m.blades)
    for (double shift : {-period, period}) {
      BladePlace c = b;
      c.y += shift;
      const BladeShape& sh = lay.blades.of(c.kind);
      const double reach = c.bend == 0 ? 0.5 * sh.thick : sh.working_width;
      const double y0 = std::min(c.y - 0.5 * sh.thick, c.y + c.bend * reach);
      const double y1 = std::max(c.y + 0.5 * sh.thick, c.y + c.bend * reach);
      if (y0 >= lo && y1 <= hi) {
        blades.push_back(c);
        m.copies.push_back(c);
      }
    }
  std::vector<double> shovels = m.shovel_y;
  for (double y : m.shovel_y)
    for (double shift : {-period, period})
      if (y + shift - lay.shovel_width >= lo && y + shift + lay.shovel_width <= hi)
        shovels.push_back(y + shift);
  const MassProps rotor_mp =
      mass_properties(rotor_mesh(lay, m.y_lo, m.y_hi, m.blades), kSteelDensity, 0.001);
  const MassProps frame_mp =
      mass_properties(frame_mesh(lay, m.y_lo, m.y_hi, m.shovel_y), kSteelDensity, 0.001);
  m.rotor = LinkPart{"rotor", rotor_mesh(lay, lo, hi, blades), rotor_mp};
  m.frame = LinkPart{"frame", frame_mesh(lay, lo, hi, shovels), frame_mp};
  return m;
}

namespace {

std::string urdf_text(const M2Machine& m, const std::string& stem) {
  const M2Layout& lay = m.lay;
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n"
    << "<!-- Generated by tools/meshgen (tilth_meshgen --out .); do not edit by hand.\n"
    << "     M2 stubble-burying, anti-blocking deep-fertilising rotary device "
       "(docs/models/m2_rotor.md),\n     "
    << (m.extent == M2Extent::whole ? "the whole width" : "the periodic strip") << ": y "
    << num(m.y_lo) << " .. " << num(m.y_hi) << " mm, " << m.blades.size() << " blades, "
    << (m.extent == M2Extent::whole ? std::string()
                                    : "its meshes " + num(kStripMargin) +
                                          " mm past both seams with the neighbours' "
                                          "blades (masses: the strip's own),\n     ")
    << m.shovel_y.size() << " shovel(s). Root 'frame': origin on the rotor axis at the\n"
    << "     machine's centre plane, x travel, y left, z up; the soil surface "
    << num(m.lay.blades.deep.rho_b - lay.depth) << " mm below the axis\n     for the tillage depth "
    << num(lay.depth)
    << " mm. Joint 'rotor', continuous about -y: a positive speed turns it up-cut\n"
    << "     (the blades move forwards at the bottom). Meshes in millimetres; steel 7861 kg/m^3.\n"
    << "     -->\n<robot name=\"" << stem << "\">\n";
  const std::string rel = "../../" + kMeshDir;
  link_xml(o, m.frame, rel + stem + "_frame.stl");
  link_xml(o, m.rotor, rel + stem + "_rotor.stl");
  joint_xml(o, "rotor", "continuous", "frame", "rotor", Vec3::Zero(), 0.0, "0 -1 0");
  o << "</robot>\n";
  return o.str();
}

}  // namespace

std::map<std::string, std::string> generate_m2_machine(const M2Layout& lay) {
  std::map<std::string, std::string> files;
  for (const auto& [extent, stem] : {std::pair{M2Extent::whole, std::string("m2_rotor")},
                                     std::pair{M2Extent::strip, std::string("m2_strip")}}) {
    const M2Machine m = build_m2_machine(extent, lay);
    for (const LinkPart* l : {&m.frame, &m.rotor})
      files[kMeshDir + stem + "_" + l->name + ".stl"] =
          stl_bytes(l->mesh, "tilth M2 " + stem + ", " + l->name + ", mm (tools/meshgen)");
    files["models/m2_rotor/" + stem + ".urdf"] = urdf_text(m, stem);
  }
  return files;
}

std::string m2_machine_report_text(const M2Machine& m) {
  std::ostringstream o;
  char buf[256];
  o << "== m2 " << (m.extent == M2Extent::whole ? "whole width" : "periodic strip") << "\n";
  for (const char* kind : {"deep", "shallow", "straight"}) {
    const BladeShape& b = m.lay.blades.of(kind);
    std::snprintf(buf, sizeof buf,
                  "%-8s blade: rho = %.1f + %.1f theta mm to %.0f mm (%.1f deg of spiral), "
                  "working width %.0f mm",
                  kind, b.rho_a, b.c, b.rho_b, blade_edge_lag(b, b.rho_b) / kDeg, b.working_width);
    o << buf << "\n";
  }
  for (const LinkPart* l : {&m.frame, &m.rotor}) {
    std::snprintf(buf, sizeof buf, "%-6s mass %9.3f kg, com (%.4f, %.4f, %.4f) m, triangles %zu",
                  l->name.c_str(), l->mp.mass, l->mp.com.x(), l->mp.com.y(), l->mp.com.z(),
                  l->mesh.triangles.size());
    o << buf << "\n";
  }
  std::snprintf(buf, sizeof buf, "y %.0f .. %.0f mm, %zu blades, %zu shovels", m.y_lo, m.y_hi,
                m.blades.size(), m.shovel_y.size());
  o << buf << "\n";
  return o.str();
}

}  // namespace tilth::meshgen

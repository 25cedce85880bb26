// The M4 device's meshes and URDF: trough and outlet duct (frame), screw, wheel disc, blade.
#include "m4_side_throw.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace tilth::meshgen {

namespace {

const std::string kMeshDir = "meshes/m4_side_throw/";
const std::string kUrdfPath = "models/m4_side_throw/m4_side_throw.urdf";

// A polygon made counter-clockwise (x right, z up) whatever order its points came in.
std::vector<Pt2> ccw(std::vector<Pt2> p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Pt2& u = p[i];
    const Pt2& v = p[(i + 1) % p.size()];
    a += u.x * v.z - v.x * u.z;
  }
  if (a < 0.0) std::reverse(p.begin(), p.end());
  return p;
}

// Turns a mesh built along y so that its y axis becomes z: (x, y, z) -> (x, -z, y), a proper
// rotation (+90 deg about x), so the shells stay outward.
void y_up(TriMesh& m) {
  for (Vec3& v : m.vertices) v = Vec3(v.x(), -v.z(), v.y());
}

// An annulus sector (x-z plane, counter-clockwise from +x towards +z) from a0 to a1 (rad),
// radii ri..ro about c, in `n` convex segments extruded over y0..y1.
void add_annulus_y(TriMesh& m, Pt2 c, double ri, double ro, double a0, double a1, int n, double y0,
                   double y1) {
  for (int k = 0; k < n; ++k) {
    const double b0 = a0 + (a1 - a0) * k / n, b1 = a0 + (a1 - a0) * (k + 1) / n;
    add_prism_y(m,
                ccw({{c.x + ri * std::cos(b0), c.z + ri * std::sin(b0)},
                     {c.x + ro * std::cos(b0), c.z + ro * std::sin(b0)},
                     {c.x + ro * std::cos(b1), c.z + ro * std::sin(b1)},
                     {c.x + ri * std::cos(b1), c.z + ri * std::sin(b1)}}),
                y0, y1);
  }
}

// The trough: the U to the outlet, the rear wall and the end walls; the outlet's bottom is
// open across the whole trough.
TriMesh trough_mesh(const M4Layout& lay, double y_lo, double y_hi, double out_y0) {
  TriMesh m;
  const double ri = lay.screw_d / 2 + lay.clearance, ro = ri + lay.wall_t;
  add_annulus_y(m, {0, 0}, ri, ro, kPi, 2 * kPi, lay.segments / 2, y_lo, out_y0);
  // Over the outlet the U keeps its sides down to 45 deg below the axis; the bottom between
  // is open onto the funnel.
  const int side = lay.segments / 8;
  add_annulus_y(m, {0, 0}, ri, ro, kPi, 1.25 * kPi, side, out_y0, y_hi);
  add_annulus_y(m, {0, 0}, ri, ro, 1.75 * kPi, 2 * kPi, side, out_y0, y_hi);
  // The rear wall (-x) up from the axis; the front stays open to the rotor's throw.
  add_box(m, -ro, -ri, y_lo, y_hi, 0.0, lay.back_wall_top);
  // The end walls over the whole section up to the cover (the housing's ends continue them).
  for (double y0 : {y_lo - lay.wall_t, y_hi})
    add_box(m, -ro, ro, y0, y0 + lay.wall_t, -ro, lay.back_wall_top);
  // The housing in front (where the rotor's throw comes from) and the cover: a closed box
  // over the trough, so that stalk the flights fling (their tips run at 13 m/s) stays in.
  const double t = lay.wall_t, front = lay.housing_front, top = lay.back_wall_top;
  // The housing's floor: a chute from the U's front lip up to the front wall, so stalk that
  // falls on it slides back into the flights.
  const double rise = (front - ri) * std::tan(lay.housing_floor_slope_deg * kPi / 180.0);
  add_prism_y(m, ccw({{ri, -t}, {front, rise - t}, {front, rise}, {ri, 0.0}}), y_lo, y_hi);
  add_box(m, front, front + t, y_lo, y_hi, -t, top);     // its front wall
  add_box(m, -ro, front + t, y_lo, y_hi, top, top + t);  // the cover
  for (double y0 : {y_lo - t, y_hi})
    add_box(m, ri, front + t, y0, y0 + t, -t, top + t);  // the housing's ends
  return m;
}

}  // namespace

M4Machine build_m4_machine(const M4Layout& lay) {
  M4Machine m;
  m.lay = lay;
  const double half = lay.width / 2;
  m.outlet_y0 = half;
  m.outlet_y1 = half + lay.outlet_len;
  const double y_lo = -half, y_hi = m.outlet_y1;
  const double ri = lay.screw_d / 2 + lay.clearance;

  TriMesh frame = trough_mesh(lay, y_lo, y_hi, m.outlet_y0);
  // The duct under the outlet: its x walls go to +/- funnel_half_x above the blades; its y
  // walls close the ends (each a trapezoid in x-z, thin along y).
  const double disc_top = lay.disc_height - lay.axis_height;  // mm, in the frame
  const double bottom = disc_top + lay.blade_h + lay.funnel_gap;
  const double ro = ri + lay.wall_t, t = lay.wall_t, fx = lay.funnel_half_x;
  // The funnel's top: where the U's sides end, 45 deg below the axis.
  const double ex = ri * std::sqrt(0.5), ez = -ri * std::sqrt(0.5);
  for (double side : {-1.0, 1.0})
    add_prism_y(frame,
                ccw({{side * ex, ez},
                     {side * (ex + t), ez},
                     {side * (fx + t), bottom},
                     {side * fx, bottom}}),
                m.outlet_y0, m.outlet_y1);
  // The y walls, to +/- funnel_half_y about the wheel's axis: built as x walls
  // (along y, section in x-z) and turned a quarter about z.
  const double yc = 0.5 * (m.outlet_y0 + m.outlet_y1), hy = 0.5 * (m.outlet_y1 - m.outlet_y0);
  const double fy = lay.funnel_half_y;
  TriMesh ends;
  for (double side : {-1.0, 1.0})
    add_prism_y(ends,
                ccw({{side * hy, -ro},
                     {side * (hy + t), -ro},
                     {side * (fy + t), bottom},
                     {side * fy, bottom}}),
                -ex - t, ex + t);
  // (x, y, z) -> (-y, x, z) + (0, yc, 0): a proper turn, the section's x becomes y.
  for (Vec3& v : ends.vertices) v = Vec3(-v.y(), v.x() + yc, v.z());
  append_mesh(frame, ends);
  // Under the U at the outlet's two ends, plates from its inner surface down to the leaning
  // walls' tops: stalk sliding off the U's floor falls inside the funnel, and nothing
  // reaches into the screw's sweep (they stay outside the trough's inner radius). Pieces
  // between chords, each convex.
  const int pieces = 12;
  for (double y0 : {m.outlet_y0 - t, m.outlet_y1})
    for (int k = 0; k < pieces; ++k) {
      const double x0 = -ex + 2.0 * ex * k / pieces, x1 = -ex + 2.0 * ex * (k + 1) / pieces;
      const double z0 = -std::sqrt(ri * ri - x0 * x0), z1 = -std::sqrt(ri * ri - x1 * x1);
      add_prism_y(frame, ccw({{x0, -ro}, {x1, -ro}, {x1, z1}, {x0, z0}}), y0, y0 + t);
    }
  const Vec3 axis_at(0.0, 0.5 * (m.outlet_y0 + m.outlet_y1), disc_top);
  m.frame = steel_part("frame", std::move(frame));

  // The screw: shaft and two flights half a turn apart, from the feed end past the outlet.
  TriMesh screw;
  const double screw_end = m.outlet_y0 + lay.screw_into_outlet;
  add_prism_y(screw, regular_polygon({0, 0}, lay.shaft_d / 2, lay.segments), y_lo, screw_end);
  const double turns = (screw_end - y_lo) / lay.pitch;
  for (double phase : {0.0, kPi})
    add_helical_flight(screw, lay.shaft_d / 2 - 1.0, lay.screw_d / 2, lay.flight_t, lay.pitch,
                       turns, phase, y_lo, lay.segments);
  m.screw = steel_part("screw", std::move(screw));

  // The wheel: the disc (its top face at the link origin) and a hub; blade 1 along +x.
  TriMesh wheel;
  add_prism_y(wheel, regular_polygon({0, 0}, lay.disc_d / 2, lay.segments), -lay.disc_t, 0.0);
  add_prism_y(wheel, regular_polygon({0, 0}, lay.blade_r_in, 24), 0.0, lay.blade_h);
  y_up(wheel);
  m.wheel = steel_part("wheel", std::move(wheel));
  TriMesh blade;
  add_box(blade, lay.blade_r_in - 1.0, lay.disc_d / 2, -lay.blade_t / 2, lay.blade_t / 2, 0.0,
          lay.blade_h);
  m.blade.name = "blade";
  m.blade.mp = mass_properties(blade, lay.rubber_density, 0.001);
  m.blade.mesh = std::move(blade);

  m.screw_origin = Vec3::Zero();
  m.wheel_origin = 1e-3 * axis_at;
  return m;
}

namespace {

std::string urdf_text(const M4Machine& m) {
  const M4Layout& lay = m.lay;
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n"
    << "<!-- Generated by tools/meshgen (tilth_meshgen --out .); do not edit by hand.\n"
    << "     M4 side-throwing device (docs/models/m4_side_throw.md): the double-flight screw ("
    << num(lay.screw_d) << " mm, shaft " << num(lay.shaft_d) << " mm, pitch " << num(lay.pitch)
    << " mm)\n     in its trough (" << num(lay.clearance)
    << " mm clearance), joint 'conveyor' about +y (positive speed carries to +y, the outlet);\n"
    << "     the outlet " << num(m.outlet_y0) << " .. " << num(m.outlet_y1)
    << " mm along y with its duct; the throwing wheel (disc " << num(lay.disc_d) << " mm, top "
    << num(lay.disc_height) << " mm above the ground\n     when the frame's origin is "
    << num(lay.axis_height) << " mm up) on joint 'wheel' about +z at (" << num(m.wheel_origin.x())
    << ", " << num(m.wheel_origin.y()) << ", " << num(m.wheel_origin.z())
    << ") m,\n     with one rubber blade along its +x (machine.patterns copies it). Root 'frame':"
    << " origin on the conveyor axis\n     at the middle of the working width, x travel, y left,"
    << " z up. Meshes in millimetres; steel 7861, rubber " << num(lay.rubber_density)
    << " kg/m^3. -->\n<robot name=\"m4_side_throw\">\n";
  const std::string rel = "../../" + kMeshDir;
  link_xml(o, m.frame, rel + "frame.stl");
  link_xml(o, m.screw, rel + "screw.stl");
  link_xml(o, m.wheel, rel + "wheel.stl");
  link_xml(o, m.blade, rel + "blade.stl");
  joint_xml(o, "conveyor", "continuous", "frame", "screw", m.screw_origin, 0.0, "0 1 0");
  joint_xml(o, "wheel", "continuous", "frame", "wheel", m.wheel_origin, 0.0, "0 0 1");
  joint_xml(o, "blade_mount", "fixed", "wheel", "blade", Vec3::Zero(), 0.0, "");
  o << "</robot>\n";
  return o.str();
}

}  // namespace

std::map<std::string, std::string> generate_m4_machine() {
  const M4Machine m = build_m4_machine();
  std::map<std::string, std::string> files;
  for (const LinkPart* l : {&m.frame, &m.screw, &m.wheel, &m.blade})
    files[kMeshDir + l->name + ".stl"] =
        stl_bytes(l->mesh, "tilth M4 device, part " + l->name + ", millimetres (tools/meshgen)");
  files[kUrdfPath] = urdf_text(m);
  return files;
}

std::string m4_machine_report_text(const M4Machine& m) {
  std::ostringstream o;
  char buf[256];
  o << "== m4_side_throw\n";
  for (const LinkPart* l : {&m.frame, &m.screw, &m.wheel, &m.blade}) {
    std::snprintf(buf, sizeof buf, "%-7s mass %9.4f kg, com (%.5f, %.5f, %.5f) m, triangles %zu",
                  l->name.c_str(), l->mp.mass, l->mp.com.x(), l->mp.com.y(), l->mp.com.z(),
                  l->mesh.triangles.size());
    o << buf << "\n";
  }
  std::snprintf(buf, sizeof buf,
                "outlet y %.0f .. %.0f mm; wheel axis at (%.4f, %.4f) m, disc top z %.4f m in the "
                "frame",
                m.outlet_y0, m.outlet_y1, m.wheel_origin.x(), m.wheel_origin.y(),
                m.wheel_origin.z());
  o << buf << "\n";
  return o.str();
}

}  // namespace tilth::meshgen

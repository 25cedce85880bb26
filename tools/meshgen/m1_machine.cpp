// The whole M1 machine: six copies of the shovel unit across the width on one crankshaft,
// a straw-blocking grid and the press roller on its arm; meshes, URDF and report.
#include "m1_machine.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

#include "fourbar.h"

namespace tilth::meshgen {

namespace {

constexpr double kDeg = 180.0 / kPi;
const std::string kMeshDir = "meshes/m1_machine/";
const std::string kUrdfPath = "models/m1_machine/m1_machine.urdf";

// A square tube of outer size `size` and wall `wall` along y, its section turned to u (the
// unit frame's crossbar section, for the main beam's ends).
void add_square_tube_y(TriMesh& m, Pt2 c, Pt2 u, double size, double wall, double y0, double y1) {
  const Pt2 n{-u.z, u.x};
  const double h = size / 2;
  auto at = [&](double s, double t) {
    return Pt2{c.x + s * u.x + t * n.x, c.z + s * u.z + t * n.z};
  };
  add_prism_y(m, oriented_rect(at(-h + wall / 2, 0), u, wall / 2, h), y0, y1);
  add_prism_y(m, oriented_rect(at(h - wall / 2, 0), u, wall / 2, h), y0, y1);
  add_prism_y(m, oriented_rect(at(0, h - wall / 2), u, h - wall, wall / 2), y0, y1);
  add_prism_y(m, oriented_rect(at(0, -h + wall / 2), u, h - wall, wall / 2), y0, y1);
}

// The press roller rig's parts, sized for the machine's width.
Rigs press_parts(const M1MachineLayout& lay) {
  RigSizes s;
  s.roller_len = lay.roller_len;
  s.arm_plate_y = lay.roller_len / 2 + 5.0;  // the rig's 5 mm between roller end and arm
  s.lug_y = lay.roller_len / 2 + 22.0;       // and its 22 mm to the frame lugs
  s.press_bar_len = 2.0 * (lay.rail_y - 30.0);
  return build_rigs(s);
}

}  // namespace

int unit_pair(int k, int units) {
  const int half = units / 2;
  return k < half ? half - k : k - half + 1;
}

M1Machine build_m1_machine(const M1MachineLayout& lay) {
  M1Machine m;
  m.lay = lay;
  M1Parts parts;
  // Why: six 225 mm units leave 225 mm per unit in y; the unit's own tube plane (-150 mm)
  // would put it in the neighbour's crank hub, so the tube sits at -120 mm between them.
  parts.frame_plane_y = -120.0;
  parts.housing_len = 15.0;
  parts.crossbar_len = lay.unit_pitch;
  const double psi = solve_mount_angle(FourBar{}, -25.0 / kDeg, 0.0);
  m.unit = build_unit(psi, parts);
  const FourBar& fb = m.unit.fb;
  const M1Parts& p = m.unit.parts;

  TriMesh frame;
  for (int k = 0; k < lay.units; ++k) {
    const double y = (k - 0.5 * (lay.units - 1)) * lay.unit_pitch;
    m.unit_y.push_back(y);
    m.pair.push_back(unit_pair(k, lay.units));
    // Pairs lag each other by 120 deg: valve k (open for the encoder's k-th third of the
    // turn, on a pair-1 crank) then opens at the same point of pair k's own cycle.
    m.phase.push_back(-2.0 * kPi / 3.0 * (m.pair.back() - 1));
    append_mesh(frame, m.unit.frame.mesh, {0, y, 0});
    // The crankshaft: unit k's crank carries the shaft to the next unit's crank arm.
    TriMesh crank = m.unit.crank.mesh;
    if (k + 1 < lay.units)
      add_prism_y(crank, regular_polygon({0, 0}, lay.shaft_r, p.segments), 65.0,
                  lay.unit_pitch + p.bar_thick / 2 + 5.0);
    m.cranks.push_back(steel_part("crank_" + std::to_string(k + 1), std::move(crank)));
  }
  // The units' crossbars join into the main beam; its two ends reach |y| = beam_half.
  const double phi = frame_angle(fb);
  const Pt2 u{std::cos(phi), std::sin(phi)};
  const double sc = -190.0 - p.tube / 2;  // mm along A->D: the crossbar (m1_model.cpp)
  const Pt2 beam{sc * u.x, sc * u.z};
  const double y_lo = m.unit_y.front() + p.frame_plane_y - p.crossbar_len / 2;
  const double y_hi = m.unit_y.back() + p.frame_plane_y + p.crossbar_len / 2;
  if (y_lo > -lay.beam_half)
    add_square_tube_y(frame, beam, u, p.tube, p.wall, -lay.beam_half, y_lo);
  if (y_hi < lay.beam_half) add_square_tube_y(frame, beam, u, p.tube, p.wall, y_hi, lay.beam_half);
  // Gearbox on the beam between the two middle units (a solid box: its mass, no gears).
  const double top = beam.z + p.tube / 2 + 15.0;  // clear of the turned section's corner
  add_box(frame, beam.x - lay.gearbox_x / 2, beam.x + lay.gearbox_x / 2, -lay.gearbox_y / 2,
          lay.gearbox_y / 2, top, top + lay.gearbox_z);
  // Side rails from the beam back to the roller's pivot, posts down to the press frame.
  m.press = press_parts(lay);
  const RigSizes& rs = m.press.s;
  const double hb = p.tube / 2;
  for (double side : {-1.0, 1.0}) {
    const double y0 = side < 0 ? -lay.rail_y - hb : lay.rail_y - hb;
    add_box(frame, lay.pivot_x - hb, beam.x - 45.0, y0, y0 + p.tube, beam.z - hb, beam.z + hb);
    add_box(frame, lay.pivot_x - hb, lay.pivot_x + hb, y0, y0 + p.tube,
            lay.pivot_z + rs.press_bar_z - rs.press_bar / 2, beam.z - hb);
  }
  append_mesh(frame, m.press.press_frame.mesh, {lay.pivot_x, 0, lay.pivot_z});
  m.frame = steel_part("frame", std::move(frame));

  // Grid: square bars hanging from a top rail, leaning back.
  TriMesh grid;
  const double tilt = lay.grid_tilt_deg / kDeg;
  const Pt2 w{-std::sin(tilt), std::cos(tilt)};
  const double len = (lay.grid_z1 - lay.grid_z0) / std::cos(tilt);
  const Pt2 mid{lay.grid_x + w.x * len / 2, lay.grid_z0 + w.z * len / 2};
  const double x_top = lay.grid_x + w.x * len;
  const double r = lay.grid_bar_r;
  m.grid_bars = static_cast<int>(std::floor(2.0 * lay.grid_half / lay.grid_pitch + 1e-9)) + 1;
  for (int i = 0; i < m.grid_bars; ++i) {
    const double y = -lay.grid_half + i * lay.grid_pitch;
    add_prism_y(grid, oriented_rect(mid, w, len / 2, r), y - r, y + r);
  }
  const double rail_top = lay.grid_z1 + p.tube / 2;
  add_box(grid, x_top - 2 * r, x_top + 2 * r, -lay.grid_half - 30.0, lay.grid_half + 30.0,
          lay.grid_z1 + r, rail_top);
  // Hangers: from the top rail's ends out to the side rails' inner faces, up to their tops.
  const double ya = lay.grid_half + 30.0, yb = lay.rail_y - hb;
  add_box(grid, x_top - 2 * r, x_top + 2 * r, -yb, -ya, lay.grid_z1 + r, beam.z + hb);
  add_box(grid, x_top - 2 * r, x_top + 2 * r, ya, yb, lay.grid_z1 + r, beam.z + hb);
  m.grid = steel_part("grid", std::move(grid));
  m.arm = m.press.arm;
  m.roller = m.press.roller;
  m.pivot_x = lay.pivot_x * 1e-3;
  m.pivot_z = lay.pivot_z * 1e-3;
  return m;
}

namespace {

// The last unit's crank carries no shaft onward: its own mesh; the others share one.
std::string crank_mesh_file(std::size_t k, std::size_t units) {
  return k + 1 < units ? "crank.stl" : "crank_end.stl";
}

std::string urdf_text(const M1Machine& m) {
  const FourBar& fb = m.unit.fb;
  const RigSizes& rs = m.press.s;
  const auto& p0 = pose(fb, 0.0);
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n"
    << "<!-- Generated by tools/meshgen (tilth_meshgen --out .); do not edit by hand.\n"
    << "     M1 tossing machine (docs/models/m1_machine.md): " << m.lay.units
    << " shovel units of models/m1_tossing/m1_unit.urdf, " << num(m.lay.unit_pitch)
    << " mm apart across travel,\n"
    << "     on one crankshaft (joints crank_1 .. crank_" << m.lay.units
    << ", drive them as one shaft), a straw-blocking grid (fixed)\n"
    << "     and the press roller on its swinging arm. Root 'frame': origin on the crank axis at"
    << " the machine's centre,\n"
    << "     x travel, z up, y across (unit k's plane at y_k). Unit joint axes (0 -1 0), the arm's"
    << " and roller's +y.\n";
  for (std::size_t k = 0; k < m.unit_y.size(); ++k)
    o << "     unit " << k + 1 << ": y " << num(m.unit_y[k] * 1e-3) << " m, pair " << m.pair[k]
      << ", crank angle at zero pose " << num(m.phase[k] * kDeg) << " deg; loop C_" << k + 1
      << ": coupler_" << k + 1 << " (" << num(fb.b) << ", 0, 0) = rocker_" << k + 1 << " ("
      << num(fb.c) << ", 0, 0) m\n";
  o << "     Tip E = coupler point (" << num(fb.be) << ", 0, 0) m; E lowest at "
    << num(m.unit.cycle.e_z_min) << " m below A's height; D at (" << num(p0.d.x) << ", "
    << num(p0.d.z) << ") m in every unit's plane.\n"
    << "     Arm pivot P (" << num(m.pivot_x) << ", 0, " << num(m.pivot_z) << ") m; roller (d "
    << num(2 * rs.roller_r) << " mm, " << num(rs.roller_len) << " mm long) axis at ("
    << num(m.press.roller_x) << ", 0, " << num(m.press.roller_z) << ") m in 'arm', limits "
    << num(rs.arm_lower_deg) << " .. +" << num(rs.arm_upper_deg) << " deg.\n"
    << "     Grid: " << m.grid_bars << " bars of " << num(2 * m.lay.grid_bar_r) << " mm at "
    << num(m.lay.grid_pitch) << " mm pitch. Meshes in millimetres, steel 7861 kg/m^3. -->\n"
    << "<robot name=\"m1_machine\">\n";
  const std::string rel = "../../" + kMeshDir;
  link_xml(o, m.frame, rel + "frame.stl");
  link_xml(o, m.grid, rel + "grid.stl");
  for (std::size_t k = 0; k < m.unit_y.size(); ++k) {
    const std::string n = std::to_string(k + 1);
    link_xml(o, m.cranks[k], rel + crank_mesh_file(k, m.unit_y.size()));
    LinkPart cp = m.unit.coupler, rk = m.unit.rocker;
    cp.name = "coupler_" + n;
    rk.name = "rocker_" + n;
    link_xml(o, cp, rel + "coupler.stl");
    link_xml(o, rk, rel + "rocker.stl");
  }
  link_xml(o, m.arm, rel + "arm.stl");
  link_xml(o, m.roller, rel + "roller.stl");
  joint_xml(o, "grid_mount", "fixed", "frame", "grid", Vec3::Zero(), 0.0, "");
  for (std::size_t k = 0; k < m.unit_y.size(); ++k) {
    const std::string n = std::to_string(k + 1);
    const FourBarPose q = pose(fb, m.phase[k]);
    const double y = m.unit_y[k] * 1e-3;
    // In-plane angles are about -y: URDF pitch (about +y) is minus the angle.
    joint_xml(o, "crank_" + n, "continuous", "frame", "crank_" + n, {0, y, 0}, -q.crank, "0 -1 0");
    joint_xml(o, "coupler_pin_" + n, "continuous", "crank_" + n, "coupler_" + n, {fb.a, 0, 0},
              -(q.coupler - q.crank), "0 -1 0");
    joint_xml(o, "rocker_" + n, "continuous", "frame", "rocker_" + n, {q.d.x, y, q.d.z}, -q.rocker,
              "0 -1 0");
  }
  joint_xml(o, "arm_pivot", "revolute", "frame", "arm", {m.pivot_x, 0, m.pivot_z}, 0.0, "0 1 0",
            limit_xml(rs.arm_lower_deg / kDeg, rs.arm_upper_deg / kDeg));
  joint_xml(o, "roller", "continuous", "arm", "roller", {m.press.roller_x, 0, m.press.roller_z},
            0.0, "0 1 0");
  o << "</robot>\n";
  return o.str();
}

}  // namespace

std::map<std::string, std::string> generate_m1_machine() {
  const M1Machine m = build_m1_machine();
  std::map<std::string, std::string> files;
  auto stl = [&](const LinkPart& l, const std::string& file) {
    files[kMeshDir + file] =
        stl_bytes(l.mesh, "tilth M1 machine, part " + file + ", millimetres (tools/meshgen)");
  };
  stl(m.frame, "frame.stl");
  stl(m.grid, "grid.stl");
  stl(m.cranks.front(), crank_mesh_file(0, m.cranks.size()));
  stl(m.cranks.back(), crank_mesh_file(m.cranks.size() - 1, m.cranks.size()));
  stl(m.unit.coupler, "coupler.stl");
  stl(m.unit.rocker, "rocker.stl");
  stl(m.arm, "arm.stl");
  stl(m.roller, "roller.stl");
  files[kUrdfPath] = urdf_text(m);
  return files;
}

std::string m1_machine_report_text(const M1Machine& m) {
  std::ostringstream o;
  char buf[256];
  auto line = [&](const char* fmt, auto... v) {
    std::snprintf(buf, sizeof buf, fmt, v...);
    o << buf << "\n";
  };
  o << "== m1_machine\n";
  for (std::size_t k = 0; k < m.unit_y.size(); ++k)
    line("unit %zu  y %8.1f mm  pair %d  crank angle at zero pose %7.1f deg", k + 1, m.unit_y[k],
         m.pair[k], m.phase[k] * kDeg);
  line("grid     %d bars of %.0f mm at %.0f mm pitch (gaps %.0f mm), lower ends at z %.0f mm",
       m.grid_bars, 2 * m.lay.grid_bar_r, m.lay.grid_pitch, m.lay.grid_pitch - 2 * m.lay.grid_bar_r,
       m.lay.grid_z0);
  line("roller   %.0f mm long, d %.0f mm; pivot P (%.0f, %.0f) mm, axis at (%.1f, %.1f) mm from P",
       m.press.s.roller_len, 2 * m.press.s.roller_r, m.lay.pivot_x, m.lay.pivot_z,
       m.press.roller_x * 1e3, m.press.roller_z * 1e3);
  double total = 0.0;
  std::vector<const LinkPart*> parts{&m.frame, &m.grid, &m.arm, &m.roller};
  for (const LinkPart& c : m.cranks) parts.push_back(&c);
  for (const LinkPart* l : parts) {
    total += l->mp.mass;
    line("%-8s mass %9.4f kg, com (%.5f, %.5f, %.5f) m, triangles %zu", l->name.c_str(), l->mp.mass,
         l->mp.com.x(), l->mp.com.y(), l->mp.com.z(), l->mesh.triangles.size());
  }
  const double unit_links = m.unit.coupler.mp.mass + m.unit.rocker.mp.mass;
  total += unit_links * static_cast<double>(m.unit_y.size());
  line("coupler + rocker %.4f kg per unit; machine %.2f kg in all", unit_links, total);
  return o.str();
}

}  // namespace tilth::meshgen

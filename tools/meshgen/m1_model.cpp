// The M1 shovel unit: part meshes, mass properties, URDF text and the generator report.
#include "m1_model.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

namespace tilth::meshgen {

namespace {

constexpr double kDeg = 180.0 / kPi;

// Frame: square tube along A->D (walls as four plates), a crossbar along y above A,
// bearing housings at A and D and the stub axle at D. World-aligned link frame at A.
TriMesh frame_mesh(const FourBar& fb, const M1Parts& p) {
  TriMesh m;
  const double phi = frame_angle(fb);
  const Pt2 u{std::cos(phi), std::sin(phi)};
  const Pt2 n{-u.z, u.x};
  const double d = fb.d * 1000.0;
  const double h = p.tube / 2, w = p.wall;
  const double yc = p.frame_plane_y;  // mm, tube centre plane, clear of the head plate (|y| <= 80)
  auto at = [&](double s, double t) { return Pt2{s * u.x + t * n.x, s * u.z + t * n.z}; };
  const double s0 = -190.0, s1 = d + 40.0;  // mm, tube ends along A->D
  const double sm = 0.5 * (s0 + s1), hs = 0.5 * (s1 - s0);
  add_prism_y(m, oriented_rect(at(sm, 0), u, hs, h), yc - h, yc - h + w);
  add_prism_y(m, oriented_rect(at(sm, 0), u, hs, h), yc + h - w, yc + h);
  add_prism_y(m, oriented_rect(at(sm, h - w / 2), u, hs, w / 2), yc - h + w, yc + h - w);
  add_prism_y(m, oriented_rect(at(sm, -h + w / 2), u, hs, w / 2), yc - h + w, yc + h - w);
  // Crossbar: the same section, along y, just beyond the tube's upper end.
  const double c0 = s0 - p.tube, yl = yc - p.crossbar_len / 2, yh = yc + p.crossbar_len / 2;
  add_prism_y(m, oriented_rect(at(c0 + w / 2, 0), u, w / 2, h), yl, yh);
  add_prism_y(m, oriented_rect(at(s0 - w / 2, 0), u, w / 2, h), yl, yh);
  add_prism_y(m, oriented_rect(at(c0 + p.tube / 2, h - w / 2), u, h - w, w / 2), yl, yh);
  add_prism_y(m, oriented_rect(at(c0 + p.tube / 2, -h + w / 2), u, h - w, w / 2), yl, yh);
  // Bearing housings (r 45 mm) on the mechanism side of the tube.
  const double y_housing = yc + h + p.housing_len;
  add_prism_y(m, regular_polygon(at(0, 0), 45.0, p.segments), yc + h, y_housing);
  add_prism_y(m, regular_polygon(at(d, 0), 45.0, p.segments), yc + h, y_housing);
  // Stub axle at D, up to the rocker hub.
  add_prism_y(m, regular_polygon(at(d, 0), 15.0, p.segments), y_housing, -55.0);
  return m;
}

}  // namespace

std::string num(double v) {
  if (std::abs(v) < 1e-12) v = 0.0;  // round-off noise (products of inertia, -0)
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

LinkPart steel_part(const std::string& name, TriMesh mesh) {
  LinkPart p;
  p.name = name;
  p.mp = mass_properties(mesh, kSteelDensity, 0.001);
  p.mesh = std::move(mesh);
  return p;
}

void link_xml(std::ostringstream& o, const LinkPart& l, const std::string& mesh_path) {
  const MassProps& mp = l.mp;
  const Mat3& j = mp.inertia;
  o << "  <link name=\"" << l.name << "\">\n"
    << "    <inertial>\n"
    << "      <origin xyz=\"" << num(mp.com.x()) << " " << num(mp.com.y()) << " " << num(mp.com.z())
    << "\" rpy=\"0 0 0\"/>\n"
    << "      <mass value=\"" << num(mp.mass) << "\"/>\n"
    << "      <inertia ixx=\"" << num(j(0, 0)) << "\" ixy=\"" << num(j(0, 1)) << "\" ixz=\""
    << num(j(0, 2)) << "\" iyy=\"" << num(j(1, 1)) << "\" iyz=\"" << num(j(1, 2)) << "\" izz=\""
    << num(j(2, 2)) << "\"/>\n"
    << "    </inertial>\n";
  for (const char* tag : {"visual", "collision"}) {
    o << "    <" << tag << ">\n"
      << "      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n"
      << "      <geometry>\n"
      << "        <mesh filename=\"" << mesh_path << "\" scale=\"0.001 0.001 0.001\"/>\n"
      << "      </geometry>\n"
      << "    </" << tag << ">\n";
  }
  o << "  </link>\n";
}

void joint_xml(std::ostringstream& o, const std::string& name, const std::string& type,
               const std::string& parent, const std::string& child, const Vec3& xyz, double pitch,
               const std::string& axis, const std::string& limit) {
  o << "  <joint name=\"" << name << "\" type=\"" << type << "\">\n"
    << "    <parent link=\"" << parent << "\"/>\n"
    << "    <child link=\"" << child << "\"/>\n"
    << "    <origin xyz=\"" << num(xyz.x()) << " " << num(xyz.y()) << " " << num(xyz.z())
    << "\" rpy=\"0 " << num(pitch) << " 0\"/>\n";
  if (!axis.empty()) o << "    <axis xyz=\"" << axis << "\"/>\n";
  if (!limit.empty()) o << "    " << limit << "\n";
  o << "  </joint>\n";
}

// Why effort and velocity: urdfdom requires them; tilth reads only lower and upper.
std::string limit_xml(double lower, double upper) {
  return "<limit lower=\"" + num(lower) + "\" upper=\"" + num(upper) +
         "\" effort=\"1000000\" velocity=\"100\"/>";
}

M1Unit build_unit(double psi, const M1Parts& parts) {
  M1Unit u;
  u.fb.psi = psi;
  u.parts = parts;
  const M1Parts& p = parts;
  const double a = u.fb.a * 1000, b = u.fb.b * 1000, c = u.fb.c * 1000, be = u.fb.be * 1000;
  const int half = p.segments / 2;
  const double t = p.bar_thick;
  TriMesh crank;
  add_prism_y(crank, stadium({0, 0}, {a, 0}, p.crank_r, half, false), t / 2 + 5, 1.5 * t + 5);
  add_prism_y(crank, regular_polygon({0, 0}, p.hub_r, p.segments), 1.5 * t + 5, 65.0);
  TriMesh coupler;
  const double f = be - p.head_length;  // mm, F along B->E
  add_prism_y(coupler, stadium({0, 0}, {f, 0}, p.coupler_r, half, true), -t / 2, t / 2);
  add_prism_y(
      coupler,
      oriented_rect({f + p.head_length / 2, 0}, {1, 0}, p.head_length / 2, p.head_thick / 2),
      -p.head_width / 2, p.head_width / 2);
  (void)b;
  TriMesh rocker;
  add_prism_y(rocker, stadium({0, 0}, {c, 0}, p.rocker_r, half, false), -1.5 * t - 5, -t / 2 - 5);
  add_prism_y(rocker, regular_polygon({0, 0}, p.rocker_hub_r, p.segments), -55.0, -1.5 * t - 5);
  u.frame = steel_part("frame", frame_mesh(u.fb, p));
  u.crank = steel_part("crank", std::move(crank));
  u.coupler = steel_part("coupler", std::move(coupler));
  u.rocker = steel_part("rocker", std::move(rocker));
  // Why these: SPEC M1 working depth 150 mm, travel 0.83 m/s, shovels at 180 r/min.
  u.cycle = analyse_cycle(u.fb, 0.150, 7200, 0.83, 180.0 * 2 * kPi / 60);
  return u;
}

namespace {

// The M1 meshes, from the URDF's folder (models/m1_tossing).
const std::string kM1MeshPath = "../../meshes/m1_tossing/";

}  // namespace

std::string urdf_text(const M1Unit& unit, const std::string& robot_name,
                      const std::string& frame_mesh_file, const std::string& note) {
  const FourBar& fb = unit.fb;
  const FourBarPose p0 = pose(fb, 0.0);
  const double phi_ad = frame_angle(fb);
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n"
    << "<!-- Generated by tools/meshgen (tilth_meshgen --out .); do not edit by hand.\n"
    << "     M1 tossing shovel unit, one crank-rocker four-bar (docs/models/m1_tossing.md).\n"
    << "     " << note << "\n"
    << "     Mount angle psi (A->D from straight down, + towards +x): " << num(fb.psi * kDeg)
    << " deg.\n"
    << "     All joint axes are (0 -1 0): a positive angle turns +x towards +z. The crank\n"
    << "     angle is SPEC's theta (0: A->B along A->D). Zero angles = assembled loop.\n"
    << "     Loop closure at C (declare in the scene): coupler point (" << num(fb.b)
    << ", 0, 0) m = rocker point (" << num(fb.c) << ", 0, 0) m.\n"
    << "     Tip E = coupler point (" << num(fb.be) << ", 0, 0) m. Zero-pose points in the frame"
    << " link (m):\n"
    << "     B (" << num(p0.b.x) << ", 0, " << num(p0.b.z) << "), C (" << num(p0.c.x) << ", 0, "
    << num(p0.c.z) << "), D (" << num(p0.d.x) << ", 0, " << num(p0.d.z) << "), E (" << num(p0.e.x)
    << ", 0, " << num(p0.e.z) << ").\n"
    << "     Meshes are in millimetres (scale 0.001), steel 7861 kg/m^3. -->\n"
    << "<robot name=\"" << robot_name << "\">\n";
  link_xml(o, unit.frame, kM1MeshPath + frame_mesh_file);
  link_xml(o, unit.crank, kM1MeshPath + "crank.stl");
  link_xml(o, unit.coupler, kM1MeshPath + "coupler.stl");
  link_xml(o, unit.rocker, kM1MeshPath + "rocker.stl");
  // In-plane angles are about -y: URDF pitch (about +y) is minus the angle.
  joint_xml(o, "crank", "continuous", "frame", "crank", Vec3::Zero(), -phi_ad, "0 -1 0");
  joint_xml(o, "coupler_pin", "continuous", "crank", "coupler", {fb.a, 0, 0},
            -(p0.coupler - p0.crank), "0 -1 0");
  joint_xml(o, "rocker", "continuous", "frame", "rocker", {p0.d.x, 0, p0.d.z}, -p0.rocker,
            "0 -1 0");
  o << "</robot>\n";
  return o.str();
}

std::map<std::string, std::string> generate_all() {
  const FourBar nominal;
  const double psi = solve_mount_angle(nominal, -25.0 / kDeg, 0.0);
  const M1Unit unit = build_unit(psi);
  const M1Unit vert = build_unit(0.0);
  const std::string mdir = "meshes/m1_tossing/", udir = "models/m1_tossing/";
  std::map<std::string, std::string> files;
  auto stl = [&](const LinkPart& l, const std::string& file) {
    files[mdir + file] =
        stl_bytes(l.mesh, "tilth M1 tossing unit, part " + file + ", millimetres (tools/meshgen)");
  };
  stl(unit.frame, "frame.stl");
  stl(vert.frame, "frame_ad_vertical.stl");
  stl(unit.crank, "crank.stl");
  stl(unit.coupler, "coupler.stl");
  stl(unit.rocker, "rocker.stl");
  files[udir + "m1_unit.urdf"] =
      urdf_text(unit, "m1_unit", "frame.stl",
                "Reference unit: frame bar mounted so that E's highest point is at D's height.");
  files[udir + "m1_unit_ad_vertical.urdf"] =
      urdf_text(vert, "m1_unit_ad_vertical", "frame_ad_vertical.stl",
                "Variant: frame bar A-D vertical (D straight below A), otherwise identical.");
  return files;
}

std::string report_text(const M1Unit& u, const std::string& title) {
  const CycleReport& r = u.cycle;
  const FourBarPose p0 = pose(u.fb, 0.0);
  std::ostringstream o;
  char buf[256];
  auto line = [&](const char* fmt, auto... v) {
    std::snprintf(buf, sizeof buf, fmt, v...);
    o << buf << "\n";
  };
  o << "== " << title << "\n";
  line("mount angle psi            %.6f deg (A->D from straight down, + towards travel +x)",
       u.fb.psi * kDeg);
  line("zero pose (mm)             B (%.3f, %.3f) C (%.3f, %.3f) D (%.3f, %.3f) E (%.3f, %.3f)",
       p0.b.x * 1e3, p0.b.z * 1e3, p0.c.x * 1e3, p0.c.z * 1e3, p0.d.x * 1e3, p0.d.z * 1e3,
       p0.e.x * 1e3, p0.e.z * 1e3);
  line("E height (mm above A)      max %.3f at theta %.2f deg, min %.3f at theta %.2f deg",
       r.e_z_max * 1e3, r.theta_top * kDeg, r.e_z_min * 1e3, r.theta_bottom * kDeg);
  line("E vertical range           %.3f mm (D at %.3f mm)", (r.e_z_max - r.e_z_min) * 1e3,
       p0.d.z * 1e3);
  line("E horizontal range         %.3f mm (x %.3f .. %.3f)", (r.e_x_max - r.e_x_min) * 1e3,
       r.e_x_min * 1e3, r.e_x_max * 1e3);
  line("head angle to horizontal   %.2f .. %.2f deg while E is in its lowest 150 mm",
       r.head_angle_min * kDeg, r.head_angle_max * kDeg);
  line(
      "entry (E falls through lowest+150 mm) theta %.2f deg: head %.2f deg to horizontal, "
      "path %.2f deg (frame), %.2f deg (soil, 0.83 m/s, 180 r/min)",
      r.theta_entry * kDeg, r.head_angle_entry * kDeg, r.path_angle_entry * kDeg,
      r.path_angle_entry_abs * kDeg);
  line("dx_E/dtheta in that band   %.1f .. %.1f mm/rad", r.e_vx_in_band_min * 1e3,
       r.e_vx_in_band_max * 1e3);
  line("pressure angle (SPEC)      max %.3f deg", r.pressure_spec_max * kDeg);
  line("pressure angle (90-mu)     max %.3f deg (mu = transmission angle BCD)",
       r.pressure_std_max * kDeg);
  line("collinear extended         theta %.3f deg, C z %.3f mm, E z %.3f mm",
       r.theta_extended * kDeg, r.c_z_extended * 1e3, r.e_z_extended * 1e3);
  line("collinear overlapped       theta %.3f deg, C z %.3f mm, E z %.3f mm",
       r.theta_overlapped * kDeg, r.c_z_overlapped * 1e3, r.e_z_overlapped * 1e3);
  line("C travel between them      %.3f mm; E %.3f mm", (r.c_z_overlapped - r.c_z_extended) * 1e3,
       (r.e_z_overlapped - r.e_z_extended) * 1e3);
  for (const LinkPart* l : {&u.frame, &u.crank, &u.coupler, &u.rocker}) {
    const Mat3& j = l->mp.inertia;
    line("%-8s mass %.4f kg, com (%.5f, %.5f, %.5f) m, triangles %zu", l->name.c_str(), l->mp.mass,
         l->mp.com.x(), l->mp.com.y(), l->mp.com.z(), l->mesh.triangles.size());
    line("         I (kg m^2) xx %.6g yy %.6g zz %.6g xy %.4g xz %.4g yz %.4g", j(0, 0), j(1, 1),
         j(2, 2), j(0, 1), j(0, 2), j(1, 2));
  }
  return o.str();
}

}  // namespace tilth::meshgen

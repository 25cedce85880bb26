// Rig models for the coupling scenes: part meshes (mm), mass properties, URDF text with the
// frames a scene author needs in each header, and the report (docs/models/rigs.md).
#include "test_rigs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <utility>
#include <vector>

namespace tilth::meshgen {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRad = kPi / 180.0;
const std::string kMeshDir = "meshes/rigs/";
const std::string kUrdfDir = "models/rigs/";

LinkPart finish(const std::string& name, TriMesh mesh) {
  LinkPart p;
  p.name = name;
  p.mp = mass_properties(mesh, kSteelDensity, 0.001);
  p.mesh = std::move(mesh);
  return p;
}

// Axis-aligned box [x0, x1] x [y0, y1] x [z0, z1] (mm) as one closed shell.
void add_box(TriMesh& m, double x0, double x1, double y0, double y1, double z0, double z1) {
  add_prism_y(
      m,
      oriented_rect({0.5 * (x0 + x1), 0.5 * (z0 + z1)}, {1, 0}, 0.5 * (x1 - x0), 0.5 * (z1 - z0)),
      y0, y1);
}

}  // namespace

Rigs build_rigs(const RigSizes& s) {
  Rigs r;
  r.s = s;
  // Tine rig: toolbar above the tine (frame link), tine plate with its lower edge at z = 0.
  TriMesh bar;
  add_box(bar, -s.toolbar / 2, s.toolbar / 2, -s.toolbar_len / 2, s.toolbar_len / 2, s.tine_height,
          s.tine_height + s.toolbar);
  r.tine_frame = finish("frame", std::move(bar));
  auto tine = [&](double width) {
    TriMesh m;
    add_box(m, -s.tine_thick / 2, s.tine_thick / 2, -width / 2, width / 2, 0.0, s.tine_height);
    return finish("tine", std::move(m));
  };
  r.tine = tine(s.tine_width);
  r.tine_50mm = tine(50.0);

  // Press roller: frame bar above the pivot P with two lugs down to it; the arm is a yoke
  // (two side plates P->R outside the roller's ends, joined by a cross tube at P).
  TriMesh pf;
  const double hb = s.press_bar / 2;
  add_box(pf, -hb, hb, -s.press_bar_len / 2, s.press_bar_len / 2, s.press_bar_z - hb,
          s.press_bar_z + hb);
  for (double side : {-1.0, 1.0}) {
    const double ya = side * s.lug_y, yb = side * (s.lug_y + s.lug_t);
    add_box(pf, -hb, hb, std::min(ya, yb), std::max(ya, yb), -hb, s.press_bar_z - hb);
  }
  r.press_frame = finish("frame", std::move(pf));
  const double a = s.arm_angle_deg * kRad;
  const Pt2 rc{-s.arm_length * std::cos(a), -s.arm_length * std::sin(a)};  // mm, axis R
  r.roller_x = rc.x * 1e-3;
  r.roller_z = rc.z * 1e-3;
  TriMesh arm;
  const double yi = s.arm_plate_y, yo = s.arm_plate_y + s.arm_plate_t;
  const auto plate = stadium({0, 0}, rc, s.arm_plate_r, s.small_segments, false);
  add_prism_y(arm, plate, -yo, -yi);
  add_prism_y(arm, regular_polygon({0, 0}, s.pivot_tube_r, 2 * s.small_segments), -yi, yi);
  add_prism_y(arm, plate, yi, yo);
  r.arm = finish("arm", std::move(arm));
  TriMesh roller;
  const double rl = s.roller_len / 2, w = s.roller_wall;
  add_prism_y(roller, regular_polygon({0, 0}, s.roller_r, s.roller_segments), -rl, rl);
  add_cavity_prism_y(roller, regular_polygon({0, 0}, s.roller_r - w, s.roller_segments), -rl + w,
                     rl - w);
  r.roller = finish("roller", std::move(roller));

  // Block: bottom face at z = 0, centred in x and y.
  TriMesh blk;
  add_box(blk, -s.block_x / 2, s.block_x / 2, -s.block_y / 2, s.block_y / 2, 0.0, s.block_z);
  r.block = finish("block", std::move(blk));

  // Wheel rig: two square axle stubs either side of the wheel (root), the wheel about y.
  TriMesh ax;
  const double ha = s.axle_side / 2;
  add_box(ax, -ha, ha, -s.axle_y1, -s.axle_y0, -ha, ha);
  add_box(ax, -ha, ha, s.axle_y0, s.axle_y1, -ha, ha);
  r.axle = finish("axle", std::move(ax));
  TriMesh wh;
  add_prism_y(wh, regular_polygon({0, 0}, s.wheel_r, s.wheel_segments), -s.wheel_width / 2,
              s.wheel_width / 2);
  r.wheel = finish("wheel", std::move(wh));
  return r;
}

namespace {

void link_xml(std::ostringstream& o, const LinkPart& l, const std::string& stl) {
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
      << "        <mesh filename=\"../../" << kMeshDir << stl
      << "\" scale=\"0.001 0.001 0.001\"/>\n"
      << "      </geometry>\n"
      << "    </" << tag << ">\n";
  }
  o << "  </link>\n";
}

// A joint with world-aligned child frame (rpy 0) at (x, 0, z) m in the parent; axis +y
// unless fixed; limits (rad) only for revolute joints.
void joint_xml(std::ostringstream& o, const std::string& name, const std::string& type,
               const std::string& parent, const std::string& child, double x, double z,
               double lower = 0.0, double upper = 0.0) {
  o << "  <joint name=\"" << name << "\" type=\"" << type << "\">\n"
    << "    <parent link=\"" << parent << "\"/>\n"
    << "    <child link=\"" << child << "\"/>\n"
    << "    <origin xyz=\"" << num(x) << " 0 " << num(z) << "\" rpy=\"0 0 0\"/>\n";
  if (type != "fixed") o << "    <axis xyz=\"0 1 0\"/>\n";
  // Why effort and velocity: urdfdom requires them; tilth reads only lower and upper.
  if (type == "revolute")
    o << "    <limit lower=\"" << num(lower) << "\" upper=\"" << num(upper)
      << "\" effort=\"1000000\" velocity=\"100\"/>\n";
  o << "  </joint>\n";
}

std::string header(const std::string& what) {
  return "<?xml version=\"1.0\"?>\n"
         "<!-- Generated by tools/meshgen (tilth_meshgen --out .); do not edit by hand.\n"
         "     " +
         what +
         "\n"
         "     Travel +x, up +z. Meshes in millimetres (scale 0.001), steel 7861 kg/m^3,\n"
         "     inertials from the meshes (docs/models/rigs.md). -->\n";
}

std::string tine_urdf(const Rigs& r, const LinkPart& tine, const std::string& name,
                      const std::string& stl, double width) {
  std::ostringstream o;
  o << header("Flat vertical tine " + num(width) + " mm wide (y), " + num(r.s.tine_thick) +
              " mm thick (x), " + num(r.s.tine_height) +
              " mm tall, on a toolbar.\n"
              "     Link 'tine' (fixed to the root 'frame', same axes): lower edge at z = 0 of\n"
              "     the frame origin, so working depth = bed surface z - frame origin z.\n"
              "     Tine faces at x = +/-" +
              num(r.s.tine_thick / 2) + " mm, y = +/-" + num(width / 2) +
              " mm. Couple link 'tine' to the bed.")
    << "<robot name=\"" << name << "\">\n";
  link_xml(o, r.tine_frame, "tine_frame.stl");
  link_xml(o, tine, stl);
  joint_xml(o, "tine_mount", "fixed", "frame", "tine", 0.0, 0.0);
  o << "</robot>\n";
  return o.str();
}

std::string press_urdf(const Rigs& r) {
  const RigSizes& s = r.s;
  const double bottom = r.roller_z - s.roller_r * 1e-3;
  std::ostringstream o;
  o << header(
           "Press roller on a swinging arm. Root 'frame' (origin at the arm pivot P);\n"
           "     'arm' on revolute 'arm_pivot' at P, axis +y: a positive angle lifts the\n"
           "     trailing roller; limits " +
           num(s.arm_lower_deg) + " .. +" + num(s.arm_upper_deg) +
           " deg about the zero pose (arm " + num(s.arm_angle_deg) +
           " deg below horizontal).\n"
           "     'roller' (d " +
           num(2 * s.roller_r) + " mm, " + num(s.roller_len) +
           " mm long, tube wall and end plates " + num(s.roller_wall) +
           " mm) on continuous 'roller', axis +y,\n"
           "     at R = (" +
           num(r.roller_x) + ", 0, " + num(r.roller_z) +
           ") m in 'arm': rolling forward (+x) is a positive speed, v = omega R.\n"
           "     Zero pose: roller bottom at z = " +
           num(bottom) + " m in 'frame' (below its origin). Couple link 'roller' to the bed.")
    << "<robot name=\"press_roller\">\n";
  link_xml(o, r.press_frame, "press_frame.stl");
  link_xml(o, r.arm, "press_arm.stl");
  link_xml(o, r.roller, "press_roller.stl");
  joint_xml(o, "arm_pivot", "revolute", "frame", "arm", 0.0, 0.0, s.arm_lower_deg * kRad,
            s.arm_upper_deg * kRad);
  joint_xml(o, "roller", "continuous", "arm", "roller", r.roller_x, r.roller_z);
  o << "</robot>\n";
  return o.str();
}

std::string block_urdf(const Rigs& r) {
  std::ostringstream o;
  o << header("Steel block " + num(r.s.block_x) + " x " + num(r.s.block_y) + " x " +
              num(r.s.block_z) +
              " mm (x, y, z), one link 'block' (root), centred in x and y,\n"
              "     bottom face at z = 0 of the link origin. Couple link 'block' to the bed.")
    << "<robot name=\"block\">\n";
  link_xml(o, r.block, "block.stl");
  o << "</robot>\n";
  return o.str();
}

std::string wheel_urdf(const Rigs& r) {
  const RigSizes& s = r.s;
  std::ostringstream o;
  o << header("Wheel d " + num(2 * s.wheel_r) + " mm (" + std::to_string(s.wheel_segments) +
              "-gon, vertices on r " + num(s.wheel_r) + " mm, one at the bottom), " +
              num(s.wheel_width) +
              " mm wide (y), on continuous 'wheel'\n"
              "     (axis +y, at the origin of the root 'axle'): rolling forward (+x) is a\n"
              "     positive speed, v = omega R. Wheel bottom at z = -" +
              num(s.wheel_r * 1e-3) + " m. Couple link 'wheel' to the bed.")
    << "<robot name=\"wheel\">\n";
  link_xml(o, r.axle, "wheel_axle.stl");
  link_xml(o, r.wheel, "wheel.stl");
  joint_xml(o, "wheel", "continuous", "axle", "wheel", 0.0, 0.0);
  o << "</robot>\n";
  return o.str();
}

}  // namespace

std::map<std::string, std::string> generate_rigs() {
  const Rigs r = build_rigs();
  std::map<std::string, std::string> files;
  auto stl = [&](const LinkPart& l, const std::string& file) {
    files[kMeshDir + file] =
        stl_bytes(l.mesh, "tilth rig part " + file + ", millimetres (tools/meshgen)");
  };
  stl(r.tine_frame, "tine_frame.stl");
  stl(r.tine, "tine.stl");
  stl(r.tine_50mm, "tine_50mm.stl");
  stl(r.press_frame, "press_frame.stl");
  stl(r.arm, "press_arm.stl");
  stl(r.roller, "press_roller.stl");
  stl(r.block, "block.stl");
  stl(r.axle, "wheel_axle.stl");
  stl(r.wheel, "wheel.stl");
  files[kUrdfDir + "tine.urdf"] = tine_urdf(r, r.tine, "tine", "tine.stl", r.s.tine_width);
  files[kUrdfDir + "tine_50mm.urdf"] =
      tine_urdf(r, r.tine_50mm, "tine_50mm", "tine_50mm.stl", 50.0);
  files[kUrdfDir + "press_roller.urdf"] = press_urdf(r);
  files[kUrdfDir + "block.urdf"] = block_urdf(r);
  files[kUrdfDir + "wheel.urdf"] = wheel_urdf(r);
  return files;
}

std::string rigs_report_text(const Rigs& r) {
  const RigSizes& s = r.s;
  std::ostringstream o;
  char buf[256];
  auto line = [&](const char* fmt, auto... v) {
    std::snprintf(buf, sizeof buf, fmt, v...);
    o << buf << "\n";
  };
  o << "== rigs\n";
  line("tine lower edge            z = 0 (frame origin); toolbar z %.0f .. %.0f mm", s.tine_height,
       s.tine_height + s.toolbar);
  const double a = s.arm_angle_deg * kRad;
  line("roller axis (zero pose)    (%.3f, 0, %.3f) mm from the pivot", r.roller_x * 1e3,
       r.roller_z * 1e3);
  line("roller bottom              zero %.3f mm, at lower stop %.3f mm, at upper stop %.3f mm",
       (r.roller_z * 1e3 - s.roller_r),
       -s.arm_length * std::sin(a - s.arm_lower_deg * kRad) - s.roller_r,
       -s.arm_length * std::sin(a - s.arm_upper_deg * kRad) - s.roller_r);
  const double h = kPi / s.wheel_segments;
  line("wheel radius               %.3f mm (vertices), %.3f mm (facet midpoints)", s.wheel_r,
       s.wheel_r * std::cos(h));
  const std::pair<const char*, const LinkPart*> parts[] = {{"tine_frame", &r.tine_frame},
                                                           {"tine", &r.tine},
                                                           {"tine_50mm", &r.tine_50mm},
                                                           {"press_frame", &r.press_frame},
                                                           {"press_arm", &r.arm},
                                                           {"press_roller", &r.roller},
                                                           {"block", &r.block},
                                                           {"wheel_axle", &r.axle},
                                                           {"wheel", &r.wheel}};
  for (const auto& [label, l] : parts) {
    const Mat3& j = l->mp.inertia;
    line("%-12s mass %.4f kg, com (%.5f, %.5f, %.5f) m, triangles %zu", label, l->mp.mass,
         l->mp.com.x(), l->mp.com.y(), l->mp.com.z(), l->mesh.triangles.size());
    line("             I (kg m^2) xx %.6g yy %.6g zz %.6g xy %.4g xz %.4g yz %.4g", j(0, 0),
         j(1, 1), j(2, 2), j(0, 1) + 0.0, j(0, 2) + 0.0, j(1, 2) + 0.0);
  }
  return o.str();
}

}  // namespace tilth::meshgen

// The M1 shovel unit as a URDF with STL parts: part shapes, mass properties, joint frames
// and the text of every generated file (written by main.cpp, checked by the tests).
#pragma once

#include <map>
#include <sstream>
#include <string>

#include "fourbar.h"
#include "mesh.h"

namespace tilth::meshgen {

constexpr double kSteelDensity = 7861.0;  // kg/m^3 (task brief)

// Part sizes in millimetres (assumptions; docs/models/m1_tossing.md explains each).
struct M1Parts {
  double head_length = 180.0;     // mm, flat shovel head before E, along B->E
  double head_width = 160.0;      // mm, across y
  double head_thick = 8.0;        // mm
  double bar_thick = 20.0;        // mm, crank/coupler/rocker plates, along y
  double crank_r = 30.0;          // mm, half-width of the crank arm
  double coupler_r = 22.0;        // mm, half-width of the coupler shank
  double rocker_r = 22.0;         // mm, half-width of the rocker
  double hub_r = 40.0;            // mm, crank hub at A
  double rocker_hub_r = 30.0;     // mm, rocker hub at D
  double tube = 60.0;             // mm, frame tube outer size
  double wall = 5.0;              // mm, frame tube wall
  double crossbar_len = 225.0;    // mm, frame crossbar along y (1350 mm / 6 units)
  double frame_plane_y = -150.0;  // mm, the frame tube's centre plane (y)
  double housing_len = 20.0;      // mm, bearing housings at A and D, along y
  int segments = 64;              // facets of a full circle
};

// One generated link: mesh in its link frame (mm) and its mass properties (SI, link frame).
struct LinkPart {
  std::string name;
  TriMesh mesh;
  MassProps mp;
};

// The generated unit: the linkage, the parts and the joint frames.
struct M1Unit {
  FourBar fb;
  M1Parts parts;
  LinkPart frame, crank, coupler, rocker;
  CycleReport cycle;
};

// Builds the unit for a frame bar at mount angle psi (rad, see FourBar).
M1Unit build_unit(double psi, const M1Parts& parts = {});

// URDF text; mesh_prefix is the path from the URDF folder to the meshes, frame_mesh the
// frame's STL file name (the frame differs between the two variants).
std::string urdf_text(const M1Unit& unit, const std::string& robot_name,
                      const std::string& frame_mesh, const std::string& note);

// Every generated file, by path relative to the repository root.
std::map<std::string, std::string> generate_all();

// The human-readable report printed by the generator (and pasted into the doc).
std::string report_text(const M1Unit& unit, const std::string& title);

// Formatting used for every number written into a URDF (12 significant digits).
std::string num(double v);

// A generated part of steel: mesh in mm, mass properties in SI from its volume.
LinkPart steel_part(const std::string& name, TriMesh mesh);

// A URDF <link> of a generated part: inertial from its mass properties, visual and
// collision from the STL at mesh_path (relative to the URDF's folder, mm, scale 0.001).
void link_xml(std::ostringstream& o, const LinkPart& l, const std::string& mesh_path);

// A URDF <joint> at xyz (m) in its parent whose child frame is turned by pitch (rad) about
// +y; `axis` ("0 -1 0") is left out when empty (fixed joints), `limit` is a whole <limit>
// element or empty.
void joint_xml(std::ostringstream& o, const std::string& name, const std::string& type,
               const std::string& parent, const std::string& child, const Vec3& xyz, double pitch,
               const std::string& axis, const std::string& limit = "");

// The <limit> of a revolute joint from lower to upper (rad).
std::string limit_xml(double lower, double upper);

}  // namespace tilth::meshgen

// The implement as a graph of rigid links and joints, read from URDF with its meshes
// loaded and scaled: the one description that Bullet, the DEM walls and the renderer share.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/vec.h"

namespace tilth::model {

// A triangle mesh in its geometry frame, in metres (the URDF scale already applied).
struct TriangleMesh {
  std::vector<Vec3> vertices;                 // m
  std::vector<std::array<int, 3>> triangles;  // vertex indices, counter-clockwise outward
  std::string source;                         // file it came from
};

struct Geometry {
  enum class Kind { kMesh, kBox, kCylinder, kSphere };
  Kind kind = Kind::kBox;
  Iso3 origin = Iso3::Identity();            // geometry frame in the link frame
  Vec3 size = Vec3::Zero();                  // box: full edge lengths (m)
  double radius = 0.0;                       // cylinder, sphere (m)
  double length = 0.0;                       // cylinder, along its z axis (m)
  std::shared_ptr<const TriangleMesh> mesh;  // kMesh
};

struct Link {
  std::string name;
  double mass = 0.0;            // kg
  Vec3 com = Vec3::Zero();      // m, centre of mass in the link frame
  Mat3 inertia = Mat3::Zero();  // kg m^2, about the centre of mass, link-frame axes
  std::vector<Geometry> collision;
  std::vector<Geometry> visual;
  int parent_joint = -1;  // index into Machine::joints; -1 for the root
};

struct Joint {
  enum class Type { kRevolute, kContinuous, kPrismatic, kFixed };
  std::string name;
  Type type = Type::kFixed;
  int parent = -1;                 // link index
  int child = -1;                  // link index
  Iso3 origin = Iso3::Identity();  // child link frame in the parent link frame at q = 0
  Vec3 axis = Vec3::UnitX();       // unit, in the child link frame
  std::optional<std::array<double, 2>> limits;  // rad or m (revolute, prismatic)
  double damping = 0.0;                         // URDF <dynamics damping>, N m s/rad or N s/m
  SourceLocation where;

  bool is_angular() const { return type == Type::kRevolute || type == Type::kContinuous; }
  bool moves() const { return type != Type::kFixed; }
};

struct Machine {
  std::string urdf;
  std::string name;
  std::vector<Link> links;
  std::vector<Joint> joints;
  int root = 0;
  std::vector<int> joint_order;  // joints parent-before-child

  int find_link(const std::string& name) const;   // -1 when absent
  int find_joint(const std::string& name) const;  // -1 when absent
  double total_mass() const;
};

// Reads a URDF and the meshes it names; throws InputError pointing into the URDF.
Machine load_urdf(const std::string& path);

}  // namespace tilth::model

// URDF -> Machine: links with inertia and geometry (meshes loaded through assimp), joints
// with origin, axis and limits; refuses what Bullet cannot take or URDF cannot express.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include <console_bridge/console.h>
#include <fmt/format.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Eigenvalues>

#include "model/machine.h"
#include "model/mesh_loader.h"

namespace tilth::model {

namespace fs = std::filesystem;

int Machine::find_link(const std::string& n) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == n) return static_cast<int>(i);
  return -1;
}

int Machine::find_joint(const std::string& n) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == n) return static_cast<int>(i);
  return -1;
}

double Machine::total_mass() const {
  double m = 0.0;
  for (const Link& l : links) m += l.mass;
  return m;
}

namespace {

// Collects urdfdom's console_bridge messages so they end up in our error, not on stderr.
class CaptureOutput : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

// The URDF text, to point messages at the element that caused them.
class UrdfText {
 public:
  explicit UrdfText(const std::string& path) : path_(path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    text_ = ss.str();
  }
  const std::string& text() const { return text_; }

  // Location of `<element ... name="name"`; the file alone when not found.
  SourceLocation find(const std::string& element, const std::string& name) const {
    std::size_t pos = 0;
    while ((pos = text_.find("<" + element, pos)) != std::string::npos) {
      std::size_t end = text_.find('>', pos);
      std::string tag = text_.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
      if (tag.find("name=\"" + name + "\"") != std::string::npos ||
          tag.find("name='" + name + "'") != std::string::npos)
        return at(pos);
      pos += element.size() + 1;
    }
    return {path_, 0, 0};
  }

  SourceLocation at(std::size_t offset) const {
    int line = 1, col = 1;
    for (std::size_t i = 0; i < offset && i < text_.size(); ++i) {
      if (text_[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    return {path_, line, col};
  }

 private:
  std::string path_;
  std::string text_;
};

Iso3 to_iso(const urdf::Pose& p) {
  Iso3 t = Iso3::Identity();
  t.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  t.linear() =
      Quat(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return t;
}

// package://pkg/rest -> the nearest ancestor folder named pkg (or holding pkg/), then rest;
// plain relative paths are relative to the URDF's folder.
std::string resolve_mesh_path(const std::string& filename, const fs::path& urdf_dir,
                              const SourceLocation& where) {
  std::string f = filename;
  if (f.rfind("file://", 0) == 0) f = f.substr(7);
  if (f.rfind("package://", 0) == 0) {
    std::string rest = f.substr(10);
    std::size_t slash = rest.find('/');
    if (slash == std::string::npos)
      throw InputError(where,
                       fmt::format("mesh '{}': package:// needs a package and a path", filename));
    std::string pkg = rest.substr(0, slash);
    std::string sub = rest.substr(slash + 1);
    for (fs::path dir =
             fs::absolute(urdf_dir.empty() ? fs::path(".") : urdf_dir).lexically_normal();
         !dir.empty(); dir = dir.parent_path()) {
      if (dir.filename() == pkg) return (dir / sub).lexically_normal().string();
      std::error_code ec;  // a name past the system's limit is no folder, not an exception
      if (fs::is_directory(dir / pkg, ec)) return (dir / pkg / sub).lexically_normal().string();
      if (dir == dir.parent_path()) break;
    }
    throw InputError(where, fmt::format("mesh '{}': no folder named '{}' above '{}'", filename, pkg,
                                        urdf_dir.string()));
  }
  fs::path p(f);
  if (p.is_relative()) p = urdf_dir / p;
  return p.lexically_normal().string();
}

Geometry to_geometry(const urdf::GeometrySharedPtr& g, const urdf::Pose& origin,
                     const fs::path& urdf_dir, const SourceLocation& where,
                     std::map<std::string, std::shared_ptr<const TriangleMesh>>& cache) {
  Geometry out;
  out.origin = to_iso(origin);
  switch (g->type) {
    case urdf::Geometry::BOX: {
      auto b = std::static_pointer_cast<urdf::Box>(g);
      out.kind = Geometry::Kind::kBox;
      out.size = Vec3(b->dim.x, b->dim.y, b->dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      auto c = std::static_pointer_cast<urdf::Cylinder>(g);
      out.kind = Geometry::Kind::kCylinder;
      out.radius = c->radius;
      out.length = c->length;
      break;
    }
    case urdf::Geometry::SPHERE: {
      out.kind = Geometry::Kind::kSphere;
      out.radius = std::static_pointer_cast<urdf::Sphere>(g)->radius;
      break;
    }
    case urdf::Geometry::MESH: {
      auto m = std::static_pointer_cast<urdf::Mesh>(g);
      out.kind = Geometry::Kind::kMesh;
      Vec3 scale(m->scale.x, m->scale.y, m->scale.z);
      std::string path = resolve_mesh_path(m->filename, urdf_dir, where);
      std::string key = fmt::format("{}|{}|{}|{}", path, scale.x(), scale.y(), scale.z());
      auto it = cache.find(key);
      if (it == cache.end())
        it =
            cache.emplace(key, std::make_shared<TriangleMesh>(load_mesh(path, scale, where))).first;
      out.mesh = it->second;
      break;
    }
  }
  return out;
}

}  // namespace

Machine load_urdf(const std::string& path) {
  UrdfText text(path);
  if (text.text().empty())
    throw InputError({path, 0, 0}, "cannot read URDF file (missing or empty)");
  CaptureOutput capture;
  urdf::ModelInterfaceSharedPtr model;
  {
    // console_bridge's handler is global: parse one URDF at a time.
    static std::mutex parse_mutex;
    std::lock_guard lock(parse_mutex);
    console_bridge::useOutputHandler(&capture);
    model = urdf::parseURDF(text.text());
    console_bridge::restorePreviousOutputHandler();
  }
  if (!model)
    throw InputError({path, 0, 0},
                     fmt::format("invalid URDF: {}",
                                 capture.messages.empty() ? "parse failed" : capture.messages));

  // URDF cannot express loops; a second joint onto the same child would silently duplicate it.
  std::map<std::string, std::vector<std::string>> parents_of;
  for (const auto& [name, j] : model->joints_) parents_of[j->child_link_name].push_back(name);
  for (auto& [child, joints] : parents_of)
    if (joints.size() > 1) {
      // Point at the joint written later in the file: the one that tries to close the loop.
      std::sort(joints.begin(), joints.end(), [&](const std::string& a, const std::string& b) {
        SourceLocation la = text.find("joint", a), lb = text.find("joint", b);
        return std::pair(la.line, la.column) < std::pair(lb.line, lb.column);
      });
      throw InputError(
          text.find("joint", joints[1]),
          fmt::format("link '{}' is the child of two joints ('{}' and '{}'): URDF cannot "
                      "close kinematic loops. Keep one joint in the URDF and close the "
                      "loop in the scene: machine.loops.NAME: {{link_a, point_a, link_b, "
                      "point_b}} (see docs/scene-format.md)",
                      child, joints[0], joints[1]));
    }

  Machine m;
  m.urdf = path;
  m.name = model->getName();
  fs::path dir = fs::path(path).parent_path();
  std::map<std::string, std::shared_ptr<const TriangleMesh>> cache;

  // Links in depth-first order from the root, so parents come before children.
  std::vector<urdf::LinkConstSharedPtr> order;
  std::vector<urdf::LinkConstSharedPtr> stack{model->getRoot()};
  while (!stack.empty()) {
    urdf::LinkConstSharedPtr l = stack.back();
    stack.pop_back();
    order.push_back(l);
    for (auto it = l->child_links.rbegin(); it != l->child_links.rend(); ++it) stack.push_back(*it);
  }
  for (const auto& l : order) {
    Link link;
    link.name = l->name;
    SourceLocation where = text.find("link", l->name);
    if (l->inertial) {
      link.mass = l->inertial->mass;
      Iso3 io = to_iso(l->inertial->origin);
      Mat3 I;
      I << l->inertial->ixx, l->inertial->ixy, l->inertial->ixz, l->inertial->ixy, l->inertial->iyy,
          l->inertial->iyz, l->inertial->ixz, l->inertial->iyz, l->inertial->izz;
      link.com = io.translation();
      link.inertia = io.linear() * I * io.linear().transpose();
      if (link.mass < 0.0 || !std::isfinite(link.mass))
        throw InputError(where, fmt::format("link '{}': mass must be >= 0", l->name));
      Eigen::SelfAdjointEigenSolver<Mat3> eig(link.inertia);
      if (eig.eigenvalues().minCoeff() < -1e-12 * std::max(1.0, eig.eigenvalues().maxCoeff()))
        throw InputError(
            where, fmt::format("link '{}': inertia tensor is not positive semi-definite", l->name));
    }
    for (const auto& c : l->collision_array)
      if (c && c->geometry)
        link.collision.push_back(to_geometry(c->geometry, c->origin, dir, where, cache));
    for (const auto& v : l->visual_array)
      if (v && v->geometry)
        link.visual.push_back(to_geometry(v->geometry, v->origin, dir, where, cache));
    m.links.push_back(std::move(link));
  }
  for (const auto& l : order) {
    if (!l->parent_joint) continue;
    const urdf::Joint& uj = *l->parent_joint;
    Joint j;
    j.name = uj.name;
    j.where = text.find("joint", uj.name);
    j.parent = m.find_link(uj.parent_link_name);
    j.child = m.find_link(uj.child_link_name);
    j.origin = to_iso(uj.parent_to_joint_origin_transform);
    Vec3 axis(uj.axis.x, uj.axis.y, uj.axis.z);
    switch (uj.type) {
      case urdf::Joint::REVOLUTE:
        j.type = Joint::Type::kRevolute;
        break;
      case urdf::Joint::CONTINUOUS:
        j.type = Joint::Type::kContinuous;
        break;
      case urdf::Joint::PRISMATIC:
        j.type = Joint::Type::kPrismatic;
        break;
      case urdf::Joint::FIXED:
        j.type = Joint::Type::kFixed;
        break;
      default:
        throw InputError(j.where, fmt::format("joint '{}': type not supported (use revolute, "
                                              "continuous, prismatic or fixed)",
                                              uj.name));
    }
    if (j.moves()) {
      if (axis.norm() < 1e-12)
        throw InputError(j.where, fmt::format("joint '{}': zero axis", uj.name));
      j.axis = axis.normalized();
    }
    if ((j.type == Joint::Type::kRevolute || j.type == Joint::Type::kPrismatic) && uj.limits) {
      if (uj.limits->lower > uj.limits->upper)
        throw InputError(j.where,
                         fmt::format("joint '{}': lower limit above upper limit", uj.name));
      if (uj.limits->lower < uj.limits->upper)
        j.limits = std::array<double, 2>{uj.limits->lower, uj.limits->upper};
    }
    if (uj.dynamics) j.damping = uj.dynamics->damping;
    int ji = static_cast<int>(m.joints.size());
    m.links[j.child].parent_joint = ji;
    if (j.moves() && m.links[j.child].mass <= 0.0)
      throw InputError(
          text.find("link", l->name),
          fmt::format("link '{}' moves on joint '{}' but has no mass: give it an <inertial>",
                      l->name, uj.name));
    m.joints.push_back(std::move(j));
    m.joint_order.push_back(ji);
  }
  m.root = 0;
  if (m.links[0].mass <= 0.0)
    throw InputError(
        text.find("link", m.links[0].name),
        fmt::format("root link '{}' has no mass: the hitch pulls it, give it an <inertial>",
                    m.links[0].name));
  return m;
}

}  // namespace tilth::model

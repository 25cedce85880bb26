// Closed triangle meshes: prism construction, STL bytes, closedness, mass properties.
#include "mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace tilth::meshgen {

void add_prism_y(TriMesh& mesh, const std::vector<Pt2>& polygon, double y0, double y1) {
  const int n = static_cast<int>(polygon.size());
  if (n < 3 || !(y0 < y1)) throw std::invalid_argument("add_prism_y: bad polygon or y range");
  const int base = static_cast<int>(mesh.vertices.size());
  for (const Pt2& p : polygon) mesh.vertices.emplace_back(p.x, y0, p.z);
  for (const Pt2& p : polygon) mesh.vertices.emplace_back(p.x, y1, p.z);
  const int shell = mesh.shells++;
  auto tri = [&](int a, int b, int c) {
    mesh.triangles.push_back({base + a, base + b, base + c});
    mesh.shell_of_triangle.push_back(shell);
  };
  // Why this order: a polygon counter-clockwise in (x right, z up) has its (x, z) cross
  // product along -y, so the y0 cap (outward -y) keeps the order and the y1 cap reverses it.
  for (int i = 1; i + 1 < n; ++i) tri(0, i, i + 1);
  for (int i = 1; i + 1 < n; ++i) tri(n, n + i + 1, n + i);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    tri(i, n + i, n + j);
    tri(i, n + j, j);
  }
}

void add_cavity_prism_y(TriMesh& mesh, const std::vector<Pt2>& polygon, double y0, double y1) {
  const size_t first = mesh.triangles.size();
  add_prism_y(mesh, polygon, y0, y1);
  for (size_t t = first; t < mesh.triangles.size(); ++t)
    std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
}

void add_box(TriMesh& m, double x0, double x1, double y0, double y1, double z0, double z1) {
  add_prism_y(
      m,
      oriented_rect({0.5 * (x0 + x1), 0.5 * (z0 + z1)}, {1, 0}, 0.5 * (x1 - x0), 0.5 * (z1 - z0)),
      y0, y1);
}

void append_mesh(TriMesh& into, const TriMesh& part, const Vec3& offset) {
  const int base = static_cast<int>(into.vertices.size());
  for (const Vec3& v : part.vertices) into.vertices.push_back(v + offset);
  for (const auto& t : part.triangles)
    into.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  for (int s : part.shell_of_triangle) into.shell_of_triangle.push_back(s + into.shells);
  into.shells += part.shells;
}

void add_swept_section(TriMesh& mesh, const std::vector<std::vector<Vec3>>& stations) {
  const std::size_t nc = stations.empty() ? 0 : stations[0].size();
  if (stations.size() < 2 || nc < 3)
    throw std::invalid_argument("add_swept_section: two stations of three corners at least");
  for (const auto& st : stations)
    if (st.size() != nc) throw std::invalid_argument("add_swept_section: corner counts differ");
  const int n = static_cast<int>(stations.size()) - 1;
  const int c_n = static_cast<int>(nc);
  const int base = static_cast<int>(mesh.vertices.size());
  for (const auto& st : stations)
    for (const Vec3& p : st) mesh.vertices.push_back(p);
  const int shell = mesh.shells++;
  const std::size_t first = mesh.triangles.size();
  auto v = [&](int i, int c) { return base + c_n * i + c; };
  auto tri = [&](int a, int b, int c) {
    mesh.triangles.push_back({a, b, c});
    mesh.shell_of_triangle.push_back(shell);
  };
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < c_n; ++c) {
      const int d = (c + 1) % c_n;
      // Why the third side (c = 2) takes the other diagonal: a twisted sweep's quads (a screw
      // flight's faces) split along opposite diagonals bulge apart and thicken the flight by
      // 13 % (SPEC M4's, 72 chords a turn); along parallel ones they stay t apart.
      if (c == 2) {
        tri(v(i, c), v(i + 1, c), v(i, d));
        tri(v(i + 1, c), v(i + 1, d), v(i, d));
      } else {
        tri(v(i, c), v(i + 1, c), v(i + 1, d));
        tri(v(i, c), v(i + 1, d), v(i, d));
      }
    }
  // End caps as fans (the sections are convex).
  for (int c = 1; c + 1 < c_n; ++c) tri(v(0, 0), v(0, c), v(0, c + 1));
  for (int c = 1; c + 1 < c_n; ++c) tri(v(n, 0), v(n, c + 1), v(n, c));
  // Why a sign test: the winding above is outward for one handedness of the sweep; the
  // shell's signed volume says which, and a negative one is turned inside out.
  double six_v = 0.0;
  for (std::size_t t = first; t < mesh.triangles.size(); ++t) {
    const auto& [a, b, c] = mesh.triangles[t];
    six_v += mesh.vertices[static_cast<std::size_t>(a)].dot(
        mesh.vertices[static_cast<std::size_t>(b)].cross(
            mesh.vertices[static_cast<std::size_t>(c)]));
  }
  if (six_v < 0.0)
    for (std::size_t t = first; t < mesh.triangles.size(); ++t)
      std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
}

void add_helical_flight(TriMesh& mesh, double r_in, double r_out, double thickness, double pitch,
                        double turns, double phase, double y_start, int segments_per_turn) {
  if (!(0.0 <= r_in && r_in < r_out) || !(thickness > 0.0) || !(turns > 0.0) ||
      segments_per_turn < 3)
    throw std::invalid_argument("add_helical_flight: bad sizes");
  const int n = std::max(1, static_cast<int>(std::ceil(turns * segments_per_turn)));
  // The section's corners (radius, axial offset), in order around it.
  const std::array<std::pair<double, double>, 4> corner{{{r_in, -0.5 * thickness},
                                                         {r_out, -0.5 * thickness},
                                                         {r_out, 0.5 * thickness},
                                                         {r_in, 0.5 * thickness}}};
  std::vector<std::vector<Vec3>> stations;
  for (int i = 0; i <= n; ++i) {
    const double f = turns * static_cast<double>(i) / n;
    const double a = phase + 2.0 * std::numbers::pi * f;
    std::vector<Vec3>& st = stations.emplace_back();
    for (const auto& [r, dy] : corner)
      st.emplace_back(r * std::cos(a), y_start + pitch * f + dy, r * std::sin(a));
  }
  add_swept_section(mesh, stations);
}

std::vector<Pt2> regular_polygon(Pt2 centre, double radius, int segments) {
  std::vector<Pt2> p;
  for (int i = 0; i < segments; ++i) {
    const double t = 2.0 * std::numbers::pi * i / segments;
    p.push_back({centre.x + radius * std::cos(t), centre.z + radius * std::sin(t)});
  }
  return p;
}

std::vector<Pt2> oriented_rect(Pt2 centre, Pt2 u, double hu, double hn) {
  const double len = std::hypot(u.x, u.z);
  const Pt2 e{u.x / len, u.z / len};
  const Pt2 n{-e.z, e.x};
  auto at = [&](double su, double sn) {
    return Pt2{centre.x + su * e.x + sn * n.x, centre.z + su * e.z + sn * n.z};
  };
  return {at(-hu, -hn), at(hu, -hn), at(hu, hn), at(-hu, hn)};
}

std::vector<Pt2> stadium(Pt2 p, Pt2 q, double r, int segments_per_half, bool square_end) {
  const double base = std::atan2(q.z - p.z, q.x - p.x);
  std::vector<Pt2> out;
  const double pi = std::numbers::pi;
  // End q: from -90 deg to +90 deg about the p->q direction (counter-clockwise).
  if (square_end) {
    const double c = std::cos(base), s = std::sin(base);
    out.push_back({q.x + r * s, q.z - r * c});
    out.push_back({q.x - r * s, q.z + r * c});
  } else {
    for (int i = 0; i <= segments_per_half; ++i) {
      const double t = base - pi / 2 + pi * i / segments_per_half;
      out.push_back({q.x + r * std::cos(t), q.z + r * std::sin(t)});
    }
  }
  // End p: from +90 deg to +270 deg.
  for (int i = 0; i <= segments_per_half; ++i) {
    const double t = base + pi / 2 + pi * i / segments_per_half;
    out.push_back({p.x + r * std::cos(t), p.z + r * std::sin(t)});
  }
  return out;
}

namespace {

// Eberly (2002), "Subexpressions" of the polynomial integrals over one triangle.
void subexpressions(double w0, double w1, double w2, double& f1, double& f2, double& f3, double& g0,
                    double& g1, double& g2) {
  const double temp0 = w0 + w1;
  f1 = temp0 + w2;
  const double temp1 = w0 * w0;
  const double temp2 = temp1 + w1 * temp0;
  f2 = temp2 + w2 * f1;
  f3 = w0 * temp1 + w1 * temp2 + w2 * f2;
  g0 = f2 + w0 * (f1 + w0);
  g1 = f2 + w1 * (f1 + w1);
  g2 = f2 + w2 * (f1 + w2);
}

}  // namespace

MassProps mass_properties(const TriMesh& mesh, double density, double scale) {
  double in[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (const auto& t : mesh.triangles) {
    const Vec3 p0 = mesh.vertices[t[0]] * scale;
    const Vec3 p1 = mesh.vertices[t[1]] * scale;
    const Vec3 p2 = mesh.vertices[t[2]] * scale;
    const Vec3 d = (p1 - p0).cross(p2 - p0);
    double f1x, f2x, f3x, g0x, g1x, g2x, f1y, f2y, f3y, g0y, g1y, g2y, f1z, f2z, f3z, g0z, g1z, g2z;
    subexpressions(p0.x(), p1.x(), p2.x(), f1x, f2x, f3x, g0x, g1x, g2x);
    subexpressions(p0.y(), p1.y(), p2.y(), f1y, f2y, f3y, g0y, g1y, g2y);
    subexpressions(p0.z(), p1.z(), p2.z(), f1z, f2z, f3z, g0z, g1z, g2z);
    in[0] += d.x() * f1x;
    in[1] += d.x() * f2x;
    in[2] += d.y() * f2y;
    in[3] += d.z() * f2z;
    in[4] += d.x() * f3x;
    in[5] += d.y() * f3y;
    in[6] += d.z() * f3z;
    in[7] += d.x() * (p0.y() * g0x + p1.y() * g1x + p2.y() * g2x);
    in[8] += d.y() * (p0.z() * g0y + p1.z() * g1y + p2.z() * g2y);
    in[9] += d.z() * (p0.x() * g0z + p1.x() * g1z + p2.x() * g2z);
  }
  const double mult[10] = {1.0 / 6,  1.0 / 24, 1.0 / 24,  1.0 / 24,  1.0 / 60,
                           1.0 / 60, 1.0 / 60, 1.0 / 120, 1.0 / 120, 1.0 / 120};
  for (int i = 0; i < 10; ++i) in[i] *= mult[i];
  MassProps mp;
  mp.volume = in[0];
  mp.mass = density * in[0];
  if (in[0] <= 0.0) throw std::runtime_error("mass_properties: non-positive volume");
  const Vec3 c(in[1] / in[0], in[2] / in[0], in[3] / in[0]);
  mp.com = c;
  // Second moments about the origin, then shifted to the centre of mass (parallel axes).
  const double xx = in[4] - in[0] * c.x() * c.x();
  const double yy = in[5] - in[0] * c.y() * c.y();
  const double zz = in[6] - in[0] * c.z() * c.z();
  const double xy = in[7] - in[0] * c.x() * c.y();
  const double yz = in[8] - in[0] * c.y() * c.z();
  const double zx = in[9] - in[0] * c.z() * c.x();
  Mat3 j;
  j << yy + zz, -xy, -zx, -xy, zz + xx, -yz, -zx, -yz, xx + yy;
  mp.inertia = density * j;
  return mp;
}

namespace {

using Key = std::tuple<double, double, double>;

// Edge counts per directed edge after merging vertices with identical coordinates.
std::map<std::pair<int, int>, int> directed_edges(const TriMesh& mesh, int shell) {
  std::map<Key, int> ids;
  std::vector<int> id(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& v = mesh.vertices[i];
    id[i] = ids.try_emplace(Key{v.x(), v.y(), v.z()}, static_cast<int>(ids.size())).first->second;
  }
  std::map<std::pair<int, int>, int> edges;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (shell >= 0 && mesh.shell_of_triangle[t] != shell) continue;
    const auto& tr = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) ++edges[{id[tr[k]], id[tr[(k + 1) % 3]]}];
  }
  return edges;
}

}  // namespace

bool shells_closed(const TriMesh& mesh, std::string* why) {
  for (int s = 0; s < mesh.shells; ++s) {
    const auto edges = directed_edges(mesh, s);
    for (const auto& [e, count] : edges) {
      const auto rev = edges.find({e.second, e.first});
      if (count != 1 || rev == edges.end() || rev->second != 1) {
        if (why) *why = "shell " + std::to_string(s) + ": edge not used once in each direction";
        return false;
      }
    }
  }
  return true;
}

bool edges_balanced(const TriMesh& mesh, std::string* why) {
  const auto edges = directed_edges(mesh, -1);
  for (const auto& [e, count] : edges) {
    const auto rev = edges.find({e.second, e.first});
    if (rev == edges.end() || rev->second != count) {
      if (why) *why = "edge used unequally in the two directions";
      return false;
    }
  }
  return true;
}

namespace {

void put_f32(std::string& s, double v) {
  const float f = static_cast<float>(v);
  char b[4];
  std::memcpy(b, &f, 4);  // x86-64 and aarch64 are little-endian, as STL requires
  s.append(b, 4);
}

float get_f32(const std::string& s, size_t at) {
  float f;
  std::memcpy(&f, s.data() + at, 4);
  return f;
}

}  // namespace

std::string stl_bytes(const TriMesh& mesh, const std::string& header) {
  std::string s(80, ' ');
  s.replace(0, std::min<size_t>(header.size(), 80), header.substr(0, 80));
  const auto n = static_cast<std::uint32_t>(mesh.triangles.size());
  for (int k = 0; k < 4; ++k) s.push_back(static_cast<char>((n >> (8 * k)) & 0xffu));
  for (const auto& t : mesh.triangles) {
    // Why float first: the normal must match the vertices that the file actually holds.
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = mesh.vertices[t[k]].cast<float>().cast<double>();
    Vec3 nrm = (p[1] - p[0]).cross(p[2] - p[0]);
    if (nrm.norm() > 0) nrm.normalize();
    for (int k = 0; k < 3; ++k) put_f32(s, nrm[k]);
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k) put_f32(s, p[v][k]);
    s.push_back('\0');
    s.push_back('\0');
  }
  return s;
}

TriMesh read_stl(const std::string& bytes) {
  if (bytes.size() < 84) throw std::runtime_error("read_stl: too short");
  std::uint32_t n = 0;
  for (int k = 0; k < 4; ++k)
    n |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[80 + k])) << (8 * k);
  if (bytes.size() != 84 + 50 * static_cast<size_t>(n))
    throw std::runtime_error("read_stl: size does not match the triangle count");
  TriMesh m;
  m.shells = 1;
  for (std::uint32_t t = 0; t < n; ++t) {
    const size_t at = 84 + 50 * static_cast<size_t>(t) + 12;
    const int base = static_cast<int>(m.vertices.size());
    for (int v = 0; v < 3; ++v)
      m.vertices.emplace_back(get_f32(bytes, at + 12 * v), get_f32(bytes, at + 12 * v + 4),
                              get_f32(bytes, at + 12 * v + 8));
    m.triangles.push_back({base, base + 1, base + 2});
    m.shell_of_triangle.push_back(0);
  }
  return m;
}

}  // namespace tilth::meshgen

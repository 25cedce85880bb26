#include "post/vtk_xml.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "post/json.h"
#include "post/markup.h"

namespace tilth::post {

namespace {

// A block of the appended section: its bytes, written after a UInt64 byte count.
struct Block {
  const void* data;
  std::uint64_t bytes;
};

class AppendedWriter {
 public:
  // Declares an array in the header and queues its bytes; returns the DataArray element.
  std::string array(const char* type, const std::string& name, int components, const void* data,
                    std::uint64_t bytes) {
    std::string xml = fmt::format(
        R"(<DataArray type="{}" Name="{}" NumberOfComponents="{}" format="appended" offset="{}"/>)",
        type, escape_markup(name), components, offset_);
    blocks_.push_back({data, bytes});
    offset_ += sizeof(std::uint64_t) + bytes;
    return xml + "\n";
  }
  std::string array(const VtpArray& a) {
    return a.integer ? array("Int32", a.name, a.components, a.ints.data(),
                             a.ints.size() * sizeof(std::int32_t))
                     : array("Float64", a.name, a.components, a.reals.data(),
                             a.reals.size() * sizeof(double));
  }
  const std::vector<Block>& blocks() const { return blocks_; }

 private:
  std::vector<Block> blocks_;
  std::uint64_t offset_ = 0;
};

// VTK's ascii encoding of a string array: each string's bytes as numbers, NUL-ended.
std::string string_array(const VtpPolyData::Strings& s) {
  std::string xml =
      fmt::format(R"(<DataArray type="String" Name="{}" NumberOfTuples="{}" format="ascii">)",
                  escape_markup(s.name), s.values.size());
  for (const std::string& v : s.values) {
    for (unsigned char c : v) xml += fmt::format("{} ", static_cast<int>(c));
    xml += "0 ";
  }
  return xml + "</DataArray>\n";
}

void check_sizes(const VtpPolyData& d) {
  if (d.points.size() % 3 != 0 || d.triangles.size() % 3 != 0)
    throw std::logic_error("write_vtp: points and triangles come in threes");
  const std::size_t n = d.point_count(), cells = d.triangles.size() / 3;
  for (const VtpArray& a : d.point_data)
    if ((a.integer ? a.ints.size() : a.reals.size()) != n * static_cast<std::size_t>(a.components))
      throw std::logic_error("write_vtp: point array '" + a.name + "' has the wrong size");
  for (const VtpArray& a : d.cell_data)
    if ((a.integer ? a.ints.size() : a.reals.size()) !=
        cells * static_cast<std::size_t>(a.components))
      throw std::logic_error("write_vtp: cell array '" + a.name + "' has the wrong size");
}

}  // namespace

VtpArray& VtpPolyData::add_point_reals(std::string name, int components) {
  VtpArray& a = point_data.emplace_back();
  a.name = std::move(name);
  a.components = components;
  a.reals.reserve(point_count() * static_cast<std::size_t>(components));
  return a;
}

VtpArray& VtpPolyData::add_point_ints(std::string name) {
  VtpArray& a = point_data.emplace_back();
  a.name = std::move(name);
  a.integer = true;
  a.ints.reserve(point_count());
  return a;
}

void write_vtp(const std::string& path, const VtpPolyData& d) {
  check_sizes(d);
  const auto n = static_cast<std::int32_t>(d.point_count());
  const std::size_t triangles = d.triangles.size() / 3;
  // Cell connectivity: vertex cells are 0..n-1 with offsets 1..n; triangles 3 each.
  std::vector<std::int32_t> vert_conn, vert_offsets, poly_offsets;
  if (d.vertex_per_point) {
    vert_conn.resize(static_cast<std::size_t>(n));
    vert_offsets.resize(static_cast<std::size_t>(n));
    for (std::int32_t i = 0; i < n; ++i) {
      vert_conn[static_cast<std::size_t>(i)] = i;
      vert_offsets[static_cast<std::size_t>(i)] = i + 1;
    }
  }
  poly_offsets.resize(triangles);
  for (std::size_t t = 0; t < triangles; ++t)
    poly_offsets[t] = static_cast<std::int32_t>(3 * t + 3);

  AppendedWriter w;
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n<PolyData>\n";
  if (!d.field_strings.empty()) {
    xml += "<FieldData>\n";
    for (const auto& s : d.field_strings) xml += string_array(s);
    xml += "</FieldData>\n";
  }
  xml += fmt::format(
      "<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"0\" "
      "NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n",
      n, d.vertex_per_point ? n : 0, triangles);
  xml += "<PointData>\n";
  for (const VtpArray& a : d.point_data) xml += w.array(a);
  xml += "</PointData>\n<CellData>\n";
  for (const VtpArray& a : d.cell_data) xml += w.array(a);
  xml += "</CellData>\n<Points>\n";
  xml += w.array("Float64", "Points", 3, d.points.data(), d.points.size() * sizeof(double));
  xml += "</Points>\n";
  auto cells = [&](const char* tag, const std::vector<std::int32_t>& conn,
                   const std::vector<std::int32_t>& offsets) {
    xml += fmt::format("<{}>\n", tag);
    xml += w.array("Int32", "connectivity", 1, conn.data(), conn.size() * sizeof(std::int32_t));
    xml += w.array("Int32", "offsets", 1, offsets.data(), offsets.size() * sizeof(std::int32_t));
    xml += fmt::format("</{}>\n", tag);
  };
  cells("Verts", vert_conn, vert_offsets);
  cells("Polys", d.triangles, poly_offsets);
  xml += "</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_";

  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(fmt::format("cannot write {}: {}", tmp, std::strerror(errno)));
  bool ok = std::fwrite(xml.data(), 1, xml.size(), f) == xml.size();
  // The appended section: each block as its UInt64 byte count, then its bytes (little-endian
  // on every platform tilth builds for).
  for (const Block& b : w.blocks()) {
    ok = ok && std::fwrite(&b.bytes, sizeof(b.bytes), 1, f) == 1;
    if (b.bytes > 0) ok = ok && std::fwrite(b.data, 1, b.bytes, f) == b.bytes;
  }
  const char tail[] = "\n</AppendedData>\n</VTKFile>\n";
  ok = ok && std::fwrite(tail, 1, sizeof(tail) - 1, f) == sizeof(tail) - 1;
  const int err = ok ? 0 : errno;
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) {
    std::filesystem::remove(tmp);
    throw std::runtime_error(
        fmt::format("cannot write {}: {}", path, std::strerror(err ? err : errno)));
  }
  std::filesystem::rename(tmp, path);
}

PvdCollection::PvdCollection(std::string path) : path_(std::move(path)) {}

void PvdCollection::add(double time, const std::string& file) {
  entries_.push_back({time, file});
  write();
}

void PvdCollection::write_state(ByteWriter& out) const {
  out.put(static_cast<std::uint64_t>(entries_.size()));
  for (const Entry& e : entries_) {
    out.put(e.time);
    out.put_string(e.file);
  }
}

void PvdCollection::read_state(ByteReader& in) {
  entries_.resize(in.get_count(1u << 30, "holds an impossible number of ParaView entries"));
  for (Entry& e : entries_) {
    e.time = in.get<double>();
    e.file = in.get_string();
  }
  write();
}

void PvdCollection::write() const {
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "<Collection>\n";
  for (const Entry& e : entries_)
    xml += fmt::format("<DataSet timestep=\"{:.17g}\" part=\"0\" file=\"{}\"/>\n", e.time,
                       escape_markup(e.file));
  xml += "</Collection>\n</VTKFile>\n";
  write_atomically(path_, xml);
}

}  // namespace tilth::post

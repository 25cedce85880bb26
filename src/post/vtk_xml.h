// ParaView's formats, written directly: VTK XML PolyData (.vtp, appended raw binary) and
// the .pvd collection that makes a time series of them. Why not VTK's own writers:
// docs/decisions.md, "ParaView output". Both are read back by VTK's reader in the tests.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/byte_io.h"

namespace tilth::post {

// One named array of point or cell values: reals (Float64) or integers (Int32).
struct VtpArray {
  std::string name;
  int components = 1;
  std::vector<double> reals;       // components per tuple, interleaved
  std::vector<std::int32_t> ints;  // components per tuple, when `integer`
  bool integer = false;
};

// Points with one vertex cell each (particles) and/or triangles (meshes), their arrays,
// and string field data (names of the links, of the materials).
struct VtpPolyData {
  std::vector<double> points;           // m, x y z per point
  bool vertex_per_point = false;        // one vertex cell per point (particles)
  std::vector<std::int32_t> triangles;  // 3 point indices per triangle
  std::vector<VtpArray> point_data;
  std::vector<VtpArray> cell_data;  // per triangle (vertex cells take none)
  struct Strings {
    std::string name;
    std::vector<std::string> values;
  };
  std::vector<Strings> field_strings;

  std::size_t point_count() const { return points.size() / 3; }
  VtpArray& add_point_reals(std::string name, int components = 1);
  VtpArray& add_point_ints(std::string name);
};

// Writes `data` as PATH (a temporary name renamed over it: a killed run never leaves half a
// file). Throws std::runtime_error naming the path when it cannot be written (a full disk).
void write_vtp(const std::string& path, const VtpPolyData& data);

// A ParaView collection (.pvd): one data set file per time, rewritten whole (atomically)
// at each addition, so the series on disk is always valid and complete so far.
class PvdCollection {
 public:
  explicit PvdCollection(std::string path);
  // `file`: relative to the collection's folder.
  void add(double time, const std::string& file);
  std::size_t size() const { return entries_.size(); }
  // Checkpoints: the entries; reading them back rewrites the collection file (a killed run
  // may have added entries past its last checkpoint).
  void write_state(ByteWriter& out) const;
  void read_state(ByteReader& in);

 private:
  struct Entry {
    double time;
    std::string file;
  };
  void write() const;  // the collection file, atomically
  std::string path_;
  std::vector<Entry> entries_;
};

}  // namespace tilth::post

#include "couple/checkpoint.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include "core/byte_io.h"
#include "core/error.h"

namespace tilth::couple {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'T', 'I', 'L', 'T', 'H', 'C', 'K', 'P'};
// Raised whenever what a checkpoint holds changes, so that an older build's checkpoint is
// refused as such rather than misread (2, 2026-12-25: the seedbed metrics' start and the
// contacts held past a part's face).
constexpr std::uint32_t kFormatVersion = 2;

// Settings a resume may change: how far to run and how often to checkpoint.
bool may_change(const std::string& key) {
  return key == "time.end" || key == "output.checkpoint_every";
}

void flatten(const YAML::Node& node, const std::string& path, std::vector<std::string>& out) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      flatten(kv.second, path.empty() ? key : path + "." + key, out);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      flatten(node[i], fmt::format("{}[{}]", path, i), out);
  } else if (!may_change(path)) {
    out.push_back(path + " = " + (node.IsScalar() ? node.Scalar() : std::string("~")));
  }
}

// The machine's collision meshes as compiled (the STL files' content, not their names).
std::uint64_t machine_mesh_hash(const model::Machine& mc) {
  std::uint64_t h = fnv1a(nullptr, 0);
  for (const model::Link& l : mc.links)
    for (const model::Geometry& g : l.collision) {
      if (!g.mesh) continue;
      for (const Vec3& v : g.mesh->vertices)
        h = fnv1a(reinterpret_cast<const char*>(v.data()), 24, h);
      const Eigen::Matrix4d& m = g.origin.matrix();
      h = fnv1a(reinterpret_cast<const char*>(m.data()), sizeof(double) * 16, h);
    }
  return h;
}

void put_bed_report(ByteWriter& out, const BedReport& r) {
  out.put(static_cast<std::uint8_t>(r.reused));
  out.put(static_cast<std::uint8_t>(r.settled));
  for (std::size_t v : {r.particles, r.cubes, r.bytes, r.clumps})
    out.put(static_cast<std::uint64_t>(v));
  out.put(r.removed_while_preparing);
  for (double v :
       {r.settle_time, r.wall_time, r.kinetic_energy, r.surface, r.particle_density, r.bulk_density,
        r.bulk_density_min, r.bulk_density_max, r.clump_mass, r.clump_area})
    out.put(v);
  out.put_vector(r.bulk_density_cubes);
  out.put_vector(r.settle_t);
  out.put_vector(r.settle_ke);
}

BedReport get_bed_report(ByteReader& in) {
  BedReport r;
  r.reused = in.get<std::uint8_t>() != 0;
  r.settled = in.get<std::uint8_t>() != 0;
  for (std::size_t* v : {&r.particles, &r.cubes, &r.bytes, &r.clumps})
    *v = static_cast<std::size_t>(in.get<std::uint64_t>());
  r.removed_while_preparing = in.get<std::uint64_t>();
  for (double* v :
       {&r.settle_time, &r.wall_time, &r.kinetic_energy, &r.surface, &r.particle_density,
        &r.bulk_density, &r.bulk_density_min, &r.bulk_density_max, &r.clump_mass, &r.clump_area})
    *v = in.get<double>();
  in.get_vector(r.bulk_density_cubes);
  in.get_vector(r.settle_t);
  in.get_vector(r.settle_ke);
  return r;
}

void put_info(ByteWriter& out, const CheckpointInfo& info) {
  out.put_string(info.version);
  out.put(static_cast<std::uint64_t>(info.fingerprint.size()));
  for (const std::string& line : info.fingerprint) out.put_string(line);
  out.put(info.time);
  out.put(info.steps);
  out.put(info.wall_s);
  out.put(info.wall_by_part);
  out.put(static_cast<std::uint8_t>(info.has_bed_report));
  if (info.has_bed_report) put_bed_report(out, info.bed);
}

CheckpointInfo get_info(ByteReader& in) {
  CheckpointInfo info;
  info.version = in.get_string();
  info.fingerprint.resize(in.get_count(1u << 24, "holds an impossible scene fingerprint"));
  for (std::string& line : info.fingerprint) line = in.get_string();
  info.time = in.get<double>();
  info.steps = in.get<std::int64_t>();
  info.wall_s = in.get<double>();
  info.wall_by_part = in.get<WallByPart>();
  info.has_bed_report = in.get<std::uint8_t>() != 0;
  if (info.has_bed_report) info.bed = get_bed_report(in);
  return info;
}

std::string checkpoint_folder(const std::string& out_dir) {
  return (fs::path(out_dir) / "checkpoints").string();
}

}  // namespace

std::vector<std::string> scene_fingerprint(const model::Model& model) {
  std::vector<std::string> lines;
  flatten(model.scene.settings, "", lines);
  if (model.has_machine()) {
    lines.push_back(
        fmt::format("machine meshes = fnv1a {:016x}", machine_mesh_hash(model.machine)));
    std::error_code ec;
    if (fs::exists(model.machine.urdf, ec)) {
      std::ifstream in(model.machine.urdf, std::ios::binary);
      const std::string text((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
      lines.push_back(fmt::format("machine URDF = fnv1a {:016x}", fnv1a(text.data(), text.size())));
    }
  }
  return lines;
}

std::vector<std::string> fingerprint_changes(const std::vector<std::string>& before,
                                             const std::vector<std::string>& now) {
  // key -> value of each side ("key = value" lines; a key never repeats).
  auto split = [](const std::vector<std::string>& lines) {
    std::map<std::string, std::string> m;
    for (const std::string& l : lines) {
      const std::size_t eq = l.find(" = ");
      m[l.substr(0, eq)] = eq == std::string::npos ? "" : l.substr(eq + 3);
    }
    return m;
  };
  const auto a = split(before), b = split(now);
  std::vector<std::string> changes;
  for (const auto& [key, value] : a) {
    auto it = b.find(key);
    if (it == b.end())
      changes.push_back(fmt::format("removed: {} (was {})", key, value));
    else if (it->second != value)
      changes.push_back(fmt::format("{}: {} -> {}", key, value, it->second));
  }
  for (const auto& [key, value] : b)
    if (!a.count(key)) changes.push_back(fmt::format("added: {} = {}", key, value));
  return changes;
}

std::vector<std::string> list_checkpoints(const std::string& out_dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(checkpoint_folder(out_dir), ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() == 21 && name.rfind("step_", 0) == 0 && e.path().extension() == ".tck")
      names.push_back(e.path().string());
  }
  // Zero-padded step numbers: the names sort in step order.
  std::sort(names.begin(), names.end());
  return names;
}

void remove_checkpoints(const std::string& out_dir) {
  std::error_code ec;
  for (const std::string& path : list_checkpoints(out_dir)) fs::remove(path, ec);
  for (const fs::directory_entry& e : fs::directory_iterator(checkpoint_folder(out_dir), ec))
    if (e.path().extension() == ".tmp") fs::remove(e.path(), ec);
}

Checkpoint read_checkpoint(const std::string& path) {
  Checkpoint c;
  c.path = path;
  FramedFile f = read_framed_file(path, kMagic, kFormatVersion, "checkpoint",
                                  "it was written by another tilth build; run the scene again");
  // Why only this version: a checkpoint is read by the build that wrote it (no converter).
  if (f.version != kFormatVersion)
    throw InputError({path}, fmt::format("checkpoint format version {} is an older build's (this "
                                         "build reads version {}); run the scene again",
                                         f.version, kFormatVersion));
  c.payload = std::move(f.payload);
  ByteReader in(c.payload, path, "checkpoint");
  c.info = get_info(in);
  c.state_at = in.position();
  if (c.payload.size() < c.state_at + sizeof(std::uint64_t)) in.fail("is truncated (no state)");
  std::memcpy(&c.info.state_hash, c.payload.data() + c.payload.size() - sizeof(std::uint64_t),
              sizeof(std::uint64_t));
  c.payload.resize(c.payload.size() - sizeof(std::uint64_t));
  return c;
}

Checkpoint read_latest_checkpoint(const std::string& out_dir, std::vector<std::string>& skipped) {
  const std::vector<std::string> names = list_checkpoints(out_dir);
  for (auto it = names.rbegin(); it != names.rend(); ++it) {
    try {
      return read_checkpoint(*it);
    } catch (const InputError& e) {
      skipped.push_back(e.what());
    }
  }
  throw InputError({out_dir},
                   names.empty()
                       ? std::string("no checkpoint to resume from (checkpoints/ is empty or "
                                     "missing: was the run started with output.checkpoint_every: "
                                     "none?)")
                       : fmt::format("none of the {} checkpoints reads back whole:\n  {}",
                                     names.size(), fmt::join(skipped, "\n  ")));
}

std::uint64_t state_hash(const Simulation& sim) {
  ByteWriter w;
  sim.write_state(w);
  return fnv1a(w.bytes().data(), w.bytes().size());
}

Checkpointer::Checkpointer(const model::Model& model, std::string out_dir, CheckpointInfo info)
    : model_(model),
      folder_(checkpoint_folder(out_dir)),
      info_(std::move(info)),
      every_(model.scene.output.checkpoint_every) {
  wall_start_ = info_.wall_s;
  if (every_ > 0.0) next_time_ = (std::floor(info_.time / every_ + 1e-9) + 1.0) * every_;
}

void Checkpointer::maybe_write(const Simulation& sim, double wall_s) {
  if (every_ == 0.0) return;
  if (every_ > 0.0) {
    const double half_step = 0.5 * model_.base_dt();
    if (sim.time() + half_step < next_time_) return;
    while (next_time_ <= sim.time() + half_step) next_time_ += every_;
  } else if (!auto_due(sim, wall_s)) {
    return;
  }
  write(sim, wall_s);
}

bool Checkpointer::auto_due(const Simulation& sim, double wall_s) const {
  if (wall_s - wall_start_ < kAutoMinimum) return false;
  // The first one's cost from its size: 200 B per particle, 28 per neighbour pair, 150 per
  // bond (the full M1 bin: 176 MB in 2.2 to 2.4 s here, 75 MB/s, serialising, two checksums,
  // writing and fsync); later ones from the last write, which learns a slower disk.
  double bytes = 1e5;
  if (sim.has_bed())
    bytes +=
        200.0 * static_cast<double>(sim.bed().n) + 28.0 * static_cast<double>(sim.bed().nl.pairs);
  if (sim.bonds()) bytes += 150.0 * static_cast<double>(sim.bonds()->size());
  const double expected = written_ > 0 ? last_cost_ : bytes / 75e6;
  return write_seconds_ + expected <= kAutoShare * (wall_s - wall_start_);
}

std::string Checkpointer::write(const Simulation& sim, double wall_s) {
  const auto t0 = std::chrono::steady_clock::now();
  info_.time = sim.time();
  info_.steps = sim.steps();
  info_.wall_s = wall_s;
  info_.wall_by_part = sim.wall_by_part();
  ByteWriter out;
  put_info(out, info_);
  const std::size_t state_at = out.bytes().size();
  sim.write_state(out);
  info_.state_hash = fnv1a(out.bytes().data() + state_at, out.bytes().size() - state_at);
  out.put(info_.state_hash);
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec) throw OutputError(folder_, ec.message());
  const std::string path =
      (fs::path(folder_) / fmt::format("step_{:012d}.tck", sim.steps())).string();
  write_framed_file(path, kMagic, kFormatVersion, out.bytes(), true);
  // The last two are kept: the newest, and one more should the newest be damaged later.
  const std::vector<std::string> names = list_checkpoints(fs::path(folder_).parent_path().string());
  for (std::size_t i = 0; i + 2 < names.size(); ++i) fs::remove(names[i], ec);
  ++written_;
  last_path_ = path;
  last_cost_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_seconds_ += last_cost_;
  return path;
}

}  // namespace tilth::couple

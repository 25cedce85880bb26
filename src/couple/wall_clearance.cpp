// Closest approach of the contact links to the bin's vertical walls (wall_clearance.h).
#include "couple/wall_clearance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace tilth::couple {

double default_margin(const dem::PlaneWall& wall, double depth) {
  // Along travel the soil a tool pushes reaches far ahead of it: the tine's draft left its
  // steady mean 2.4 depths from the end wall (scenes/tine_draft.yaml, 100 mm deep, docs/
  // physics-coupling.md); Rankine's passive wedge alone reaches d tan(45 deg + phi/2) =
  // 1.5 d. Across travel the failure zone reaches about the depth to each side.
  const bool end_wall = std::abs(wall.normal.x()) > std::abs(wall.normal.y());
  return (end_wall ? kEndWallDepths : kSideWallDepths) * depth;
}

WallClearance::WallClearance(const model::Model& model, const LinkWalls& walls, double surface)
    : walls_(walls), surface_(surface), margin_(model.scene.output.wall_margin), model_(model) {
  const auto& planes = model.bed->dem->planes();
  for (std::size_t p = 0; p < planes.size(); ++p)
    if (std::abs(planes[p].normal.z()) < 0.5) planes_.push_back(p);
  for (std::size_t i = 0; i < walls.count(); ++i)
    for (std::size_t p : planes_) {
      Record r;
      r.link = model.machine.links[static_cast<std::size_t>(walls.link(i))].name;
      r.wall = planes[p].name;
      r.clearance = std::numeric_limits<double>::infinity();
      records_.push_back(r);
    }
}

void WallClearance::observe(double time) {
  const auto& planes = model_.bed->dem->planes();
  for (std::size_t i = 0; i < walls_.count(); ++i) {
    const dem::MeshWall& wall = walls_.walls().bodies[i].wall;
    // Only the part of the link below the starting surface works the soil.
    double lowest = std::numeric_limits<double>::infinity();
    std::vector<double> near(planes_.size(), std::numeric_limits<double>::infinity());
    std::vector<double> dist(planes_.size());
    for (const Vec3& v : wall.mesh().vertices()) {
      const Vec3 w = wall.pose() * v;
      if (w.z() >= surface_) continue;
      // Only what is inside the bin works the soil (a tool entering from outside is partly
      // beyond the end wall at first).
      bool inside = true;
      for (std::size_t k = 0; k < planes_.size(); ++k) {
        const dem::PlaneWall& pl = planes[planes_[k]];
        dist[k] = (w - pl.point).dot(pl.normal);
        inside = inside && dist[k] >= 0.0;
      }
      if (!inside) continue;
      lowest = std::min(lowest, w.z());
      for (std::size_t k = 0; k < planes_.size(); ++k) near[k] = std::min(near[k], dist[k]);
    }
    if (!std::isfinite(lowest)) continue;  // not in the soil
    const double depth = surface_ - lowest;
    for (std::size_t k = 0; k < planes_.size(); ++k) {
      Record& r = records_[i * planes_.size() + k];
      const double margin = margin_ > 0.0 ? margin_ : default_margin(planes[planes_[k]], depth);
      if (near[k] < r.clearance) {
        r.clearance = near[k];
        r.at = time;
        r.depth = depth;
        r.margin = margin;
      }
      if (near[k] < margin && r.first_inside < 0.0) {
        r.first_inside = time;
        r.inside_clearance = near[k];
        r.inside_depth = depth;
        r.inside_margin = margin;
      }
    }
  }
}

std::vector<std::string> WallClearance::warnings() const {
  std::vector<std::string> w;
  const double from = model_.scene.output.stats_from;
  for (const Record& r : records_) {
    if (r.first_inside < 0.0) continue;
    w.push_back(fmt::format(
        "link '{}' comes within {:.0f} mm of the bin's {} during the statistics window (from "
        "{:g} s), closest at t = {:.4g} s; from t = {:.4g} s it is closer than its margin "
        "({:.0f} mm from the wall, margin {:.0f} mm: {}), and its forces there carry the wall. "
        "Lengthen or widen the bin, end the run earlier (time.end) or set output.wall_margin",
        r.link, 1e3 * r.clearance, r.wall, from, r.at, r.first_inside, 1e3 * r.inside_clearance,
        1e3 * r.inside_margin,
        margin_ > 0.0 ? std::string("output.wall_margin")
                      : fmt::format("{:g} x its working depth of {:.0f} mm then",
                                    r.inside_margin / r.inside_depth, 1e3 * r.inside_depth)));
  }
  return w;
}

namespace {

template <class R>
auto record_figures(R& r) {
  return std::array{&r.clearance,    &r.at,           &r.depth,
                    &r.margin,       &r.first_inside, &r.inside_clearance,
                    &r.inside_depth, &r.inside_margin};
}

}  // namespace

void WallClearance::write_state(ByteWriter& out) const {
  out.put(static_cast<std::uint64_t>(records_.size()));
  for (const Record& r : records_)
    for (const double* v : record_figures(r)) out.put(*v);
}

void WallClearance::read_state(ByteReader& in) {
  if (in.get<std::uint64_t>() != records_.size())
    in.fail("holds another number of wall clearance records than the scene");
  for (Record& r : records_)
    for (double* v : record_figures(r)) *v = in.get<double>();
}

}  // namespace tilth::couple

// couple/wall_clearance: how close each contact link comes to the bin's side and end walls
// while the statistics window runs. A tool nearer a wall than the margin pushes soil against
// the wall, and the averages carry it (the draft of a tine climbs as it nears the end wall);
// the run warns. The floor is not checked: the bed's depth under the tool is a fixed
// property of the set-up, stated in the scene.
#pragma once

#include <string>
#include <vector>

#include "core/byte_io.h"
#include "couple/link_walls.h"
#include "model/model.h"

namespace tilth::couple {

// Default margins, in working depths: walls across travel (ahead of and behind the tool)
// and walls along it (beside the tool).
inline constexpr double kEndWallDepths = 3.0;
inline constexpr double kSideWallDepths = 1.0;
double default_margin(const dem::PlaneWall& wall, double depth);

class WallClearance {
 public:
  // surface: m, the bed's surface at the start (depths are measured from it).
  WallClearance(const model::Model& model, const LinkWalls& walls, double surface);
  // At a logged row inside the statistics window, with the walls at their current poses.
  void observe(double time);

  // The closest approach of one link to one wall during the window.
  struct Record {
    std::string link, wall;      // e.g. "tine", "wall_x_hi"
    double clearance = 0.0;      // m, smallest distance of the link's part below the surface
    double at = 0.0;             // s, when
    double depth = 0.0;          // m, the link's working depth then
    double margin = 0.0;         // m, the margin then (output.wall_margin, or the depth)
    double first_inside = -1.0;  // s, first time closer than the margin; < 0: never
    double inside_clearance = 0.0, inside_depth = 0.0, inside_margin = 0.0;  // m, then
  };
  const std::vector<Record>& records() const { return records_; }
  // Checkpoints: every record's figures (names and planes come from the scene).
  void write_state(ByteWriter& out) const;
  void read_state(ByteReader& in);
  // One line per record that came inside its margin.
  std::vector<std::string> warnings() const;

 private:
  const LinkWalls& walls_;
  double surface_ = 0.0;
  double margin_ = 0.0;              // m, 0: the working depth
  std::vector<std::size_t> planes_;  // indices of the vertical plane walls of the bed
  std::vector<Record> records_;      // per link, per plane (links major)
  const model::Model& model_;
};

}  // namespace tilth::couple

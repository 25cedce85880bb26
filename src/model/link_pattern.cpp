#include "model/link_pattern.h"

#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

namespace tilth::model {

std::vector<PatternLinks> apply_patterns(Machine& m, const std::vector<scene::PatternSpec>& specs) {
  std::vector<PatternLinks> out;
  for (const scene::PatternSpec& p : specs) {
    const int l = m.find_link(p.link);
    if (l < 0)
      throw InputError(p.link_where,
                       fmt::format("link '{}' does not exist in '{}'", p.link, m.urdf));
    const int ji = m.links[static_cast<std::size_t>(l)].parent_joint;
    if (ji < 0 || m.joints[static_cast<std::size_t>(ji)].moves())
      throw InputError(p.link_where,
                       fmt::format("machine.patterns.{}: link '{}' must hang on a fixed joint "
                                   "(the copies are fixed to its parent, turned about the "
                                   "parent's joint axis)",
                                   p.name, p.link));
    const Joint original = m.joints[static_cast<std::size_t>(ji)];
    const int parent_joint = m.links[static_cast<std::size_t>(original.parent)].parent_joint;
    if (parent_joint < 0 || !m.joints[static_cast<std::size_t>(parent_joint)].is_angular())
      throw InputError(
          p.link_where,
          fmt::format("machine.patterns.{}: the parent of '{}', link '{}', does not "
                      "turn on a revolute or continuous joint: no axis to pattern "
                      "about",
                      p.name, p.link, m.links[static_cast<std::size_t>(original.parent)].name));
    // The parent joint's axis is given in its child frame: the parent link's own frame.
    const Vec3 axis = m.joints[static_cast<std::size_t>(parent_joint)].axis;
    PatternLinks made{l, {}};
    for (int k = 1; k < p.count; ++k) {
      Link copy = m.links[static_cast<std::size_t>(l)];
      copy.name = fmt::format("{}_{}", copy.name, k + 1);
      if (m.find_link(copy.name) >= 0)
        throw InputError(p.where, fmt::format("machine.patterns.{}: the copy's name '{}' is "
                                              "already a link of '{}'",
                                              p.name, copy.name, m.urdf));
      Joint j = original;
      j.name = fmt::format("{}_{}", j.name, k + 1);
      j.child = static_cast<int>(m.links.size());
      const double turn = 2.0 * std::numbers::pi * k / p.count;
      j.origin = Iso3(Eigen::AngleAxisd(turn, axis)) * original.origin;
      copy.parent_joint = static_cast<int>(m.joints.size());
      made.copies.push_back(j.child);
      m.links.push_back(std::move(copy));
      m.joint_order.push_back(static_cast<int>(m.joints.size()));
      m.joints.push_back(std::move(j));
    }
    out.push_back(made);
  }
  return out;
}

}  // namespace tilth::model

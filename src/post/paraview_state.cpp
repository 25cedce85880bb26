#include "post/paraview_state.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "post/json.h"
#include "post/markup.h"

namespace tilth::embedded {
extern const std::string_view paraview_state_pvsm;  // post/paraview_state.pvsm.in
}

namespace tilth::post {

namespace {

void fill(std::string& text, const std::string& name, const std::string& value) {
  const std::string key = "@" + name + "@";
  const std::size_t at = text.find(key);
  if (at == std::string::npos)
    throw std::logic_error("paraview_state.pvsm.in has no placeholder " + key);
  text.replace(at, key.size(), value);
}

}  // namespace

void write_paraview_state(const std::string& folder, const Vec3& lo, const Vec3& hi) {
  const std::string dir = std::filesystem::absolute(folder).lexically_normal().string();
  std::string text(embedded::paraview_state_pvsm);
  fill(text, "PARTICLES_PVD", escape_markup(dir + "/particles.pvd"));
  fill(text, "MACHINE_PVD", escape_markup(dir + "/machine.pvd"));
  // Side view along +y: the box's x-z face fills a 16:9 view, 10 % margin; ParaView's
  // view angle (30 degrees) is the vertical one.
  const Vec3 centre = 0.5 * (lo + hi);
  const double half =
      1.1 * std::max({0.5 * (hi.z() - lo.z()), 0.5 * (hi.x() - lo.x()) * 9.0 / 16.0, 1e-3});
  const double distance = half / std::tan(15.0 * std::numbers::pi / 180.0);
  const Vec3 eye = centre - Vec3(0.0, distance + 0.5 * (hi.y() - lo.y()), 0.0);
  const std::pair<const char*, Vec3> points[] = {
      {"FOCUS", centre}, {"EYE", eye}, {"UP", Vec3(0.0, 0.0, 1.0)}};
  for (const auto& [name, p] : points)
    for (int a = 0; a < 3; ++a)
      fill(text, fmt::format("{}_{}", name, "XYZ"[a]), fmt::format("{:.9g}", p[a]));
  fill(text, "SCALE", fmt::format("{:.9g}", half));
  write_atomically(folder + "/tilth.pvsm", text);
}

}  // namespace tilth::post

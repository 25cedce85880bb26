#include "scene/parse_param_limits.h"

#include <optional>
#include <vector>

#include <fmt/format.h>

namespace tilth::scene {

void check_param_limits(const Document& doc, Reader& root) {
  // Why not a structured binding: clang 14 (the fuzz build) cannot capture one in a lambda.
  for (auto& entry : root.named_maps("param_limits")) {
    const std::string& name = entry.first;
    Reader& lr = entry.second;
    const Param* p = doc.find_param(name);
    if (!p)
      throw InputError(
          lr.where(),
          fmt::format("param_limits.{}: there is no parameter '{}' in params:", name, name));
    const Dimension d = p->value.dimension;
    auto bound = [&](const char* key) {
      return lr.has(key) ? std::optional(lr.quantity(key, d)) : std::nullopt;
    };
    const std::optional<double> lo = bound("min"), hi = bound("max"), above = bound("above");
    lr.finish();
    if (!lo && !hi && !above)
      throw InputError(lr.where(), fmt::format("param_limits.{}: give min, max or above", name));
    std::vector<std::string> limits;
    if (lo) limits.push_back(fmt::format("min {:g}", *lo));
    if (hi) limits.push_back(fmt::format("max {:g}", *hi));
    if (above) limits.push_back(fmt::format("above {:g}", *above));
    const double v = p->value.value;
    const bool inside = (!lo || v >= *lo) && (!hi || v <= *hi) && (!above || v > *above);
    if (inside) continue;
    const SourceLocation at = lr.where();
    throw InputError(doc.where(doc.root()["params"][name], "params." + name),
                     fmt::format("parameter '{}' = {} is outside what the scene allows: {} (SI "
                                 "units; param_limits.{} at line {})",
                                 name, p->text, fmt::join(limits, ", "), name, at.line));
  }
}

}  // namespace tilth::scene

// Quantities and expressions ("2.5e-4 s", "$depth + 5 mm", "0.1 rayleigh"), with two
// parameters defined, and units alone.
#include "core/units.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tilth;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const ParamLookup params = [](std::string_view name) -> std::optional<Quantity> {
    if (name == "depth") return Quantity{0.15, dim::kLength};
    if (name == "speed") return Quantity{18.85, dim::kAngularVelocity};
    return std::nullopt;
  };
  // A unit the parser cannot read is a UnitParseError, which the scene reader turns into
  // an InputError at the key; anything else escaping is a finding.
  auto parse = [&](auto&& f) {
    fuzz::expect_refusal_at_most([&] {
      try {
        f();
      } catch (const UnitParseError&) {
      }
    });
  };
  parse([&] { parse_quantity(text, params); });
  parse([&] { parse_unit(text); });
  return 0;
}

// Physical quantities written by engineers ("100 mm", "180 r/min", "2.5e-4 s") turned into
// SI numbers once, at parse time, with their dimension checked.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace tilth {

// Exponents of the base dimensions mass, length, time and plane angle. Angle is kept as a
// dimension of its own so that "100 mm" given for an angle is an error, not 100 rad.
struct Dimension {
  std::array<int, 4> exp{0, 0, 0, 0};  // kg, m, s, rad

  static constexpr Dimension of(int kg, int m, int s, int rad) {
    Dimension d;
    d.exp = {kg, m, s, rad};
    return d;
  }
  Dimension operator*(const Dimension& o) const;
  Dimension operator/(const Dimension& o) const;
  Dimension pow(int n) const;
  bool operator==(const Dimension& o) const = default;
  // The dimension in SI unit symbols, e.g. "kg m^-3" or "1" for dimensionless.
  std::string str() const;
};

namespace dim {
inline constexpr Dimension kNone = Dimension::of(0, 0, 0, 0);
inline constexpr Dimension kMass = Dimension::of(1, 0, 0, 0);
inline constexpr Dimension kLength = Dimension::of(0, 1, 0, 0);
inline constexpr Dimension kTime = Dimension::of(0, 0, 1, 0);
inline constexpr Dimension kAngle = Dimension::of(0, 0, 0, 1);
inline constexpr Dimension kVelocity = Dimension::of(0, 1, -1, 0);
inline constexpr Dimension kAcceleration = Dimension::of(0, 1, -2, 0);
inline constexpr Dimension kAngularVelocity = Dimension::of(0, 0, -1, 1);
inline constexpr Dimension kForce = Dimension::of(1, 1, -2, 0);
// Torque is force times lever arm per radian turned, so that torque * angle is energy.
inline constexpr Dimension kTorque = Dimension::of(1, 2, -2, 0);
inline constexpr Dimension kPressure = Dimension::of(1, -1, -2, 0);
inline constexpr Dimension kDensity = Dimension::of(1, -3, 0, 0);
inline constexpr Dimension kArealDensity = Dimension::of(1, -2, 0, 0);
inline constexpr Dimension kMassFlow = Dimension::of(1, 0, -1, 0);
inline constexpr Dimension kFrequency = Dimension::of(0, 0, -1, 0);
inline constexpr Dimension kLinearStiffness = Dimension::of(1, 0, -2, 0);    // N/m
inline constexpr Dimension kLinearDamping = Dimension::of(1, 0, -1, 0);      // N s/m
inline constexpr Dimension kAngularStiffness = Dimension::of(1, 2, -2, -1);  // N m/rad
inline constexpr Dimension kAngularDamping = Dimension::of(1, 2, -1, -1);    // N m s/rad
// Stiffness per area of a bond's cross-section (SPEC M3 k_n, k_t).
inline constexpr Dimension kStiffnessPerArea = Dimension::of(1, -2, -2, 0);  // N/m^3
}  // namespace dim

struct Quantity {
  double value = 0.0;  // SI (rad for angles)
  Dimension dimension;
};

// Looks up a named scene parameter; returns nothing when the name is unknown.
using ParamLookup = std::function<std::optional<Quantity>(std::string_view name)>;

// Thrown by parse_quantity; `offset` is the 0-based character position in the text.
struct UnitParseError {
  std::string message;
  std::size_t offset = 0;
};

// Parses "number [unit]" or an expression of such terms with + - * / ( ) and $param
// references, e.g. "-$depth + 20 mm". A bare number is dimensionless; callers that expect
// a dimension accept a dimensionless number as SI. Throws UnitParseError.
Quantity parse_quantity(std::string_view text, const ParamLookup& params = {});

// Parses a unit expression alone ("kg/m^3", "N*m", "r/min"): its SI factor and dimension.
Quantity parse_unit(std::string_view text);

}  // namespace tilth

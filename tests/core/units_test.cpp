#include "core/units.h"

#include <gtest/gtest.h>

#include <numbers>

namespace tilth {
namespace {

TEST(Units, LengthsAndSpeedsConvertToSi) {
  EXPECT_DOUBLE_EQ(parse_quantity("100 mm").value, 0.1);
  EXPECT_EQ(parse_quantity("100mm").dimension, dim::kLength);
  EXPECT_NEAR(parse_quantity("3 km/h").value, 3.0 / 3.6, 1e-15);
  EXPECT_EQ(parse_quantity("3 km/h").dimension, dim::kVelocity);
  EXPECT_NEAR(parse_quantity("180 r/min").value, 180 * 2 * std::numbers::pi / 60, 1e-12);
  EXPECT_EQ(parse_quantity("180 r/min").dimension, dim::kAngularVelocity);
  EXPECT_DOUBLE_EQ(parse_quantity("180 rpm").value, parse_quantity("180 r/min").value);
  EXPECT_NEAR(parse_quantity("90 deg").value, std::numbers::pi / 2, 1e-15);
}

TEST(Units, CompositeUnits) {
  EXPECT_DOUBLE_EQ(parse_quantity("1.353 g/cm^3").value, 1353.0);
  EXPECT_EQ(parse_quantity("1353 kg/m^3").dimension, dim::kDensity);
  EXPECT_EQ(parse_quantity("20 N*m").dimension, dim::kTorque);
  EXPECT_EQ(parse_quantity("20 N.m").dimension, dim::kTorque);
  EXPECT_DOUBLE_EQ(parse_quantity("1.723e8 N/m^3").value, 1.723e8);
  EXPECT_DOUBLE_EQ(parse_quantity("221.5 kPa").value, 221.5e3);
  EXPECT_DOUBLE_EQ(parse_quantity("2.5e-4 s").value, 2.5e-4);
  EXPECT_DOUBLE_EQ(parse_quantity("8.63 %").value, 0.0863);
}

TEST(Units, ExpressionsAndParameters) {
  ParamLookup params = [](std::string_view name) -> std::optional<Quantity> {
    if (name == "depth") return Quantity{0.15, dim::kLength};
    return std::nullopt;
  };
  EXPECT_DOUBLE_EQ(parse_quantity("$depth", params).value, 0.15);
  EXPECT_NEAR(parse_quantity("-$depth + 20 mm", params).value, -0.13, 1e-15);
  EXPECT_NEAR(parse_quantity("2 * ($depth - 50 mm)", params).value, 0.2, 1e-15);
  EXPECT_NEAR(parse_quantity("2 m * 3").value, 6.0, 1e-15);
  EXPECT_EQ(parse_quantity("$depth / 2 s", params).dimension, dim::kVelocity);
}

TEST(Units, ErrorsPointAtTheOffendingCharacter) {
  try {
    parse_quantity("12 furlongs");
    FAIL() << "no error";
  } catch (const UnitParseError& e) {
    EXPECT_EQ(e.offset, 3u);
    EXPECT_NE(e.message.find("furlongs"), std::string::npos);
  }
  EXPECT_THROW(parse_quantity("1 m + 2 s"), UnitParseError);
  EXPECT_THROW(parse_quantity("$nope"), UnitParseError);
  EXPECT_THROW(parse_quantity("abc"), UnitParseError);
  EXPECT_THROW(parse_quantity("1 m )"), UnitParseError);
}

}  // namespace
}  // namespace tilth

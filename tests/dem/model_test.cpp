// Model: derived pair constants against hand-computed values, and input validation.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.h"
#include "dem/model.h"
#include "test_scene.h"

namespace tilth::dem {
namespace {

TEST(DemModel, DerivedConstantsOfSoil) {
  Model m(test::one_material(1.0e6, 0.38, 2300, 0.37, 0.44, 0.12, 1e-4));
  const PairConstants& p = m.pair(0, 0);
  const double e = 2.0 * 1.0e6 * 1.38;
  EXPECT_NEAR(p.e_star, e / (2.0 * (1.0 - 0.38 * 0.38)), 1e-6 * p.e_star);
  // 1/G* = 2 (2 - nu)/G  for equal materials.
  EXPECT_NEAR(p.g_star, 1.0e6 / (2.0 * (2.0 - 0.38)), 1e-6 * p.g_star);
  const double l = std::log(0.37);
  EXPECT_NEAR(p.beta, l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi), 1e-12);
  EXPECT_NEAR(p.beta, -0.30173, 1e-5);
  EXPECT_DOUBLE_EQ(p.friction, 0.44);
}

TEST(DemModel, MixedPairTableIsSymmetricAndComplete) {
  ModelSpec s = test::one_material(1.0e6, 0.38, 2300, 0.37, 0.44, 0.12, 1e-4);
  s.materials.push_back({"steel", 7861, 7.9e10, 0.30});
  s.pairs.push_back({1, 0, {0.25, 0.81, 0.22}});
  EXPECT_THROW(Model{s}, InputError);  // steel-steel missing
  s.pairs.push_back({1, 1, {0.5, 0.5, 0.0}});
  Model m(s);
  EXPECT_EQ(m.material_index("steel"), 1);
  EXPECT_DOUBLE_EQ(m.pair(0, 1).friction, 0.81);
  EXPECT_DOUBLE_EQ(m.pair(1, 0).e_star, m.pair(0, 1).e_star);
  // Steel is ~1e4 times stiffer: E* of soil-steel close to E_soil / (1 - nu_soil^2).
  EXPECT_NEAR(m.pair(0, 1).e_star, 2.76e6 / (1 - 0.38 * 0.38), 0.001 * m.pair(0, 1).e_star);
}

TEST(DemModel, RejectsBadInput) {
  ModelSpec s = test::one_material(1.0e6, 0.38, 2300, 0.37, 0.44, 0.12, 1e-4);
  s.pairs[0].params.restitution = 0.0;
  EXPECT_THROW(Model{s}, InputError);
  s = test::one_material(1.0e6, 0.6, 2300, 0.37, 0.44, 0.12, 1e-4);
  EXPECT_THROW(Model{s}, InputError);
  s = test::one_material(1.0e6, 0.3, 2300, 0.37, 0.44, 0.12, 0.0);
  EXPECT_THROW(Model{s}, InputError);
}

}  // namespace
}  // namespace tilth::dem

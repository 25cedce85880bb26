// Designs of experiments and their analysis (study/doe) against textbook examples with
// published analyses: Montgomery, Design and Analysis of Experiments (8th ed., Wiley 2013),
// Example 6.2 (a 2^4 factorial, the filtration rate of a chemical; effects table 6.11, the
// reduced model's ANOVA table 6.13) and Example 11.2 (a central composite design, the yield
// of a chemical process; fitted surface and ANOVA in section 11.3.4).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "study/doe/coded_design.h"
#include "study/doe/response_model.h"

namespace tilth::study::doe {
namespace {

const std::vector<std::string> kLetters = {"A", "B", "C", "D", "E"};

double term_coefficient(const ModelFit& fit, const std::string& name) {
  for (std::size_t j = 0; j < fit.terms.size(); ++j)
    if (fit.terms[j].name(kLetters) == name) return fit.tests[j].coefficient;
  ADD_FAILURE() << "no term " << name;
  return 0.0;
}

const TermTest& term(const ModelFit& fit, const std::string& name) {
  for (std::size_t j = 0; j < fit.terms.size(); ++j)
    if (fit.terms[j].name(kLetters) == name) return fit.tests[j];
  throw std::runtime_error("no term " + name);
}

// Every column of a Plackett-Burman design is balanced and orthogonal to every other:
// X'X = N I. A wrong first row breaks this for most N.
TEST(Doe, PlackettBurmanColumnsAreBalancedAndOrthogonal) {
  for (std::size_t n : {8u, 12u, 16u, 20u, 24u}) {
    const Eigen::MatrixXd x = plackett_burman(n - 1);
    ASSERT_EQ(static_cast<std::size_t>(x.rows()), n);
    EXPECT_TRUE(x.colwise().sum().isZero()) << "N = " << n;
    const Eigen::MatrixXd g = x.transpose() * x;
    EXPECT_TRUE(g.isApprox(static_cast<double>(n) * Eigen::MatrixXd::Identity(x.cols(), x.cols())))
        << "N = " << n;
  }
  EXPECT_EQ(plackett_burman_runs(1), 8u);
  EXPECT_EQ(plackett_burman_runs(7), 8u);
  EXPECT_EQ(plackett_burman_runs(8), 12u);
  EXPECT_EQ(plackett_burman_runs(11), 12u);
  EXPECT_EQ(plackett_burman_runs(23), 24u);
  EXPECT_THROW(plackett_burman_runs(24), std::invalid_argument);
  EXPECT_THROW(plackett_burman_runs(0), std::invalid_argument);
  // The 12-run design's first row as tabulated.
  const Eigen::MatrixXd p12 = plackett_burman(11);
  const double first[11] = {1, 1, -1, 1, 1, 1, -1, -1, -1, 1, -1};
  for (int j = 0; j < 11; ++j) EXPECT_EQ(p12(0, j), first[j]);
  EXPECT_TRUE((p12.row(11).array() == -1.0).all());
}

TEST(Doe, CentralCompositeAndBoxBehnkenHaveTheirRuns) {
  const Eigen::MatrixXd c = central_composite(3, 6, AxialDistance::kRotatable);
  EXPECT_EQ(c.rows(), 8 + 6 + 6);
  EXPECT_NEAR(axial_distance(3, AxialDistance::kRotatable), 1.681793, 1e-6);
  EXPECT_NEAR(axial_distance(2, AxialDistance::kRotatable), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(c.col(0).cwiseAbs().maxCoeff(), 1.681793, 1e-6);
  EXPECT_TRUE(c.bottomRows(6).isZero());
  // Rotatable: the fourth moments make the prediction variance a function of the radius;
  // for the CCD that is sum x_i^4 = 3 sum x_i^2 x_j^2 (Montgomery 11.4.1).
  const double x4 = c.col(0).array().pow(4).sum();
  const double x2x2 = (c.col(0).array().square() * c.col(1).array().square()).sum();
  EXPECT_NEAR(x4, 3.0 * x2x2, 1e-9);
  const Eigen::MatrixXd f = central_composite(2, 1, AxialDistance::kFaceCentred);
  EXPECT_EQ(f.cwiseAbs().maxCoeff(), 1.0);
  const Eigen::MatrixXd b = box_behnken(3, 3);
  EXPECT_EQ(b.rows(), 12 + 3);
  EXPECT_TRUE(b.colwise().sum().isZero());
  // Each run has exactly two factors away from the centre (or none: the centre runs).
  for (Eigen::Index r = 0; r < 12; ++r) EXPECT_EQ((b.row(r).array() != 0.0).count(), 2);
  EXPECT_EQ(box_behnken(4, 0).rows(), 24);
  EXPECT_EQ(box_behnken(5, 0).rows(), 40);
  EXPECT_THROW(box_behnken(2, 1), std::invalid_argument);
  EXPECT_THROW(central_composite(6, 1, AxialDistance::kRotatable), std::invalid_argument);
}

// Montgomery Example 6.2: filtration rate (gal/h) of a 2^4 factorial in standard order.
const Eigen::VectorXd kFiltration =
    (Eigen::VectorXd(16) << 45, 71, 48, 65, 68, 60, 80, 65, 43, 100, 45, 104, 75, 86, 70, 96)
        .finished();

TEST(Doe, FactorialEffectsAreMontgomerysExample6_2) {
  const Eigen::MatrixXd x = two_level_factorial(4);
  // The saturated model: 16 runs, 16 terms, no residual freedom; the effects as table 6.11.
  const std::vector<std::string> all = {"A",  "B",  "C",   "D",   "AB",  "AC",  "AD",  "BC",
                                        "BD", "CD", "ABC", "ABD", "ACD", "BCD", "ABCD"};
  const ModelFit fit = fit_model(x, kFiltration, terms_from_names(4, all));
  EXPECT_EQ(fit.df_residual, 0);
  EXPECT_TRUE(std::isnan(fit.tests[1].p));
  const double published[15] = {21.625, 3.125,  9.875, 14.625, 0.125,  -18.125, 16.625, 2.375,
                                -0.375, -1.125, 1.875, 4.125,  -1.625, -2.625,  1.375};
  for (std::size_t j = 0; j < all.size(); ++j)
    EXPECT_NEAR(fit.tests[j + 1].effect, published[j], 1e-9) << all[j];
  EXPECT_NEAR(fit.tests[0].coefficient, 70.0625, 1e-9);
}

TEST(Doe, ReducedFactorialAnovaIsMontgomerysTable6_13) {
  const ModelFit fit = fit_model(two_level_factorial(4), kFiltration,
                                 terms_from_names(4, {"A", "C", "D", "AC", "AD"}));
  EXPECT_EQ(fit.df_model, 5);
  EXPECT_EQ(fit.df_residual, 10);
  // Sums of squares and F as published (to their two decimals).
  EXPECT_NEAR(term(fit, "A").sum_of_squares, 1870.56, 0.005);
  EXPECT_NEAR(term(fit, "C").sum_of_squares, 390.06, 0.005);
  EXPECT_NEAR(term(fit, "D").sum_of_squares, 855.56, 0.005);
  EXPECT_NEAR(term(fit, "A*C").sum_of_squares, 1314.06, 0.005);
  EXPECT_NEAR(term(fit, "A*D").sum_of_squares, 1105.56, 0.005);
  EXPECT_NEAR(fit.ss_residual, 195.12, 0.01);
  EXPECT_NEAR(fit.ss_total, 5730.94, 0.005);
  EXPECT_NEAR(term(fit, "A").f, 95.86, 0.005);
  EXPECT_NEAR(term(fit, "C").f, 19.99, 0.005);
  EXPECT_NEAR(term(fit, "D").f, 43.85, 0.005);
  EXPECT_NEAR(term(fit, "A*C").f, 67.34, 0.005);
  EXPECT_NEAR(term(fit, "A*D").f, 56.66, 0.005);
  EXPECT_NEAR(term(fit, "C").p, 0.0012, 0.00005);
  EXPECT_LT(term(fit, "A").p, 1e-4);
  EXPECT_NEAR(fit.r2, 0.9660, 0.00005);
  EXPECT_NEAR(fit.r2_adjusted, 0.9489, 0.00005);
  EXPECT_NEAR(term_coefficient(fit, "A"), 10.81, 0.005);
  EXPECT_NEAR(term_coefficient(fit, "A*C"), -9.06, 0.005);
  EXPECT_FALSE(fit.lack_of_fit.available) << "no replicated runs";
}

// Montgomery Example 11.2: yield of a CCD in reaction time and temperature (coded), four
// factorial runs, five centre runs, four axial runs at +-1.414.
TEST(Doe, ResponseSurfaceIsMontgomerysExample11_2) {
  const double a = 1.414;
  Eigen::MatrixXd x(13, 2);
  x << -1, -1, 1, -1, -1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, a, 0, -a, 0, 0, a, 0, -a;
  Eigen::VectorXd y(13);
  y << 76.5, 78.0, 77.0, 79.5, 79.9, 80.3, 80.0, 79.7, 79.8, 78.4, 75.6, 78.5, 77.0;
  const ModelFit fit = fit_model(x, y, model_terms(2, ModelOrder::kQuadratic));
  // y = 79.94 + 0.995 x1 + 0.515 x2 - 1.376 x1^2 - 1.001 x2^2 + 0.250 x1 x2 (eq. 11.17).
  EXPECT_NEAR(term_coefficient(fit, "intercept"), 79.94, 0.005);
  EXPECT_NEAR(term_coefficient(fit, "A"), 0.995, 0.0005);
  EXPECT_NEAR(term_coefficient(fit, "B"), 0.515, 0.0005);
  EXPECT_NEAR(term_coefficient(fit, "A^2"), -1.376, 0.0005);
  EXPECT_NEAR(term_coefficient(fit, "B^2"), -1.001, 0.0005);
  EXPECT_NEAR(term_coefficient(fit, "A*B"), 0.250, 0.0005);
  EXPECT_EQ(fit.df_residual, 7);
  // Pure error from the five centre runs: 0.2120 on 4 degrees of freedom (by hand: the
  // squares of 79.9 .. 79.8 about their mean 79.94).
  ASSERT_TRUE(fit.lack_of_fit.available);
  EXPECT_NEAR(fit.lack_of_fit.ss_pure_error, 0.2120, 1e-9);
  EXPECT_EQ(fit.lack_of_fit.df_pure_error, 4);
  EXPECT_EQ(fit.lack_of_fit.df_lack_of_fit, 3);
  EXPECT_GT(fit.lack_of_fit.p, 0.05) << "the quadratic model fits";
  EXPECT_GT(fit.r2, 0.98);
  // The stationary point is a maximum near x1 = 0.389, x2 = 0.306 (Montgomery 11.3.1):
  // the setting for a target above every prediction is that maximum.
  const Eigen::VectorXd best = setting_for_target(fit, 2, 100.0, a);
  EXPECT_NEAR(best(0), 0.389, 0.002);
  EXPECT_NEAR(best(1), 0.306, 0.002);
  // A reachable target: hit it, as near the centre as possible.
  const Eigen::VectorXd hit = setting_for_target(fit, 2, 78.0, 1.0);
  EXPECT_NEAR(fit.predict(hit), 78.0, 1e-6);
}

// On the plane y = x1 + x2 the target 1 is reached on a line; its point nearest the
// centre is (0.5, 0.5).
TEST(Doe, ReachableTargetIsHitNearestTheCentre) {
  const Eigen::MatrixXd x = two_level_factorial(2);
  const Eigen::VectorXd y = x.col(0) + x.col(1);
  const ModelFit fit = fit_model(x, y, model_terms(2, ModelOrder::kLinear));
  const Eigen::VectorXd s = setting_for_target(fit, 2, 1.0, 1.0);
  EXPECT_NEAR(fit.predict(s), 1.0, 1e-9);
  EXPECT_NEAR(s(0), 0.5, 0.01);
  EXPECT_NEAR(s(1), 0.5, 0.01);
  // Out of reach within the box: the corner that comes closest.
  const Eigen::VectorXd c = setting_for_target(fit, 2, 5.0, 1.0);
  EXPECT_NEAR(c(0), 1.0, 1e-9);
  EXPECT_NEAR(c(1), 1.0, 1e-9);
}

TEST(Doe, SteepestAscentFollowsTheFirstOrderCoefficients) {
  // Montgomery Example 11.1: the first-order model y = 40.44 + 0.775 x1 + 0.325 x2; the
  // path moves x1 by one step and x2 by 0.325 / 0.775 = 0.42 of one.
  Eigen::MatrixXd x(9, 2);
  x << -1, -1, -1, 1, 1, -1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0;
  Eigen::VectorXd y(9);
  y << 39.3, 40.0, 40.9, 41.5, 40.3, 40.5, 40.7, 40.2, 40.6;
  const ModelFit fit = fit_model(x, y, model_terms(2, ModelOrder::kLinear));
  EXPECT_NEAR(term_coefficient(fit, "A"), 0.775, 1e-9);
  EXPECT_NEAR(term_coefficient(fit, "B"), 0.325, 1e-9);
  const Eigen::MatrixXd up = steepest_path(fit, 2, 100.0, 3, 1.0);
  EXPECT_NEAR(up(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(up(0, 1), 0.325 / 0.775, 1e-12);
  EXPECT_NEAR(up(2, 0), 3.0, 1e-12);
  const Eigen::MatrixXd down = steepest_path(fit, 2, 0.0, 1, 0.5);
  EXPECT_NEAR(down(0, 0), -0.5, 1e-12);
  EXPECT_THROW(fit_model(x.topRows(2), y.head(2), model_terms(2, ModelOrder::kLinear)),
               std::invalid_argument);
}

}  // namespace
}  // namespace tilth::study::doe

// study/doe/response_model: least-squares response models of a designed experiment in coded
// units and their analysis of variance (Montgomery, Design and Analysis of Experiments, 8th
// ed., ch. 6 and 10-11): coefficients with standard errors, t and p; each term's partial
// sum of squares, F and p (one degree of freedom each, so F = t^2); the model's F, R^2 and
// adjusted R^2; lack of fit against pure error when runs are replicated.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace tilth::study::doe {

enum class ModelOrder {
  kLinear,       // intercept and main effects (screening)
  kInteraction,  // + every two-factor interaction
  kQuadratic,    // + every square (a response surface)
};

// One term of a model: the factors it multiplies (e.g. {0}, {0, 2}, {1, 1}).
struct Term {
  std::vector<int> factors;                                              // empty: the intercept
  std::string name(const std::vector<std::string>& factor_names) const;  // "A", "A*C", "B^2"
};

std::vector<Term> model_terms(std::size_t k, ModelOrder order);

// Terms given by their factors' letters, "A", "AC", "ABD" (interactions of any order
// between distinct factors) or "A^2"; throws std::invalid_argument on a bad name.
std::vector<Term> terms_from_names(std::size_t k, const std::vector<std::string>& names);

struct TermTest {
  double coefficient = 0.0;
  double effect = 0.0;  // 2 x coefficient: the change from the low to the high level
  double std_error = 0.0, t = 0.0, p = 0.0;  // t and p: NaN without residual freedom
  double sum_of_squares = 0.0;               // partial (adjusted) SS, 1 degree of freedom
  double f = 0.0;                            // F = t^2; NaN without residual freedom
};

struct LackOfFit {
  bool available = false;  // needs replicated runs that differ and residual freedom beyond them
  double ss_pure_error = 0.0, ss_lack_of_fit = 0.0;
  int df_pure_error = 0, df_lack_of_fit = 0;
  double f = 0.0, p = 0.0;
};

struct ModelFit {
  std::vector<Term> terms;
  std::vector<TermTest> tests;  // one per term, the intercept first
  int runs = 0, df_model = 0, df_residual = 0;
  double ss_total = 0.0, ss_model = 0.0, ss_residual = 0.0;  // SS about the mean
  double ms_residual = 0.0;
  double f = 0.0, p = 0.0;  // the model against the mean; NaN without residual freedom
  double r2 = 0.0, r2_adjusted = 0.0;
  LackOfFit lack_of_fit;
  double predict(const Eigen::VectorXd& coded) const;
};

// Fits y = X(terms) b by least squares. `x` holds the coded settings, one row per run.
// Throws std::invalid_argument when the design cannot estimate the terms (fewer runs than
// terms, or terms aliased with each other).
ModelFit fit_model(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                   const std::vector<Term>& terms);

// The coded setting within [-bound, bound]^k whose predicted response is closest to
// `target`. When the model reaches the target (within 1e-9 of its range over the box), many
// settings do: the one nearest the centre (the least extrapolation), found along 20000 rays
// from the centre to about 1e-2 of a coded unit (the confirmation run is the real check).
Eigen::VectorXd setting_for_target(const ModelFit& fit, std::size_t k, double target, double bound);

// The path of steepest ascent of a first-order model towards `target` (Montgomery 11.2):
// from the centre, `steps` steps along the coefficients' direction (or against them when
// the centre's prediction is above the target), each moving the factor with the largest
// coefficient by `step` coded units.
Eigen::MatrixXd steepest_path(const ModelFit& linear, std::size_t k, double target,
                              std::size_t steps, double step);

}  // namespace tilth::study::doe

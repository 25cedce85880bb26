// Least-squares response models and their analysis of variance (response_model.h).
#include "study/doe/response_model.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>

#include <fmt/format.h>
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/students_t.hpp>

namespace tilth::study::doe {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double term_value(const Term& t, const Eigen::VectorXd& x) {
  double v = 1.0;
  for (int f : t.factors) v *= x(f);
  return v;
}

// P(F(d1, d2) > f): the upper tail of Fisher's F.
double f_upper_tail(double f, int d1, int d2) {
  if (d2 <= 0 || !std::isfinite(f)) return kNaN;
  return boost::math::cdf(boost::math::complement(
      boost::math::fisher_f(static_cast<double>(d1), static_cast<double>(d2)), std::max(f, 0.0)));
}

// The two-sided p of Student's t with d degrees of freedom.
double t_two_sided(double t, int d) {
  if (d <= 0 || !std::isfinite(t)) return kNaN;
  return 2.0 * boost::math::cdf(boost::math::complement(
                   boost::math::students_t(static_cast<double>(d)), std::abs(t)));
}

}  // namespace

std::string Term::name(const std::vector<std::string>& n) const {
  if (factors.empty()) return "intercept";
  if (factors.size() == 2 && factors[0] == factors[1])
    return fmt::format("{}^2", n[static_cast<std::size_t>(factors[0])]);
  std::string s;
  for (int f : factors) s += (s.empty() ? "" : "*") + n[static_cast<std::size_t>(f)];
  return s;
}

std::vector<Term> model_terms(std::size_t k, ModelOrder order) {
  const int kk = static_cast<int>(k);
  std::vector<Term> t{{}};
  for (int i = 0; i < kk; ++i) t.push_back({{i}});
  if (order != ModelOrder::kLinear)
    for (int i = 0; i < kk; ++i)
      for (int j = i + 1; j < kk; ++j) t.push_back({{i, j}});
  if (order == ModelOrder::kQuadratic)
    for (int i = 0; i < kk; ++i) t.push_back({{i, i}});
  return t;
}

std::vector<Term> terms_from_names(std::size_t k, const std::vector<std::string>& names) {
  std::vector<Term> t{{}};
  for (const std::string& n : names) {
    Term term;
    const bool square = n.size() == 3 && n.substr(1) == "^2";
    const std::string letters = square ? n.substr(0, 1) : n;
    for (char c : letters) {
      const int f = c - 'A';
      if (f < 0 || f >= static_cast<int>(k) ||
          std::find(term.factors.begin(), term.factors.end(), f) != term.factors.end())
        throw std::invalid_argument(fmt::format(
            "term '{}': terms are distinct factor letters A..{} ('AC') or a square ('B^2')", n,
            static_cast<char>('A' + k - 1)));
      term.factors.push_back(f);
    }
    if (term.factors.empty()) throw std::invalid_argument("an empty term name");
    if (square) term.factors.push_back(term.factors[0]);
    t.push_back(term);
  }
  return t;
}

double ModelFit::predict(const Eigen::VectorXd& x) const {
  double y = 0.0;
  for (std::size_t j = 0; j < terms.size(); ++j)
    y += tests[j].coefficient * term_value(terms[j], x);
  return y;
}

ModelFit fit_model(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                   const std::vector<Term>& terms) {
  const Eigen::Index n = x.rows(), p = static_cast<Eigen::Index>(terms.size());
  if (y.size() != n) throw std::invalid_argument("one response per run");
  if (n < p)
    throw std::invalid_argument(fmt::format("{} runs cannot estimate {} model terms", n, p));
  Eigen::MatrixXd m(n, p);
  for (Eigen::Index r = 0; r < n; ++r)
    for (Eigen::Index j = 0; j < p; ++j)
      m(r, j) = term_value(terms[static_cast<std::size_t>(j)], x.row(r).transpose());
  const Eigen::MatrixXd xtx = m.transpose() * m;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(xtx);
  if (lu.rank() < p)
    throw std::invalid_argument(
        "the design cannot tell some of the model's terms apart (they are aliased)");
  const Eigen::MatrixXd inv = lu.inverse();
  const Eigen::VectorXd b = inv * (m.transpose() * y);
  const Eigen::VectorXd resid = y - m * b;

  ModelFit fit;
  fit.terms = terms;
  fit.runs = static_cast<int>(n);
  fit.df_model = static_cast<int>(p) - 1;
  fit.df_residual = static_cast<int>(n - p);
  fit.ss_total = (y.array() - y.mean()).square().sum();
  fit.ss_residual = resid.squaredNorm();
  fit.ss_model = fit.ss_total - fit.ss_residual;
  fit.ms_residual = fit.df_residual > 0 ? fit.ss_residual / fit.df_residual : kNaN;
  fit.f = fit.df_residual > 0 && fit.df_model > 0 ? (fit.ss_model / fit.df_model) / fit.ms_residual
                                                  : kNaN;
  fit.p = fit.df_model > 0 ? f_upper_tail(fit.f, fit.df_model, fit.df_residual) : kNaN;
  fit.r2 = fit.ss_total > 0.0 ? 1.0 - fit.ss_residual / fit.ss_total : kNaN;
  fit.r2_adjusted =
      fit.df_residual > 0 && fit.ss_total > 0.0
          ? 1.0 - (fit.ss_residual / fit.df_residual) / (fit.ss_total / static_cast<double>(n - 1))
          : kNaN;
  for (Eigen::Index j = 0; j < p; ++j) {
    TermTest t;
    t.coefficient = b(j);
    t.effect = 2.0 * b(j);
    // The partial SS of one term: the residual SS the model gains without it, b^2 / C_jj.
    t.sum_of_squares = b(j) * b(j) / inv(j, j);
    t.std_error = std::sqrt(fit.ms_residual * inv(j, j));
    t.t = b(j) / t.std_error;
    t.f = t.t * t.t;
    t.p = t_two_sided(t.t, fit.df_residual);
    fit.tests.push_back(t);
  }

  // Pure error: the spread of the responses of runs at the same setting.
  std::map<std::vector<double>, std::vector<double>> groups;
  for (Eigen::Index r = 0; r < n; ++r) {
    std::vector<double> key;
    for (Eigen::Index c = 0; c < x.cols(); ++c) key.push_back(x(r, c));
    groups[key].push_back(y(r));
  }
  LackOfFit& lof = fit.lack_of_fit;
  for (const auto& [key, ys] : groups) {
    double mean = 0.0;
    for (double v : ys) mean += v;
    mean /= static_cast<double>(ys.size());
    for (double v : ys) lof.ss_pure_error += (v - mean) * (v - mean);
    lof.df_pure_error += static_cast<int>(ys.size()) - 1;
  }
  lof.df_lack_of_fit = fit.df_residual - lof.df_pure_error;
  // Repeats that agree exactly (a deterministic run repeated) leave nothing to test against.
  lof.available = lof.df_pure_error > 0 && lof.df_lack_of_fit > 0 && lof.ss_pure_error > 0.0;
  if (lof.available) {
    lof.ss_lack_of_fit = fit.ss_residual - lof.ss_pure_error;
    lof.f = (lof.ss_lack_of_fit / lof.df_lack_of_fit) / (lof.ss_pure_error / lof.df_pure_error);
    lof.p = f_upper_tail(lof.f, lof.df_lack_of_fit, lof.df_pure_error);
  }
  return fit;
}

Eigen::VectorXd setting_for_target(const ModelFit& fit, std::size_t k, double target,
                                   double bound) {
  const auto kk = static_cast<Eigen::Index>(k);
  auto miss = [&](const Eigen::VectorXd& c) { return std::abs(fit.predict(c) - target); };
  // 1. The smallest miss over the box: a grid (about 2e5 points), then a pattern search from
  // its best point with halving steps.
  const int per_axis = std::max(5, static_cast<int>(std::pow(2e5, 1.0 / static_cast<double>(k))));
  Eigen::VectorXd best = Eigen::VectorXd::Zero(kk), x(kk);
  double best_miss = miss(best), lo = fit.predict(best), hi = lo;
  std::vector<int> idx(k, 0);
  for (bool done = false; !done;) {
    for (Eigen::Index j = 0; j < kk; ++j)
      x(j) = -bound + 2.0 * bound * idx[static_cast<std::size_t>(j)] / (per_axis - 1);
    const double v = fit.predict(x);
    lo = std::min(lo, v), hi = std::max(hi, v);
    if (std::abs(v - target) < best_miss) best = x, best_miss = std::abs(v - target);
    done = true;
    for (std::size_t j = 0; j < k; ++j) {
      if (++idx[j] < per_axis) {
        done = false;
        break;
      }
      idx[j] = 0;
    }
  }
  for (double step = 2.0 * bound / (per_axis - 1); step > 1e-10 * bound;) {
    bool moved = false;
    for (Eigen::Index j = 0; j < kk; ++j)
      for (double s : {-step, step}) {
        Eigen::VectorXd c = best;
        c(j) = std::clamp(c(j) + s, -bound, bound);
        if (miss(c) < best_miss) best = c, best_miss = miss(c), moved = true;
      }
    if (!moved) step /= 2.0;
  }
  const double tol = 1e-9 * std::max(hi - lo, 1e-300);
  if (best_miss > tol) return best;  // out of reach: the closest the model comes
  if (miss(Eigen::VectorXd::Zero(kk)) <= tol) return Eigen::VectorXd::Zero(kk);
  // 2. Within reach: many settings hit it (a contour); the one nearest the centre, from
  // the first crossing along each of 20000 rays (directions from a fixed-seed stream).
  std::uint64_t state = 0x9e3779b97f4a7c15ull;
  auto uniform = [&] {  // splitmix64 -> (0, 1)
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return (static_cast<double>((z ^ (z >> 31)) >> 11) + 0.5) * 0x1.0p-53;
  };
  double best_t = std::numeric_limits<double>::infinity();
  const int rays = k == 1 ? 2 : 20000, scan = 200;
  const double f0 = fit.predict(Eigen::VectorXd::Zero(kk)) - target;
  for (int ray = 0; ray < rays; ++ray) {
    Eigen::VectorXd u(kk);
    for (Eigen::Index j = 0; j < kk; ++j)  // Box-Muller: isotropic directions
      u(j) = k == 1 ? (ray == 0 ? 1.0 : -1.0)
                    : std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * M_PI * uniform());
    u.normalize();
    const double t_max = bound / u.cwiseAbs().maxCoeff();
    double a = 0.0, fa = f0;
    for (int s = 1; s <= scan; ++s) {
      const double b = t_max * s / scan;
      if (b >= best_t) break;
      const double fb = fit.predict(b * u) - target;
      if ((fa <= 0.0) != (fb <= 0.0)) {
        double l = a, r = b;
        for (int it = 0; it < 80; ++it) {
          const double m = 0.5 * (l + r);
          ((fit.predict(m * u) - target <= 0.0) == (fa <= 0.0) ? l : r) = m;
        }
        if (r < best_t) best_t = r, best = r * u;
        break;
      }
      a = b, fa = fb;
    }
  }
  return best;
}

Eigen::MatrixXd steepest_path(const ModelFit& linear, std::size_t k, double target,
                              std::size_t steps, double step) {
  const auto kk = static_cast<Eigen::Index>(k);
  Eigen::VectorXd d(kk);
  for (Eigen::Index j = 0; j < kk; ++j) {
    const auto it = std::find_if(linear.terms.begin(), linear.terms.end(), [&](const Term& t) {
      return t.factors.size() == 1 && t.factors[0] == static_cast<int>(j);
    });
    if (it == linear.terms.end())
      throw std::invalid_argument("steepest ascent needs every factor's main effect");
    d(j) = linear.tests[static_cast<std::size_t>(it - linear.terms.begin())].coefficient;
  }
  const double largest = d.cwiseAbs().maxCoeff();
  if (largest == 0.0) throw std::invalid_argument("a flat first-order model has no ascent");
  d /= largest;
  if (linear.predict(Eigen::VectorXd::Zero(kk)) > target) d = -d;
  Eigen::MatrixXd path(static_cast<Eigen::Index>(steps), kk);
  for (std::size_t i = 0; i < steps; ++i)
    path.row(static_cast<Eigen::Index>(i)) = (static_cast<double>(i + 1) * step) * d.transpose();
  return path;
}

}  // namespace tilth::study::doe

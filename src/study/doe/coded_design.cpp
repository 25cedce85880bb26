// Designs of experiments in coded units (coded_design.h).
#include "study/doe/coded_design.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

namespace tilth::study::doe {

Eigen::MatrixXd two_level_factorial(std::size_t k) {
  const std::size_t n = std::size_t{1} << k;
  Eigen::MatrixXd x(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(k));
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t f = 0; f < k; ++f)
      x(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(f)) = (r >> f) & 1u ? 1.0 : -1.0;
  return x;
}

namespace {

// Plackett and Burman's (1946) first rows (as tabulated in Montgomery, table 8.23).
constexpr std::array<std::string_view, 5> kFirstRows = {
    "+++-+--",                  // N = 8
    "++-+++---+-",              // N = 12
    "++++-+-++--+---",          // N = 16
    "++--++++-+-+----++-",      // N = 20
    "+++++-+-++--++--+-+----",  // N = 24
};

}  // namespace

std::size_t plackett_burman_runs(std::size_t factors) {
  for (const std::string_view row : kFirstRows)
    if (factors >= 1 && factors <= row.size()) return row.size() + 1;
  throw std::invalid_argument(
      fmt::format("Plackett-Burman designs here take 1 to 23 factors, not {}", factors));
}

Eigen::MatrixXd plackett_burman(std::size_t factors) {
  const std::size_t n = plackett_burman_runs(factors);
  std::string_view first;
  for (const std::string_view row : kFirstRows)
    if (row.size() + 1 == n) first = row;
  const std::size_t m = n - 1;
  Eigen::MatrixXd x(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(factors));
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t f = 0; f < factors; ++f) {
      // Row r is the first row shifted right r times; the last row is all minus.
      const char c = r == m ? '-' : first[(f + m - r) % m];
      x(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(f)) = c == '+' ? 1.0 : -1.0;
    }
  return x;
}

double axial_distance(std::size_t k, AxialDistance axial) {
  return axial == AxialDistance::kFaceCentred ? 1.0 : std::pow(static_cast<double>(1u << k), 0.25);
}

Eigen::MatrixXd central_composite(std::size_t k, std::size_t centre, AxialDistance axial) {
  if (k < 2 || k > 5)
    throw std::invalid_argument(
        fmt::format("central composite designs here take 2 to 5 factors, not {}", k));
  const Eigen::MatrixXd f = two_level_factorial(k);
  const auto nf = f.rows(), kk = static_cast<Eigen::Index>(k);
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(nf + 2 * kk + static_cast<Eigen::Index>(centre), kk);
  x.topRows(nf) = f;
  const double a = axial_distance(k, axial);
  for (Eigen::Index j = 0; j < kk; ++j) {
    x(nf + 2 * j, j) = -a;
    x(nf + 2 * j + 1, j) = a;
  }
  return x;
}

Eigen::MatrixXd box_behnken(std::size_t k, std::size_t centre) {
  if (k < 3 || k > 5)
    throw std::invalid_argument(
        fmt::format("Box-Behnken designs here take 3 to 5 factors, not {}", k));
  const auto kk = static_cast<Eigen::Index>(k);
  const Eigen::Index pairs = kk * (kk - 1) / 2;
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(4 * pairs + static_cast<Eigen::Index>(centre), kk);
  Eigen::Index r = 0;
  for (Eigen::Index i = 0; i < kk; ++i)
    for (Eigen::Index j = i + 1; j < kk; ++j)
      for (int s = 0; s < 4; ++s, ++r) {
        x(r, i) = s & 1 ? 1.0 : -1.0;
        x(r, j) = s & 2 ? 1.0 : -1.0;
      }
  return x;
}

}  // namespace tilth::study::doe

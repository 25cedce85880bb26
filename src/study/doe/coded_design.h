// study/doe/coded_design: the classical designs of experiments in coded units (each factor
// at -1 / +1 for its low / high level, 0 at the centre), one row per run, one column per
// factor (Montgomery, Design and Analysis of Experiments, 8th ed., ch. 6, 8 and 11).
#pragma once

#include <cstddef>

#include <Eigen/Dense>

namespace tilth::study::doe {

// The 2^k full factorial in standard (Yates) order: factor 0 alternates fastest.
Eigen::MatrixXd two_level_factorial(std::size_t k);

// Plackett-Burman screening for `factors` factors in N runs, N the smallest of 8, 12, 16,
// 20, 24 with N - 1 >= factors: the cyclic shifts of Plackett and Burman's (1946) first row
// and a last row of all -1. Columns past `factors` (dummies) are dropped. Throws
// std::invalid_argument for 0 or more than 23 factors.
Eigen::MatrixXd plackett_burman(std::size_t factors);
std::size_t plackett_burman_runs(std::size_t factors);

enum class AxialDistance {
  kRotatable,    // alpha = (2^k)^(1/4): the prediction variance depends only on the distance
  kFaceCentred,  // alpha = 1: every run within the low / high levels
};

// Central composite design: the 2^k factorial, 2k axial runs at +-alpha on each axis, then
// `centre` centre runs (k = 2 .. 5). Throws std::invalid_argument outside that range.
Eigen::MatrixXd central_composite(std::size_t k, std::size_t centre, AxialDistance axial);
double axial_distance(std::size_t k, AxialDistance axial);

// Box-Behnken design for k = 3 .. 5: every pair of factors at the four +-1 combinations
// with the others at 0, then `centre` centre runs (Box and Behnken 1960; for k = 3, 4, 5
// the pairs are all pairs). Throws std::invalid_argument outside that range.
Eigen::MatrixXd box_behnken(std::size_t k, std::size_t centre);

}  // namespace tilth::study::doe

#pragma once
// The one numeric comparison rule of the project, shared by tests and scene verdicts:
// |a - b| <= atol + rtol * max(|a|, |b|).
#include <algorithm>
#include <cmath>

namespace wp::core {

struct Tolerance {
  double atol = 0.0;
  double rtol = 0.0;
  bool accepts(double a, double b) const {
    return std::abs(a - b) <= atol + rtol * std::max(std::abs(a), std::abs(b));
  }
};

inline double relative_difference(double a, double b) {
  const double scale = std::max(std::abs(a), std::abs(b));
  return scale == 0.0 ? 0.0 : std::abs(a - b) / scale;
}

}  // namespace wp::core

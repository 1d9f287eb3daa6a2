#pragma once
// Sample points for scene sweeps.
#include <cmath>
#include <cstddef>
#include <vector>

namespace wp::validation {

// n points from lo to hi inclusive, evenly spaced.
inline std::vector<double> lin_space(double lo, double hi, std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = n == 1 ? lo : lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1);
  return v;
}

// n points from lo to hi inclusive, evenly spaced in log10 (lo, hi > 0).
inline std::vector<double> log_space(double lo, double hi, std::size_t n) {
  std::vector<double> v = lin_space(std::log10(lo), std::log10(hi), n);
  for (auto& x : v) x = std::pow(10.0, x);
  return v;
}

}  // namespace wp::validation

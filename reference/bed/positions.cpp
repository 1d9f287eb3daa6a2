#include "bed/positions.hpp"

#include <cmath>

#include "core/validate.hpp"

namespace wp::bed {

namespace {
// splitmix64: a portable, bitwise-reproducible stream (std:: distributions are not portable).
std::uint64_t next(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
double uniform_pm1(std::uint64_t& s) {  // in [-1, 1)
  return static_cast<double>(next(s) >> 11) * 0x1.0p-52 - 1.0;
}
}  // namespace

Positions lattice_positions(const Lattice& l) {
  core::require_range("columns", l.columns, 1, 1e7);
  core::require_range("rows", l.rows, 1, 1e7);
  core::require_positive("spacing", l.spacing);
  core::require_finite("origin", l.origin);
  core::require_range("jitter", l.jitter, 0.0, 0.5 * l.spacing, false, true);
  Positions p;
  const auto n = static_cast<std::size_t>(l.columns) * static_cast<std::size_t>(l.rows);
  p.x.reserve(n);
  p.y.reserve(n);
  std::uint64_t s = l.seed;
  const double pitch = l.hexagonal ? 0.5 * std::sqrt(3.0) * l.spacing : l.spacing;
  for (int j = 0; j < l.rows; ++j) {
    const double shift = l.hexagonal && j % 2 == 1 ? 0.5 * l.spacing : 0.0;
    for (int i = 0; i < l.columns; ++i) {
      p.x.push_back(l.origin + shift + l.spacing * i + l.jitter * uniform_pm1(s));
      p.y.push_back(l.origin + pitch * j);
    }
  }
  return p;
}

}  // namespace wp::bed

#pragma once
// The Chapter 2 viscosity sweep shared by the critical-velocity scenes (Figs 2-3..2-5):
// Table 2-1 with mu from 0.1 to 1e4 mPa s, every critical velocity at each point.
#include <vector>

#include "collision/parameters.hpp"
#include "framework/csv.hpp"

namespace wp::validation::ch2 {

struct SweepPoint {
  double viscosity;          // Pa s
  double capillary_number;   // at the general critical velocity (2-33)
  double general, numerical, viscous_limit, capillary_limit;  // critical velocities, m/s
  double stokes_2_24, stokes_2_29, stokes_2_30;               // as critical velocities k St*, m/s
};

// n viscosities log-spaced over Table 2-1's range; `numerical` only if with_numerical.
std::vector<SweepPoint> viscosity_sweep(const collision::CollisionParams& base, int n, bool with_numerical);

// The sweep as CSV columns (with the numerical column only if it was computed).
std::vector<Column> sweep_columns(const std::vector<SweepPoint>& s, bool with_numerical);

// Largest relative difference |a/b - 1| over the points where pred(point) holds (0 if none).
template <class A, class B, class Pred>
double max_rel_diff(const std::vector<SweepPoint>& s, A a, B b, Pred pred) {
  double m = 0.0;
  for (const auto& p : s)
    if (pred(p)) m = std::max(m, std::abs(a(p) / b(p) - 1.0));
  return m;
}

}  // namespace wp::validation::ch2

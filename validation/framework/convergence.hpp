#pragma once
// Three solutions on grids refined by a constant ratio: the observed order and Richardson's
// extrapolation, with Roache's grid convergence index (Roache 1998, factor of safety 1.25).
#include <cmath>

namespace wp::validation {

struct Convergence {
  double q = 0.0;         // (f0 - f1) / (f1 - f2): above 1 for monotone convergence
  double order = 0.0;     // ln |q| / ln ratio
  bool monotone = false;
  double limit = 0.0;     // Richardson's estimate; the finest value if not monotone
  double gci = 0.0;       // |limit - f2| * 1.25 / |f2|; 0 if not monotone
};

// The extrapolated value from the two finest solutions f1, f2 for a given order of convergence.
inline double richardson_limit(double f1, double f2, double ratio, double order) {
  return f2 + (f2 - f1) / (std::pow(ratio, order) - 1.0);
}

// f0, f1, f2 from the coarsest to the finest grid.
inline Convergence richardson(double f0, double f1, double f2, double ratio) {
  Convergence c;
  c.q = (f0 - f1) / (f1 - f2);
  c.order = std::log(std::abs(c.q)) / std::log(ratio);
  c.monotone = c.q > 1.0;
  c.limit = f2;
  if (c.monotone) {
    const double e = (f2 - f1) / (std::pow(ratio, c.order) - 1.0);
    c.limit = f2 + e;
    c.gci = 1.25 * std::abs(e) / std::abs(f2);
  }
  return c;
}

}  // namespace wp::validation

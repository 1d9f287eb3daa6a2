#include "rupture/dynamic/discrete_interface_tension.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/validate.hpp"

namespace wp::rupture::dynamic {
namespace {

// The constrained minimum of the discrete energy (in units of eps = 1, sigma = 1) with cell centres
// at x_i = (i - m - offset) h: the interface starts at x = 0, `offset` cells past centre m.
double constrained_minimum(double cahn, double offset, double window) {
  const double h = 1.0 / cahn, lambda = 3.0 / (2.0 * std::sqrt(2.0));
  const int m = static_cast<int>(std::ceil(window / h)), n = 2 * m + 1;
  Eigen::VectorXd phi(n);
  for (int i = 0; i < n; ++i) phi(i) = std::tanh((i - m - offset) * h / std::sqrt(2.0));
  const double volume = phi.segment(1, n - 2).sum();  // held: the ends stay at the tanh tails
  const int k = n - 2;                                // interior unknowns, then the multiplier nu
  Eigen::VectorXd x(k + 1), res(k + 1);
  x << phi.segment(1, k), 0.0;
  auto grad = [&](int i) {  // dE / dphi_i at interior point i (1-based in phi)
    const double p = phi(i);
    return lambda * (h * (p * p * p - p) - (phi(i + 1) - 2.0 * p + phi(i - 1)) / h);
  };
  for (int it = 0; it < 50; ++it) {
    phi.segment(1, k) = x.head(k);
    for (int i = 0; i < k; ++i) res(i) = grad(i + 1) - x(k);
    res(k) = x.head(k).sum() - volume;
    if (res.cwiseAbs().maxCoeff() < 1e-13) {
      double e = 0.0;
      for (int i = 0; i < n; ++i) e += lambda * h * std::pow(phi(i) * phi(i) - 1.0, 2) / 4.0;
      for (int i = 0; i + 1 < n; ++i) e += lambda * std::pow(phi(i + 1) - phi(i), 2) / (2.0 * h);
      return e;
    }
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(k + 1, k + 1);
    for (int i = 0; i < k; ++i) {
      const double p = phi(i + 1);
      J(i, i) = lambda * (h * (3.0 * p * p - 1.0) + 2.0 / h);
      if (i > 0) J(i, i - 1) = -lambda / h;
      if (i + 1 < k) J(i, i + 1) = -lambda / h;
      J(i, k) = -1.0;
      J(k, i) = 1.0;
    }
    x -= J.partialPivLu().solve(res);
  }
  throw core::SolverError("discrete_interface_tension: Newton did not converge (cahn = " + core::format_value(cahn) +
                          ", offset = " + core::format_value(offset) + ")");
}

}  // namespace

DiscreteInterfaceTension discrete_interface_tension(double cahn, double offset, double window) {
  core::require_range("cahn", cahn, 0.5, 4.0);
  core::require_finite("offset", offset);
  core::require_range("window", window, 4.0, 50.0);
  const double o = offset - std::floor(offset), d = 1e-4;  // central difference of the smooth potential
  return {constrained_minimum(cahn, o, window),
          (constrained_minimum(cahn, o + d, window) - constrained_minimum(cahn, o - d, window)) / (2.0 * d)};
}

LatticePotential lattice_potential(double cahn, int samples) {
  if (samples < 2) throw core::ParameterError("samples", core::format_value(samples), "[2, inf)");
  double lo = 1e300, hi = -1e300, sum = 0.0;
  for (int s = 0; s < samples; ++s) {
    const double e = discrete_interface_tension(cahn, 0.5 * s / (samples - 1)).sigma;
    lo = std::min(lo, e), hi = std::max(hi, e), sum += e;
  }
  const double mean = sum / samples;
  return {mean, 0.5 * (hi - lo) / mean};
}

}  // namespace wp::rupture::dynamic

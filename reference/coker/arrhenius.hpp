#pragma once
// Arrhenius laws for the temperature dependence the thesis gives at three temperatures only:
// the dry-out rate 1 / t_dry and the viscosity growth rate in real time (3.3.2, 3-4).
#include <vector>

#include "coker/fit_report.hpp"

namespace wp::coker {

// y(T) = y_ref exp(-T_a (1/T - 1/T_ref)), T in kelvin; T_a = E_a / R_gas.
struct ArrheniusLaw {
  double reference_temperature = 773.15;  // T_ref, K
  double log_value_at_reference = 0.0;    // ln y(T_ref)
  double activation_temperature = 0.0;    // T_a, K
  double operator()(double temperature_k) const;
  double prefactor() const;  // A = y(T -> inf)
};

struct ArrheniusFit {
  ArrheniusLaw law;
  FitReport report;  // parameters "ln y(T_ref)" and "T_a (K)"; residuals in ln y (over sigma)
};

// Least squares on ln y with Ceres. log_sigma > 0: the stated uncertainty of ln y (covariance not
// rescaled); log_sigma = 0: unknown, unit weights and covariance rescaled by chi2/dof (needs
// 3 or more points). T_ref = 1 / mean(1/T) makes the two parameters nearly uncorrelated.
ArrheniusFit fit_arrhenius(const std::vector<double>& temperature_k, const std::vector<double>& values,
                           double log_sigma = 0.0);

double celsius_to_kelvin(double temperature_c);

}  // namespace wp::coker

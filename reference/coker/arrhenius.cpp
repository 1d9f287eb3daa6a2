#include "coker/arrhenius.hpp"

#include <ceres/ceres.h>

#include <cmath>

#include "core/error.hpp"
#include "core/validate.hpp"

namespace wp::coker {

double celsius_to_kelvin(double temperature_c) { return temperature_c + 273.15; }

double ArrheniusLaw::operator()(double temperature_k) const {
  return std::exp(log_value_at_reference -
                  activation_temperature * (1.0 / temperature_k - 1.0 / reference_temperature));
}

double ArrheniusLaw::prefactor() const {
  return std::exp(log_value_at_reference + activation_temperature / reference_temperature);
}

namespace {
struct LogResidual {
  double inv_t_shift, log_y, inv_sigma;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = (x[0] - x[1] * inv_t_shift - log_y) * inv_sigma;
    return true;
  }
};
}  // namespace

ArrheniusFit fit_arrhenius(const std::vector<double>& temperature_k, const std::vector<double>& values,
                           double log_sigma) {
  if (temperature_k.size() != values.size())
    throw core::InputError("fit_arrhenius: " + std::to_string(temperature_k.size()) + " temperatures but " +
                           std::to_string(values.size()) + " values");
  core::require_non_negative("log_sigma", log_sigma);
  const std::size_t n = values.size();
  const bool rescale = log_sigma == 0.0;
  if (n < (rescale ? 3u : 2u))
    throw core::ParameterError("number of points", std::to_string(n),
                               rescale ? "[3, inf) when sigma is unknown" : "[2, inf)");
  double mean_inv = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    core::require_positive("temperature", temperature_k[i]);
    core::require_positive("value", values[i]);
    mean_inv += 1.0 / temperature_k[i] / static_cast<double>(n);
  }
  ArrheniusFit fit;
  fit.law.reference_temperature = 1.0 / mean_inv;
  double x[2] = {0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) x[0] += std::log(values[i]) / static_cast<double>(n);
  const double w = rescale ? 1.0 : 1.0 / log_sigma;
  ceres::Problem problem;
  std::vector<LogResidual> data;
  for (std::size_t i = 0; i < n; ++i) {
    data.push_back({1.0 / temperature_k[i] - mean_inv, std::log(values[i]), w});
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<LogResidual, 1, 2>(new LogResidual(data.back())), nullptr,
                             x);
  }
  ceres::Solver::Options opt;
  opt.linear_solver_type = ceres::DENSE_QR;
  opt.function_tolerance = 1e-15;
  opt.parameter_tolerance = 1e-15;
  opt.gradient_tolerance = 1e-15;
  ceres::Solver::Summary summary;
  ceres::Solve(opt, &problem, &summary);

  FitReport& r = fit.report;
  r.names = {"ln y(T_ref)", "T_a (K)"};
  r.values = Eigen::Vector2d(x[0], x[1]);
  r.converged = summary.IsSolutionUsable();
  for (const auto& d : data) {
    double res = 0.0;
    d(x, &res);
    r.residuals.push_back(res);
    r.chi2 += res * res;
  }
  r.dof = static_cast<int>(n) - 2;
  ceres::Covariance::Options copt;
  copt.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance cov(copt);
  std::vector<std::pair<const double*, const double*>> blocks{{x, x}};
  if (!cov.Compute(blocks, &problem)) throw core::SolverError("fit_arrhenius: covariance is rank deficient");
  Eigen::Matrix2d c;
  cov.GetCovarianceBlock(x, x, c.data());  // row-major, symmetric
  r.rescaled = rescale;
  if (rescale) c *= r.chi2 / r.dof;
  r.covariance = c;
  r.std_errors = c.diagonal().cwiseSqrt();
  fit.law.log_value_at_reference = x[0];
  fit.law.activation_temperature = x[1];
  return fit;
}

}  // namespace wp::coker

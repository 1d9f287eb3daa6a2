#include "coker/thickness_fit.hpp"

#include <ceres/ceres.h>

#include <cmath>

#include "core/error.hpp"

namespace wp::coker {

namespace {
constexpr double um = 1e-6;
const double rounding_sigma = 1.0 / std::sqrt(12.0);  // std of a uniform rounding error of one unit

// h(1) in um for h0 in um, 3-5 with l = 0
template <typename T>
T final_film_um(const T* x, double h0_um) {
  using std::pow;
  return pow(pow(T(h0_um), x[0]) - x[1], 1.0 / x[0]);
}

// The model's value of each kind of datum, x = (p, c, q), lengths in um.
template <typename T>
T model_yield(const T* x, const YieldDatum& d) {
  return final_film_um(x, d.film / um) / (d.film / um);
}
template <typename T>
T model_roughness_um(const T* x, const RoughnessDatum& d) {
  return d.initial_roughness / um + 0.5 * final_film_um(x, d.film / um);
}
// t where h(t) = h_a: ((h0^p - h_a^p) / c)^(1/q)
template <typename T>
T model_cutoff(const T* x, const CutoffDatum& d) {
  using std::pow;
  return pow((pow(T(d.film / um), x[0]) - pow(T(d.roughness / um), x[0])) / x[1], 1.0 / x[2]);
}

struct YieldResidual {
  YieldDatum d;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = (model_yield(x, d) - d.yield) / d.sigma;
    return true;
  }
};
struct RoughnessResidual {
  RoughnessDatum d;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = (model_roughness_um(x, d) - d.roughness / um) / (d.sigma / um);
    return true;
  }
};
struct CutoffResidual {
  CutoffDatum d;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = (model_cutoff(x, d) - d.time) / d.sigma;
    return true;
  }
};

std::vector<double> as_vector(const ThicknessCoefficients& k) { return {k.exponent, k.coefficient, k.time_exponent}; }
}  // namespace

namespace thesis {
ThicknessConstraints thickness_constraints() {
  ThicknessConstraints c;
  for (const auto& [h0, y] : {std::pair{10.0, 0.08}, {20.0, 0.10}, {30.0, 0.12}})
    c.yields.push_back({h0 * um, y, 0.01 * rounding_sigma});
  for (const auto& [h0, ha] : {std::pair{15.0, 7.2}, {20.0, 7.5}, {30.0, 8.3}})
    c.roughness.push_back({h0 * um, ha * um, 6.5 * um, 0.1 * rounding_sigma * um});
  constexpr double step = 0.01;
  for (const auto& [h0, ha, last] : {std::tuple{15.0, 7.2, 0.02}, {20.0, 7.5, 0.08}, {30.0, 8.3, 0.22}})
    c.cutoffs.push_back({h0 * um, ha * um, last + 0.5 * step, step * rounding_sigma});
  return c;
}
}  // namespace thesis

std::vector<double> constraint_values(const ThicknessCoefficients& k, const ThicknessConstraints& c) {
  const std::vector<double> x = as_vector(k);
  std::vector<double> out;
  for (const auto& d : c.yields) out.push_back(model_yield(x.data(), d));
  for (const auto& d : c.roughness) out.push_back(model_roughness_um(x.data(), d) * um);
  for (const auto& d : c.cutoffs) out.push_back(model_cutoff(x.data(), d));
  return out;
}

ThicknessConstraints with_values(const ThicknessConstraints& c, const std::vector<double>& v) {
  if (v.size() != c.size())
    throw core::InputError("with_values: " + std::to_string(v.size()) + " values for " + std::to_string(c.size()) +
                           " data");
  ThicknessConstraints out = c;
  std::size_t i = 0;
  for (auto& d : out.yields) d.yield = v[i++];
  for (auto& d : out.roughness) d.roughness = v[i++];
  for (auto& d : out.cutoffs) d.time = v[i++];
  return out;
}

ThicknessFit fit_thickness(const ThicknessConstraints& c, const ThicknessCoefficients& start) {
  std::vector<double> x = as_vector(ThicknessCorrelation(start).coefficients());
  ceres::Problem problem;
  for (const auto& d : c.yields)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<YieldResidual, 1, 3>(new YieldResidual{d}), nullptr,
                             x.data());
  for (const auto& d : c.roughness)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<RoughnessResidual, 1, 3>(new RoughnessResidual{d}),
                             nullptr, x.data());
  for (const auto& d : c.cutoffs)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<CutoffResidual, 1, 3>(new CutoffResidual{d}), nullptr,
                             x.data());
  const double lo[3] = {0.02, 1e-3, 0.05}, hi[3] = {1.0, 10.0, 1.0};
  for (int i = 0; i < 3; ++i) {
    problem.SetParameterLowerBound(x.data(), i, lo[i]);
    problem.SetParameterUpperBound(x.data(), i, hi[i]);
  }
  ceres::Solver::Options opt;
  opt.linear_solver_type = ceres::DENSE_QR;
  opt.max_num_iterations = 500;
  opt.function_tolerance = 1e-15;
  opt.parameter_tolerance = 1e-14;
  opt.gradient_tolerance = 1e-14;
  ceres::Solver::Summary summary;
  ceres::Solve(opt, &problem, &summary);

  ThicknessFit fit;
  fit.coefficients = {x[0], x[1], x[2], 0.0};
  FitReport& r = fit.report;
  r.names = {"p", "c", "q"};
  r.values = Eigen::Vector3d(x[0], x[1], x[2]);
  r.converged = summary.IsSolutionUsable();
  const std::vector<double> model = constraint_values(fit.coefficients, c);
  std::size_t i = 0;
  const auto push = [&](double data, double sigma) {
    r.residuals.push_back((model[i++] - data) / sigma);
    r.chi2 += r.residuals.back() * r.residuals.back();
  };
  for (const auto& d : c.yields) push(d.yield, d.sigma);
  for (const auto& d : c.roughness) push(d.roughness, d.sigma);
  for (const auto& d : c.cutoffs) push(d.time, d.sigma);
  r.dof = static_cast<int>(c.size()) - 3;
  ceres::Covariance::Options copt;
  copt.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance cov(copt);
  std::vector<std::pair<const double*, const double*>> blocks{{x.data(), x.data()}};
  if (!cov.Compute(blocks, &problem)) throw core::SolverError("fit_thickness: covariance is rank deficient");
  Eigen::Matrix3d m;
  cov.GetCovarianceBlock(x.data(), x.data(), m.data());
  r.covariance = m;
  r.std_errors = m.diagonal().cwiseSqrt();
  return fit;
}

}  // namespace wp::coker

// Ceres fits of Chapter 3: exact recovery, covariance against linear-regression algebra, round trips.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "coker/arrhenius.hpp"
#include "coker/gaussian_noise.hpp"
#include "coker/temperature_model.hpp"
#include "coker/thickness_fit.hpp"
#include "core/error.hpp"

using namespace wp::coker;

TEST(CokerArrhenius, ExactDataRecovered) {
  ArrheniusLaw truth{750.0, std::log(0.05), 11000.0};
  std::vector<double> T, y;
  for (double t = 650.0; t <= 810.0; t += 20.0) T.push_back(t), y.push_back(truth(t));
  const ArrheniusFit f = fit_arrhenius(T, y, 0.01);
  EXPECT_TRUE(f.report.converged);
  EXPECT_NEAR(f.law.activation_temperature, 11000.0, 1e-6);
  for (double t : T) EXPECT_NEAR(f.law(t) / truth(t), 1.0, 1e-10);
  EXPECT_LT(f.report.chi2, 1e-16);
}

TEST(CokerArrhenius, CovarianceEqualsLinearRegressionAlgebra) {
  // ln y = b0 - Ta (1/T - 1/T_ref) is linear: Cov = sigma^2 (X^T X)^-1 exactly
  const std::vector<double> T{673.15, 700.0, 730.0, 776.15, 803.15};
  const std::vector<double> y{0.004, 0.01, 0.02, 0.04, 0.07};
  const double sigma = 0.05;
  const ArrheniusFit f = fit_arrhenius(T, y, sigma);
  Eigen::MatrixXd X(5, 2);
  for (int i = 0; i < 5; ++i)
    X(i, 0) = 1.0, X(i, 1) = -(1.0 / T[static_cast<std::size_t>(i)] - 1.0 / f.law.reference_temperature);
  const Eigen::Matrix2d cov = sigma * sigma * (X.transpose() * X).inverse();
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(f.report.covariance(i, j), cov(i, j), 1e-8 * std::abs(cov(i, i))) << i << j;
}

TEST(CokerArrhenius, RoundTripWithinStandardErrors) {
  const ArrheniusLaw truth = fit_dry_out_rate(thesis::arrhenius_data()).law;
  GaussianNoise noise(42);
  std::vector<double> T, y;
  for (double tc = 400.0; tc <= 530.0; tc += 10.0) {
    T.push_back(celsius_to_kelvin(tc));
    y.push_back(truth(T.back()) * std::exp(0.03 * noise.next()));
  }
  const ArrheniusFit f = fit_arrhenius(T, y, 0.03);
  EXPECT_LE(std::abs(f.law.activation_temperature - truth.activation_temperature), 3 * f.report.std_errors[1]);
  EXPECT_LE(std::abs(f.report.values[0] - std::log(truth(f.law.reference_temperature))), 3 * f.report.std_errors[0]);
}

TEST(CokerArrhenius, BadInput) {
  EXPECT_THROW(fit_arrhenius({700.0, 800.0}, {1.0}), wp::core::InputError);
  try {
    fit_arrhenius({700.0, 800.0}, {1.0, 2.0});
    FAIL();
  } catch (const wp::core::ParameterError& e) {
    EXPECT_STREQ(e.what(), "number of points = 2 is outside the allowed range [3, inf) when sigma is unknown");
  }
  EXPECT_THROW(fit_arrhenius({700.0, 800.0, 900.0}, {1.0, -2.0, 3.0}), wp::core::ParameterError);
}

TEST(CokerThicknessFit, NoiseFreeConstraintsRecoverTheCoefficients) {
  const ThicknessConstraints c = thesis::thickness_constraints();
  ThicknessCoefficients truth{0.16, 0.5, 0.32, 0.0};
  ThicknessCoefficients start = thesis::thickness_3_5();
  const ThicknessFit f = fit_thickness(with_values(c, constraint_values(truth, c)), start);
  EXPECT_NEAR(f.coefficients.exponent, 0.16, 1e-7);
  EXPECT_NEAR(f.coefficients.coefficient, 0.5, 1e-6);
  EXPECT_NEAR(f.coefficients.time_exponent, 0.32, 1e-7);
  EXPECT_LT(f.report.chi2, 1e-10);
}

TEST(CokerThicknessFit, RoundTripWithinStandardErrors) {
  const ThicknessConstraints c = thesis::thickness_constraints();
  const ThicknessCoefficients truth = thesis::thickness_3_5();
  std::vector<double> v = constraint_values(truth, c);
  const std::vector<double> sigma{c.yields[0].sigma,    c.yields[1].sigma,    c.yields[2].sigma,
                                  c.roughness[0].sigma, c.roughness[1].sigma, c.roughness[2].sigma,
                                  c.cutoffs[0].sigma,   c.cutoffs[1].sigma,   c.cutoffs[2].sigma};
  GaussianNoise noise(2010);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] += sigma[i] * noise.next();
  const ThicknessFit f = fit_thickness(with_values(c, v), truth);
  const double x[3] = {truth.exponent, truth.coefficient, truth.time_exponent};
  for (long k = 0; k < 3; ++k) EXPECT_LE(std::abs(f.report.values[k] - x[k]), 3 * f.report.std_errors[k]) << k;
  EXPECT_EQ(f.report.dof, 6);
  EXPECT_EQ(f.report.residuals.size(), 9u);
}

TEST(CokerThicknessFit, ThesisConstraintsFitBetterThanThesisCoefficients) {
  const ThicknessConstraints c = thesis::thickness_constraints();
  const ThicknessFit f = fit_thickness(c);
  ASSERT_TRUE(f.report.converged);
  const std::vector<double> m = constraint_values(thesis::thickness_3_5(), c);
  double chi2 = 0.0;
  std::size_t i = 0;
  for (const auto& d : c.yields) chi2 += std::pow((m[i++] - d.yield) / d.sigma, 2);
  for (const auto& d : c.roughness) chi2 += std::pow((m[i++] - d.roughness) / d.sigma, 2);
  for (const auto& d : c.cutoffs) chi2 += std::pow((m[i++] - d.time) / d.sigma, 2);
  EXPECT_LT(f.report.chi2, chi2);
  EXPECT_TRUE((f.report.std_errors.array() > 0).all());
}

#pragma once
// Fit of the thickness correlation 3-5 (p, c, q with l = 0) to the constraints the thesis states
// in words (3.3.2, 3.4.1), since the data it was built on are not published.
#include <vector>

#include "coker/fit_report.hpp"
#include "coker/thickness.hpp"

namespace wp::coker {

struct YieldDatum {           // coke yield h(1)/h0 (3.3.2, condition 2)
  double film, yield, sigma;  // h0 (m), yield (-), its uncertainty (-)
};
struct RoughnessDatum {                              // final roughness h_a = h_a,0 + h(1)/2 (3.3.2, assumption 4)
  double film, roughness, initial_roughness, sigma;  // m
};
struct CutoffDatum {                    // h(t_c) = h_a at t_c = last sticky grid time + step/2 (3.4.1)
  double film, roughness, time, sigma;  // m, m, normalized time, its uncertainty
};
struct ThicknessConstraints {
  std::vector<YieldDatum> yields;
  std::vector<RoughnessDatum> roughness;
  std::vector<CutoffDatum> cutoffs;
  std::size_t size() const { return yields.size() + roughness.size() + cutoffs.size(); }
};

namespace thesis {
// Yields 8, 10, 12 % for 10, 20, 30 um (rounded to 1 %: sigma 0.01/sqrt(12)); roughness 7.2, 7.5,
// 8.3 um for 15, 20, 30 um (printed to 0.1 um: sigma 0.1/sqrt(12) um); last sticky grid times
// 0.02, 0.08, 0.22 (grid step 0.01: t_c in the next cell, sigma 0.01/sqrt(12)).
ThicknessConstraints thickness_constraints();
}  // namespace thesis

// The model's value of each datum (same order: yields, roughness, cut-off times).
std::vector<double> constraint_values(const ThicknessCoefficients& k, const ThicknessConstraints& c);
// The same constraints with each datum replaced by `values` (for synthetic round trips).
ThicknessConstraints with_values(const ThicknessConstraints& c, const std::vector<double>& values);

struct ThicknessFit {
  ThicknessCoefficients coefficients;  // fitted p, c, q (l = 0)
  FitReport report;                    // parameters "p", "c", "q"
};
// Weighted least squares with Ceres from `start`, bounds p in [0.02, 1], c in [1e-3, 10],
// q in [0.05, 1]; covariance not rescaled (the sigmas are stated).
ThicknessFit fit_thickness(const ThicknessConstraints& c, const ThicknessCoefficients& start = {});

}  // namespace wp::coker

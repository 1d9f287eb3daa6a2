#pragma once
// The result of one least-squares fit: parameters, standard errors (Ceres covariance), residuals.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace wp::coker {

struct FitReport {
  std::vector<std::string> names;  // one per parameter
  Eigen::VectorXd values;          // fitted parameters
  Eigen::VectorXd std_errors;      // sqrt(diag(covariance))
  Eigen::MatrixXd covariance;      // (J^T J)^-1 of the weighted residuals, times chi2/dof if rescaled
  std::vector<double> residuals;   // weighted residuals (model - data) / sigma at the solution
  double chi2 = 0.0;               // sum of squared weighted residuals
  int dof = 0;                     // residuals - parameters
  bool converged = false;          // Ceres reported a usable solution
  bool rescaled = false;           // sigma unknown: covariance scaled by chi2 / dof
};

}  // namespace wp::coker

#include "rupture/parabolic_bridge.hpp"

#include <ceres/jet.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"
#include "rupture/gauss_legendre.hpp"

namespace wp::rupture {
namespace {

using std::asin;
using std::atan;
using std::log;
using std::sinh;
using std::sqrt;
using Jet7 = ceres::Jet<double, 7>;
constexpr double pi = core::pi;
constexpr int kNodes = 32;  // the area integrand is smooth: 32 nodes reach round-off here

// pi-free integral of y^2 from 0 to X for y = a x^2 + b x + c.
template <typename T>
T square_integral(const T& a, const T& b, const T& c, const T& X) {
  const T X2 = X * X;
  return X * (a * a * X2 * X2 / 5.0 + a * b * X2 * X / 2.0 + (b * b + 2.0 * a * c) * X2 / 3.0 +
              b * c * X + c * c);
}

// integral of y sqrt(1 + y'^2) over [0, d] (the free surface / 2 pi, left side of 4-12).
template <typename T>
T surface_integral(const T& a, const T& b, const T& c, const T& d) {
  const auto& gl = GaussLegendre<kNodes>::get();
  T sum = T(0.0);
  for (std::size_t k = 0; k < kNodes; ++k) {
    const T x = 0.5 * d * (1.0 + gl.x[k]);
    const T y = (a * x + b) * x + c;
    const T slope = 2.0 * a * x + b;
    sum += gl.w[k] * y * sqrt(1.0 + slope * slope);
  }
  return 0.5 * d * sum;
}

// (4-10), (4-11): spherical cap of height h and base radius y.
template <typename T>
T cap_volume(const T& h, const T& y) {
  return pi * h / 6.0 * (3.0 * y * y + h * h);
}

// (4-14): the droplet height T solves T^3 + 3 y^2 T = K, K = 6 V_L / pi + h (h^2 + 3 y^2);
// the one real root in hyperbolic form, T = 2 y sinh(asinh(K / (2 y^3)) / 3).
template <typename T>
T droplet_height(const T& K, const T& y) {
  const T z = K / (2.0 * y * y * y);
  const T asinh_z = log(z + sqrt(z * z + 1.0));
  return 2.0 * y * sinh(asinh_z / 3.0);
}

// Where the liquid splits: the parabola's vertex clamped to [0, d] (EQUATIONS.md's reading; the
// thesis does not say). For a concave bridge (a > 0) it is the neck; for a convex one (a < 0) the
// belly, which keeps the split symmetric for equal spheres and angles.
template <typename T>
T neck_position(const T& a, const T& b, const T& d) {
  if (a == T(0.0)) return 0.5 * d;
  const T xv = -b / (2.0 * a);
  if (xv < T(0.0)) return T(0.0);
  if (xv > d) return d;
  return xv;
}

template <typename T>
struct Evaluation {
  std::array<T, 7> res;
  T liquid_i, droplet_i, droplet_j;
};

template <typename T>
Evaluation<T> evaluate(const BridgeParams& p, const std::array<T, 7>& u) {
  const T &a = u[0], &b = u[1], &c = u[2], &d = u[3], &hi = u[4], &hj = u[5], &S = u[6];
  const double ri = p.radius_i, rj = p.radius_j;
  const double length = std::cbrt(p.volume);  // residual scales
  const T yd = (a * d + b) * d + c;
  Evaluation<T> e;
  // (4-4), (4-5): the contact-line radii on the spheres.
  e.res[0] = (c - sqrt(2.0 * ri * hi - hi * hi)) / length;
  e.res[1] = (yd - sqrt(2.0 * rj * hj - hj * hj)) / length;
  // (4-6)
  e.res[2] = (d - S - hi - hj) / length;
  // (4-7), (4-8): contact angles from the slope of the parabola and the filling angles.
  e.res[3] = atan(b) + pi / 2 - asin(c / ri) - p.contact_angle_i;
  e.res[4] = -atan(2.0 * a * d + b) + pi / 2 - asin(yd / rj) - p.contact_angle_j;
  // (4-9): liquid volume = body of revolution minus the two sphere caps inside it.
  const T cap_i = cap_volume(hi, c), cap_j = cap_volume(hj, yd);
  const T volume = pi * square_integral(a, b, c, d) - cap_i - cap_j;
  e.res[5] = (volume - p.volume) / p.volume;
  // Liquid on each side of the neck (our reading: the thesis does not say where it splits).
  const T xn = neck_position(a, b, d);
  e.liquid_i = pi * square_integral(a, b, c, xn) - cap_i;
  const T liquid_j = volume - e.liquid_i;
  // (4-13), (4-14): droplet areas 2 pi u T = pi (T^2 + y^2); (4-12) divided by pi.
  e.droplet_i = droplet_height(6.0 * e.liquid_i / pi + hi * (hi * hi + 3.0 * c * c), c);
  e.droplet_j = droplet_height(6.0 * liquid_j / pi + hj * (hj * hj + 3.0 * yd * yd), yd);
  const T drops = e.droplet_i * e.droplet_i + c * c + e.droplet_j * e.droplet_j + yd * yd;
  e.res[6] = (2.0 * surface_integral(a, b, c, d) - drops) / (length * length);
  return e;
}

double max_norm(const std::array<double, 7>& r) {
  double m = 0.0;
  for (double v : r) m = std::isfinite(v) ? std::max(m, std::abs(v)) : INFINITY;
  return m;
}

std::string describe(const BridgeParams& p) {
  return "V = " + core::format_value(p.volume) + ", theta_i = " + core::format_value(p.contact_angle_i) +
         " rad, theta_j = " + core::format_value(p.contact_angle_j) + " rad";
}

}  // namespace

ParabolicUnknowns ParabolicUnknowns::from_array(const std::array<double, 7>& u) {
  return {u[0], u[1], u[2], u[3], u[4], u[5], u[6]};
}

ParabolicBridge::ParabolicBridge(const BridgeParams& p) : p_(p) {
  validate(p_);
  if (p_.bond != 0.0) core::require_range("bond (the parabolic model has no gravity)", p_.bond, 0.0, 0.0);
}

std::array<double, 7> ParabolicBridge::residuals(const ParabolicUnknowns& u) const {
  return evaluate<double>(p_, u.as_array()).res;
}

std::array<std::array<double, 7>, 7> ParabolicBridge::jacobian(const ParabolicUnknowns& u) const {
  const auto x = u.as_array();
  std::array<Jet7, 7> xj;
  for (int k = 0; k < 7; ++k) xj[static_cast<std::size_t>(k)] = Jet7(x[static_cast<std::size_t>(k)], k);
  const auto e = evaluate<Jet7>(p_, xj);
  std::array<std::array<double, 7>, 7> J{};
  for (std::size_t i = 0; i < 7; ++i)
    for (std::size_t k = 0; k < 7; ++k) J[i][k] = e.res[i].v[static_cast<Eigen::Index>(k)];
  return J;
}

// A cylinder-like start at separation S: contact radius y from V = pi y^2 (S + y^2 / (2 R)),
// slopes from (4-7), (4-8), and a parabola through the slope at each end.
ParabolicUnknowns ParabolicBridge::start_values(double S) const {
  const double rbar = 2.0 * p_.radius_i * p_.radius_j / (p_.radius_i + p_.radius_j);
  const double y2 = (-pi * S + std::sqrt(pi * pi * S * S + 2.0 * pi * p_.volume / rbar)) * rbar / pi;
  const double y = std::min(std::sqrt(y2), 0.95 * std::min(p_.radius_i, p_.radius_j));
  const double phi_i = std::asin(y / p_.radius_i), phi_j = std::asin(y / p_.radius_j);
  const double hi = p_.radius_i * (1.0 - std::cos(phi_i)), hj = p_.radius_j * (1.0 - std::cos(phi_j));
  const double b = std::tan(p_.contact_angle_i + phi_i - pi / 2);
  const double slope_j = -std::tan(p_.contact_angle_j + phi_j - pi / 2);
  const double d = S + hi + hj;
  return {(slope_j - b) / (2.0 * d), b, y, d, hi, hj, S};
}

// Starts at the given S0 (else 0.75 x Willett) and, if that fails or lands on an unphysical
// root, at fractions of 0.75 x Willett (the
// basin of the physical root lies below it: from far above, Newton finds a parabola crossing
// the axis).
ParabolicSolution ParabolicBridge::solve(const ParabolicOptions& opt) const {
  // Willett's correlation with the harmonic-mean radius (not validated: a start may be far off).
  const double r_eff = 2.0 * p_.radius_i * p_.radius_j / (p_.radius_i + p_.radius_j);
  const double v13 = std::cbrt(p_.volume) / r_eff;
  const double willett = r_eff * (1.0 + 0.25 * (p_.contact_angle_i + p_.contact_angle_j)) * (v13 + 0.1 * v13 * v13);
  const double S0 = 0.75 * willett;
  if (opt.start_rupture_distance) core::require_positive("start_rupture_distance", *opt.start_rupture_distance);
  std::vector<double> starts;
  if (opt.start_rupture_distance) starts.push_back(*opt.start_rupture_distance);
  for (double scale : {1.0, 0.7, 0.5, 0.35, 0.25, 0.15}) starts.push_back(S0 * scale);
  std::string first_error;
  for (double start : starts) {
    try {
      return solve_from(start, opt);
    } catch (const core::SolverError& e) {
      if (first_error.empty()) first_error = e.what();
    }
  }
  throw core::SolverError(first_error);
}

ParabolicSolution ParabolicBridge::solve_from(double S0, const ParabolicOptions& opt) const {
  auto x = start_values(S0).as_array();
  auto F = residuals(ParabolicUnknowns::from_array(x));
  double norm = max_norm(F);
  int it = 0;
  // Newton with backtracking on the max-norm; steps leaving the domain (NaN) are halved.
  for (; it < opt.max_iterations && !(norm <= opt.tolerance); ++it) {
    const auto Ja = jacobian(ParabolicUnknowns::from_array(x));
    Eigen::Matrix<double, 7, 7> J;
    Eigen::Matrix<double, 7, 1> f;
    for (int i = 0; i < 7; ++i) {
      f(i) = F[static_cast<std::size_t>(i)];
      for (int k = 0; k < 7; ++k) J(i, k) = Ja[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)];
    }
    const Eigen::Matrix<double, 7, 1> dx = J.fullPivLu().solve(-f);
    double lambda = 1.0;
    bool accepted = false;
    for (int half = 0; half < 40 && !accepted; ++half, lambda *= 0.5) {
      std::array<double, 7> xn;
      for (std::size_t k = 0; k < 7; ++k) xn[k] = x[k] + lambda * dx(static_cast<Eigen::Index>(k));
      const auto Fn = residuals(ParabolicUnknowns::from_array(xn));
      const double nn = max_norm(Fn);
      if (nn < (1.0 - 1e-4 * lambda) * norm) {
        x = xn;
        F = Fn;
        norm = nn;
        accepted = true;
      }
    }
    if (!accepted) break;
  }
  if (!(norm <= opt.tolerance))
    throw core::SolverError("parabolic bridge: Newton iteration did not converge for " + describe(p_) +
                            " (residual " + core::format_value(norm) + " after " + std::to_string(it) +
                            " iterations)");
  const auto u = ParabolicUnknowns::from_array(x);
  const auto e = evaluate<double>(p_, x);
  const double y_neck = [&] {
    const double xn = neck_position(u.a, u.b, u.d);
    return (u.a * xn + u.b) * xn + u.c;
  }();
  std::string why;
  if (!(u.h_i > 0.0 && u.h_i <= p_.radius_i && u.h_j > 0.0 && u.h_j <= p_.radius_j))
    why = "the filling angle exceeds 90 deg (the bridge would wrap the sphere beyond its equator)";
  else if (!(u.rupture_distance > 0.0))
    why = "the rupture distance is not positive";
  else if (!(y_neck > 0.0) || !(std::min(u.c, (u.a * u.d + u.b) * u.d + u.c) > 0.0))
    why = "the parabola crosses the axis";
  else if (!(e.liquid_i >= 0.0 && e.liquid_i <= p_.volume))
    why = "the liquid split at the neck is outside [0, V]";
  if (!why.empty())
    throw core::SolverError("parabolic bridge: no physical root for " + describe(p_) + ": " + why);
  return {u, u.rupture_distance, e.liquid_i / p_.volume, e.droplet_i, e.droplet_j, it};
}

Profile ParabolicSolution::profile(int points) const {
  core::require_range("profile points", points, 2, 100000);
  Profile p;
  const auto& u = unknowns;
  for (int k = 0; k < points; ++k) {
    const double x = u.d * k / (points - 1);
    p.z.push_back(x - u.h_i);
    p.r.push_back((u.a * x + u.b) * x + u.c);
  }
  return p;
}

}  // namespace wp::rupture

#include "bed/coupling.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"

namespace wp::bed {

namespace {
constexpr double switch_voidage = 0.8;  // Gidaspow's hard switch between Ergun and Wen-Yu

// Wen-Yu drag coefficient C_d Re (so that Re -> 0 is finite): 24 (1 + 0.15 Re^0.687), 0.44 Re above 1000.
double cd_times_re(double re) { return re <= 1000.0 ? 24.0 * (1.0 + 0.15 * std::pow(re, 0.687)) : 0.44 * re; }

// beta / eps_s with eps_g^-2.65 given (the per-cell cache of the DEM loop)
double beta_over_eps_s(double eps_g, double slip, double d, double rho_g, double mu_g, double eps_g_pow) {
  // Ergun branch: 150 eps_s mu / (eps_g d^2) + 1.75 rho |u| / d
  if (eps_g <= switch_voidage) return 150.0 * (1.0 - eps_g) * mu_g / (eps_g * d * d) + 1.75 * rho_g * slip / d;
  // Wen-Yu branch: 0.75 C_d eps_g rho |u| eps_g^-2.65 / d, written with C_d |u| = (C_d Re) mu / (eps_g rho d)
  const double re = eps_g * rho_g * d * slip / mu_g;
  return 0.75 * cd_times_re(re) * mu_g * eps_g_pow / (d * d);
}
}  // namespace

double gidaspow_beta_over_eps_s(double eps_g, double slip, double d, double rho_g, double mu_g) {
  return beta_over_eps_s(eps_g, slip, d, rho_g, mu_g, eps_g > switch_voidage ? std::pow(eps_g, -2.65) : 0.0);
}

Coupling::Coupling(const GasParams& gas, const std::vector<double>& radius)
    : grid_(gas.grid), rho_g_(gas.density), mu_g_(gas.viscosity), inv_cell_volume_(1.0 / gas.grid.cell_volume()) {
  core::require_positive("gas_density", rho_g_);
  core::require_positive("gas_viscosity", mu_g_);
  vp_.resize(radius.size());
  for (std::size_t k = 0; k < radius.size(); ++k) {
    core::require_positive("radius", radius[k]);
    vp_[k] = 4.0 / 3.0 * core::pi * radius[k] * radius[k] * radius[k];
  }
  const auto n = static_cast<std::size_t>(grid_.nx * grid_.ny);
  cell_.assign(radius.size(), 0);
  solid_.assign(n, 0.0);
  eps_g_.assign(n, 1.0);
  wen_yu_factor_.assign(n, 1.0);
}

void Coupling::update_voidage(const Particles& p) {
  const double idx = 1.0 / grid_.dx(), idy = 1.0 / grid_.dy();
  std::fill(solid_.begin(), solid_.end(), 0.0);
  for (std::size_t k = 0; k < p.size(); ++k) {
    const int i = std::clamp(static_cast<int>(std::floor(p.x[k] * idx)), 0, grid_.nx - 1);
    const int j = std::clamp(static_cast<int>(std::floor(p.y[k] * idy)), 0, grid_.ny - 1);
    const int c = i + grid_.nx * j;
    cell_[k] = c;
    solid_[static_cast<std::size_t>(c)] += vp_[k];
  }
  for (std::size_t c = 0; c < solid_.size(); ++c) {
    // eps_s = sum(4/3 pi r^3) / (dx dy dz)
    const double eg = 1.0 - solid_[c] * inv_cell_volume_;
    if (!(eg > 0.0))
      throw core::SolverError("coupling: cell " + std::to_string(c) + " is overfull (gas voidage " +
                              core::format_value(eg) + ")");
    eps_g_[c] = eg;
    wen_yu_factor_[c] = eg > switch_voidage ? std::pow(eg, -2.65) : 0.0;
  }
}

void Coupling::particle_forces(const Gas& gas, Particles& p, GasSources* sources) {
  const auto& uc = gas.centre_u();
  const auto& vc = gas.centre_v();
  const auto& gx = gas.grad_px();
  const auto& gy = gas.grad_py();
  if (sources) {
    sources->k.assign(eps_g_.size(), 0.0);
    sources->kvx.assign(eps_g_.size(), 0.0);
    sources->kvy.assign(eps_g_.size(), 0.0);
  }
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto c = static_cast<std::size_t>(cell_[k]);
    const double sx = uc[c] - p.vx[k], sy = vc[c] - p.vy[k];
    const double slip = std::sqrt(sx * sx + sy * sy);
    const double beta_s = beta_over_eps_s(eps_g_[c], slip, 2.0 * p.radius[k], rho_g_, mu_g_, wen_yu_factor_[c]);
    const double kp = beta_s * vp_[k];  // K_p = beta V_p / eps_s
    // F = K_p (u_g - v_p) - V_p grad P
    p.efx[k] = kp * sx - vp_[k] * gx[c];
    p.efy[k] = kp * sy - vp_[k] * gy[c];
    if (sources) {
      sources->k[c] += kp * inv_cell_volume_;
      sources->kvx[c] += kp * p.vx[k] * inv_cell_volume_;
      sources->kvy[c] += kp * p.vy[k] * inv_cell_volume_;
    }
  }
}

}  // namespace wp::bed

#pragma once
// The contact law of the bed DEM as stateless kernels (linear spring-dashpot, Cundall & Strack
// tangential spring with Coulomb's limit), as MFIX-DEM defines them (data/mfix-fluid-bed-2d.md).
#include <cmath>
#include <numbers>

namespace wp::bed::contact {

// c(e) = 2 |ln e| / sqrt(pi^2 + ln^2 e), so that eta_n = c(e) sqrt(m_eff k_n)  (5-10); c(1) = 0.
inline double dashpot_factor(double e) {
  const double l = std::log(e);
  return 2.0 * std::abs(l) / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

// Normal dashpot of a contact with restitution e: eta_n = 2 sqrt(m_eff k_n) |ln e| / sqrt(pi^2 + ln^2 e)  (5-10)
inline double normal_dashpot(double e, double m_eff, double kn) { return dashpot_factor(e) * std::sqrt(m_eff * kn); }

// Effective mass m_i m_j / (m_i + m_j) (m_eff = m at a wall).
inline double effective_mass(double mi, double mj) { return mi * mj / (mi + mj); }

// Duration of one contact, t_coll = pi / sqrt(k_n/m_eff - eta_n^2/(4 m_eff^2)) (MFIX), with eta_n from e.
inline double collision_time(double kn, double m_eff, double e) {
  const double c = dashpot_factor(e);
  return std::numbers::pi / std::sqrt(kn / m_eff * (1.0 - 0.25 * c * c));
}

// Repulsive normal force magnitude k_n delta + eta_n v_n (v_n > 0 approaching); no clamp of the
// attraction the dashpot gives at the end of a contact (MFIX).
inline double normal_force(double kn, double delta, double eta_n, double vn) { return kn * delta + eta_n * vn; }

// Tangential force on body i along t = z x n. The spring xi grows by dt v_t; f_t = -k_t xi - eta_t v_t;
// if |f_t| > mu |f_n| the contact slides: f_t is cut to mu |f_n| and the spring reset to
// |xi| = mu |f_n| / k_t. Written with selects (stick and slide alternate unpredictably in a bed).
inline double tangential_force(double& xi, double vt, double fn, double kt, double inv_kt, double eta_t, double mu,
                               double dt) {
  const double s = xi + dt * vt;
  const double ft = -kt * s - eta_t * vt;
  const double limit = mu * std::abs(fn);
  const double cut = std::copysign(limit, ft);
  const bool slides = std::abs(ft) > limit;
  xi = slides ? -cut * inv_kt : s;
  return slides ? cut : ft;
}

}  // namespace wp::bed::contact

#pragma once
// Liquid-bridge geometry and forces between two identical spheres (thesis section 2.2.3).
// D is the half-separation distance (gap = 2D); a^2 = V_b / (2 pi R) sets the volume correction.
#include <cmath>

#include "core/constants.hpp"

namespace wp::collision {

// Volume correction of Pitois et al.: X_v(D) = 1 - D / sqrt(D^2 + a^2)  (2-2, 2-3)
inline double volume_correction(double D, double a) { return 1.0 - D / std::sqrt(D * D + a * a); }

// f(D) = D sqrt(D^2+a^2) / (D + sqrt(D^2+a^2))^2, with d ln f / dD = X_v^2 / D  (2-10..2-12, App. D)
inline double lubrication_f(double D, double a) {
  const double s = std::sqrt(D * D + a * a);
  return D * s / ((D + s) * (D + s));
}

// G(D) = D - sqrt(D^2 + a^2), the antiderivative of X_v (2-18..2-21)
inline double capillary_potential(double D, double a) { return D - std::sqrt(D * D + a * a); }

// a^2 = V_b / (2 pi R)  (2-2)
inline double bridge_constant(double bridge_volume, double R) {
  return std::sqrt(bridge_volume / (2.0 * core::pi * R));
}

// Viscous force along the line of centres, F_vis = -(3/2) pi mu R^2 X_v^2 (dD/dt) / D  (2-2);
// positive separates the particles. dD_dt is the rate of change of the half-separation.
inline double viscous_force(double D, double dD_dt, double R, double mu, double a) {
  const double x = volume_correction(D, a);
  return -1.5 * core::pi * mu * R * R * x * x * dD_dt / D;
}

// Capillary force magnitude, attractive: F_cap = 2 pi R sigma cos(theta) X_v  (2-3)
inline double capillary_force(double D, double R, double sigma, double theta, double a) {
  return 2.0 * core::pi * R * sigma * std::cos(theta) * volume_correction(D, a);
}

// Volume of the cylindrical bridge approximation, V_b = 2 pi int_0^rw r H dr = (pi R/2)(H(rw)^2 - 4 D^2),
// H(r) = 2D + r^2/R  (2-4)
inline double bridge_volume_cylindrical(double wetting_radius, double D, double R) {
  const double H = 2.0 * D + wetting_radius * wetting_radius / R;
  return 0.5 * core::pi * R * (H * H - 4.0 * D * D);
}

// Lian's rupture distance (full separation), h_rup = (1 + theta/2) V_b^(1/3)  (2-16, 4-15)
inline double rupture_distance(double bridge_volume, double theta) {
  return (1.0 + 0.5 * theta) * std::cbrt(bridge_volume);
}

}  // namespace wp::collision

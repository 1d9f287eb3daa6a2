#pragma once
// The analytic coalescence model of section 2.2.5: maximum possible dissipation, the wet
// restitution e'(u0), the critical velocity, its limiting cases and the Stokes-number forms.
// Reading (EQUATIONS.md, checked by tests against the numerical solution): with k = u0/St,
// L0 = ln(f(h0)/f(ha)), L1 = ln(f(h1)/f(ha)), summing 2-14, 2-15, 2-20 and 2-23 in 2-8 gives
//   e' u0 = sqrt((e u_c - k L1)^2 - 2 W_cap,t / m),  u_c = u0 - k L0.
#include <algorithm>
#include <cmath>

#include "collision/parameters.hpp"

namespace wp::collision {

// Contact speed of the viscous-only approach, u_c = u0 - k ln(f(h0)/f(ha))  (2-11); <= 0: no contact.
inline double contact_speed(const Collision& c, double u0) noexcept { return u0 - c.k() * c.L0(); }

// Wet restitution e'(u0) of 2-8 with each stage's loss capped at the kinetic energy it has:
// e' = 0 when the approach stops before contact, the viscous rebound stops before h1, or the
// capillary work exceeds what is left. Cheap, allocation- and exception-free: the DEM calls it.
inline double wet_restitution(const Collision& c, double u0) noexcept {
  const double uc = contact_speed(c, u0);
  const double ur = c.params().restitution * uc - c.k() * c.L1();  // 2-12 at D = h1
  if (uc <= 0.0 || ur <= 0.0) return 0.0;
  const double s2 = ur * ur - c.capillary_speed2();
  return s2 <= 0.0 ? 0.0 : std::min(1.0, std::sqrt(s2) / u0);
}

// Every term of the maximum possible dissipation at approach speed u0 (per particle unless noted).
struct EnergyBudget {
  double stokes;                 // St = 2 m u0 / (3 pi mu R^2) = 8 rho R u0 / (9 mu)
  double contact_speed;          // u_c, m/s (2-11); 0 if the approach stops
  double viscous_work_approach;  // W_vis,1, J (2-14), capped at the approach's kinetic energy
  double viscous_work_rebound;   // W_vis,2, J (2-15), capped at the rebound's kinetic energy
  double viscous_work;           // W_vis,t = W_vis,1 + W_vis,2, J (2-17)
  double capillary_work;         // W_cap,t, J (2-20)
  double contact_loss;           // L_c = (1/2) m (1 - e^2) u_c^2, J (2-23)
  double max_dissipation;        // L_t,max = 2 (W_vis,t + W_cap,t + L_c), pair, J (2-9)
  double kinetic_energy;         // m u0^2, pair, J
  double wet_restitution;        // e' (2-8)
};
EnergyBudget energy_budget(const Collision& c, double u0);

// Analytic critical velocity: e'(u*) = 0, u* = k L0 + (k L1 + sqrt(2 W_cap,t/m)) / e.
double critical_velocity(const Collision& c);
// Viscous limiting case (2.2.6, no capillary work): u* = k (L0 + L1/e).
double critical_velocity_viscous_limit(const Collision& c);
// Capillary limiting case (2.2.7, no viscous work): u* = sqrt(2 W_cap,t / m) / e  (2-31, 2-32).
double critical_velocity_capillary_limit(const Collision& c);

// Critical Stokes numbers: Ennis' St* = (1 + 1/e) ln(h0/ha) (2-24); with the volume correction and
// h1 = h0, St* = (1 + 1/e) ln(f(h0)/f(ha)) (2-29); with h1 = 0.5 h_rup, St* = L0 + L1/e (2-30).
double critical_stokes_2_24(const Collision& c);
double critical_stokes_2_29(const Collision& c);
double critical_stokes_2_30(const Collision& c);

// Viscous Stokes number St = u0 / k.
double stokes_number(const Collision& c, double u0);
// Capillary number Ca = mu u0 / sigma  (2-33).
double capillary_number(const Collision& c, double u0);

// Rupture energy of the pair from contact to rupture, W_rup = 4 pi sigma cos(theta) R [G(0.5 h_rup) - G(0)]  (2-21)
double rupture_energy(const Collision& c);
// Dimensionless form W_rup / (sigma R^2) = 2 pi cos(theta) [h - sqrt(h^2 + 2V/pi) + sqrt(2V/pi)],
// h = (1 + theta/2) V^(1/3), V = V_b / R^3  (2-22)
double rupture_energy_dimensionless(double volume_over_r3, double theta);

}  // namespace wp::collision

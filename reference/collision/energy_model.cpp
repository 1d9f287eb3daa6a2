#include "collision/energy_model.hpp"

#include <cmath>
#include <limits>

#include "collision/bridge_forces.hpp"
#include "core/constants.hpp"

namespace wp::collision {

EnergyBudget energy_budget(const Collision& c, double u0) {
  const auto& p = c.params();
  const double m = c.mass(), k = c.k(), e = p.restitution;
  EnergyBudget b{};
  b.stokes = stokes_number(c, u0);
  b.kinetic_energy = m * u0 * u0;
  // 2-14: W_vis,1 = A L0 - A L0^2/(2 St), A = (3/2) pi mu R^2 u0 = m k u0, i.e. (m/2)(u0^2 - u_c^2)
  const double uc = std::max(0.0, contact_speed(c, u0));
  b.contact_speed = uc;
  b.viscous_work_approach = 0.5 * m * (u0 * u0 - uc * uc);
  // 2-15: W_vis,2 = A (e u_c/u0) L1 - A L1^2/(2 St), i.e. (m/2)((e u_c)^2 - (e u_c - k L1)^2)
  const double ur = std::max(0.0, e * uc - k * c.L1());
  b.viscous_work_rebound = 0.5 * m * ((e * uc) * (e * uc) - ur * ur);
  b.viscous_work = b.viscous_work_approach + b.viscous_work_rebound;
  b.capillary_work = c.capillary_work();
  b.contact_loss = 0.5 * m * (1.0 - e * e) * uc * uc;  // 2-23
  b.max_dissipation = 2.0 * (b.viscous_work + b.capillary_work + b.contact_loss);  // 2-9
  b.wet_restitution = wet_restitution(c, u0);
  return b;
}

double critical_velocity(const Collision& c) {
  const double e = c.params().restitution;
  return c.k() * c.L0() + (c.k() * c.L1() + std::sqrt(std::max(0.0, c.capillary_speed2()))) / e;
}

double critical_velocity_viscous_limit(const Collision& c) {
  return c.k() * (c.L0() + c.L1() / c.params().restitution);
}

double critical_velocity_capillary_limit(const Collision& c) {
  return std::sqrt(std::max(0.0, c.capillary_speed2())) / c.params().restitution;
}

double critical_stokes_2_24(const Collision& c) {
  const auto& p = c.params();
  return (1.0 + 1.0 / p.restitution) * std::log(p.film / p.roughness);
}

double critical_stokes_2_29(const Collision& c) { return (1.0 + 1.0 / c.params().restitution) * c.L0(); }

double critical_stokes_2_30(const Collision& c) {
  const auto& p = c.params();
  const double h1 = 0.5 * c.rupture_distance();
  const double L1 = std::log(lubrication_f(h1, c.a()) / lubrication_f(p.roughness, c.a()));
  return c.L0() + L1 / p.restitution;
}

double stokes_number(const Collision& c, double u0) {
  return c.k() > 0.0 ? u0 / c.k() : std::numeric_limits<double>::infinity();
}

double capillary_number(const Collision& c, double u0) {
  return c.params().viscosity * u0 / c.params().surface_tension;
}

double rupture_energy(const Collision& c) {
  const auto& p = c.params();
  return 4.0 * core::pi * p.surface_tension * std::cos(p.contact_angle) * p.radius *
         (capillary_potential(0.5 * c.rupture_distance(), c.a()) - capillary_potential(0.0, c.a()));
}

double rupture_energy_dimensionless(double V, double theta) {
  const double h = (1.0 + 0.5 * theta) * std::cbrt(V);
  const double s = std::sqrt(2.0 * V / core::pi);
  return 2.0 * core::pi * std::cos(theta) * (h - std::sqrt(h * h + s * s) + s);
}

}  // namespace wp::collision

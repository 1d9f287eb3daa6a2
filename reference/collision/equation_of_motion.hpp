#pragma once
// The general equation of motion m du/dt = F_vis + F_cap (2-1), integrated numerically through
// approach, contact and rebound (2.3.1), and the numerical critical velocity.
#include <array>

#include "collision/parameters.hpp"

namespace wp::collision {

// Scaled state: D/h0, (dD/dt)/u0, dissipated viscous energy / (m u0^2); time in units h0/u0.
using MotionState = std::array<double, 3>;

// Right-hand side of 2-1 in scaled variables (Odeint system): dD/dt = v,
// m dv/dt = -(3/2) pi mu R^2 X_v^2 v/D - 2 pi R sigma cos(theta) X_v, and the viscous power.
class EquationOfMotion {
public:
  EquationOfMotion(const Collision& c, double u0);
  void operator()(const MotionState& y, MotionState& dydt, double /*t*/) const;

private:
  double a_, visc_, cap_;  // a/h0, k/u0, h0 (2 pi R sigma cos(theta)/m) / u0^2
};

struct NumericalOptions {
  double rel_tol = 1e-10;      // Dormand-Prince local error control, relative
  double abs_tol = 1e-12;      // and absolute, in scaled variables
  double event_tol = 1e-10;    // contact, stop and rupture located to this relative error in D
  long max_steps = 2'000'000;  // per stage: a safety net, never reached by a decided collision
};

enum class Outcome { rebound, stopped_in_rebound, coalescence_decided_in_approach };

struct NumericalCollision {
  Outcome outcome;
  double wet_restitution;   // u(h1)/u0, 0 unless outcome == rebound
  double contact_speed;     // u_c, m/s (0 if the approach was decided before contact)
  double stop_distance;     // D where the rebound stopped (stopped_in_rebound), m
  double viscous_work;      // per particle, J
  double capillary_work;    // net work against the capillary force per particle, J
  double contact_loss;      // (1/2) m (1 - e^2) u_c^2, J
  double kinetic_energy_lost;  // (1/2) m (u0^2 - u_f^2), J: equals the sum of the three above
  long steps;               // accepted integration steps, all stages
};

// Integrates one collision at approach speed u0 (> 0). The approach ends at contact (D = ha) or
// as soon as coalescence is certain (an upper bound on the rebound energy cannot reach h1),
// which bounds the slow creep below the contact threshold.
NumericalCollision integrate_collision(const Collision& c, double u0, const NumericalOptions& opt = {});

// The u0 whose rebound stops exactly at h1, by bracketed root finding (GSL Brent) on the
// continuous function "e' if it escapes, else -(h1 - D_stop)/(h1 - ha)". Returns 0 when every
// approach speed rebounds (no coalescence at all).
struct CriticalVelocityResult {
  double velocity;  // m/s
  int iterations;
  long steps;       // integration steps over all iterations
};
CriticalVelocityResult critical_velocity_numerical(const Collision& c, const NumericalOptions& opt = {},
                                                   double rel_tol = 1e-10);

}  // namespace wp::collision

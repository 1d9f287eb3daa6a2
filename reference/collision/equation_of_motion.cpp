#include "collision/equation_of_motion.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <functional>
#include <memory>
#include <tuple>

#include "collision/bridge_forces.hpp"
#include "collision/energy_model.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"

namespace odeint = boost::numeric::odeint;

namespace wp::collision {

EquationOfMotion::EquationOfMotion(const Collision& c, double u0) {
  const auto& p = c.params();
  a_ = c.a() / p.film;
  visc_ = c.k() / u0;
  cap_ = p.film * 2.0 * core::pi * p.radius * p.surface_tension * std::cos(p.contact_angle) / (c.mass() * u0 * u0);
}

void EquationOfMotion::operator()(const MotionState& y, MotionState& dydt, double) const {
  const double x = volume_correction(y[0], a_);
  const double drag = visc_ * x * x / y[0];  // 2-2 over m, scaled
  dydt[0] = y[1];
  dydt[1] = -drag * y[1] - cap_ * x;        // 2-1 with 2-2 and 2-3
  dydt[2] = drag * y[1] * y[1];             // viscous power, scaled
}

namespace {

using DenseStepper = odeint::dense_output_runge_kutta<odeint::controlled_runge_kutta<odeint::runge_kutta_dopri5<MotionState>>>;

struct StageEnd {
  MotionState y;
  double t;
  int event;  // index of the event that fired, -1 if none
  long steps;
};

// Integrates until one of the events g_i(y) changes sign from positive and returns the earliest
// crossing, located on the dense output by bisection until D is pinned to event_tol (relative).
// An event can fire and un-fire within one step (the rebound passing h1 and falling back), so
// after locating one event the others are checked at its time and the earliest one wins.
template <class Events>
StageEnd integrate_until(const EquationOfMotion& rhs, MotionState y0, double dt0, const NumericalOptions& opt,
                         const Events& events) {
  DenseStepper stepper = odeint::make_dense_output(opt.abs_tol, opt.rel_tol, odeint::runge_kutta_dopri5<MotionState>());
  stepper.initialize(y0, 0.0, dt0);
  auto locate = [&](int i, double lo, MotionState ylo, double hi, MotionState yhi) {
    MotionState ym = yhi;
    while (std::abs(yhi[0] - ylo[0]) > opt.event_tol * std::abs(yhi[0]) && hi - lo > 4e-16 * hi) {
      const double mid = 0.5 * (lo + hi);
      stepper.calc_state(mid, ym);
      if (events(i, ym) > 0.0) {
        lo = mid, ylo = ym;
      } else {
        hi = mid, yhi = ym;
      }
    }
    return std::pair{hi, yhi};
  };
  for (long step = 1; step <= opt.max_steps; ++step) {
    stepper.do_step(std::cref(rhs));
    for (int i = 0; i < static_cast<int>(Events::size()); ++i) {
      if (events(i, stepper.current_state()) > 0.0) continue;
      const double t0 = stepper.previous_time();
      const MotionState y_prev = stepper.previous_state();
      auto [t, y] = locate(i, t0, y_prev, stepper.current_time(), stepper.current_state());
      for (int j = 0; j < static_cast<int>(Events::size()); ++j) {
        if (j == i || events(j, y) > 0.0) continue;
        std::tie(t, y) = locate(j, t0, y_prev, t, y);
        i = j;
      }
      return {y, t, i, step};
    }
  }
  throw core::SolverError("collision integration: no event within max_steps = " + std::to_string(opt.max_steps));
}

// Event functions of a stage, each positive until it fires.
template <std::size_t N, class F>
struct EventSet {
  F f;
  static constexpr std::size_t size() { return N; }
  double operator()(int i, const MotionState& y) const { return f(i, y); }
};
template <std::size_t N, class F>
EventSet<N, F> events(F f) {
  return {f};
}

}  // namespace

NumericalCollision integrate_collision(const Collision& c, double u0, const NumericalOptions& opt) {
  core::require_positive("velocity", u0);
  const auto& p = c.params();
  const double e = p.restitution, h0 = p.film, ha = p.roughness / h0, h1 = c.h1() / h0;
  const double m = c.mass();
  const double cap_work_scale = 2.0 * core::pi * p.radius * p.surface_tension * std::cos(p.contact_angle);
  auto G = [&](double D) { return capillary_potential(D * h0, c.a()); };  // D scaled
  const double cap_ha_h1 = cap_work_scale * (G(h1) - G(ha)) / (0.5 * m * u0 * u0);  // scaled by (1/2) m u0^2
  const double kL1 = c.k() * c.L1() / u0;
  const EquationOfMotion rhs(c, u0);
  const double dt0 = 1e-3 * (1.0 - ha);

  // Approach: contact at D = ha, or stop as soon as even a lossless approach from here and a
  // purely viscous (or purely capillary) rebound could not carry the particle to h1.
  auto approach_events = events<2>([&](int i, const MotionState& y) {
    if (i == 0) return y[0] - ha;
    const double vmax2 = y[1] * y[1] + cap_work_scale * (G(y[0]) - G(ha)) / (0.5 * m * u0 * u0);
    const double vr = e * std::sqrt(std::max(0.0, vmax2));
    return std::min(vr - kL1, vr * vr - cap_ha_h1);  // <= 0: escape impossible
  });
  const StageEnd a = integrate_until(rhs, {1.0, -1.0, 0.0}, dt0, opt, approach_events);
  NumericalCollision r{};
  r.steps = a.steps;
  const double scale_e = m * u0 * u0;  // scaled energy unit
  if (a.event == 1) {
    r.outcome = Outcome::coalescence_decided_in_approach;
    r.viscous_work = a.y[2] * scale_e;
    r.capillary_work = cap_work_scale * (G(a.y[0]) - G(1.0));
    r.kinetic_energy_lost = 0.5 * m * u0 * u0 * (1.0 - a.y[1] * a.y[1]);
    return r;
  }
  const double uc = -a.y[1];
  r.contact_speed = uc * u0;
  r.contact_loss = 0.5 * m * (1.0 - e * e) * r.contact_speed * r.contact_speed;  // 2-23
  // Rebound: from ha at e u_c until D = h1 (rupture, escape) or the speed reaches zero.
  auto rebound_events = events<2>([&](int i, const MotionState& y) { return i == 0 ? h1 - y[0] : y[1]; });
  const StageEnd b = integrate_until(rhs, {ha, e * uc, a.y[2]}, dt0, opt, rebound_events);
  r.steps += b.steps;
  r.viscous_work = b.y[2] * scale_e;
  r.capillary_work = cap_work_scale * (G(b.y[0]) - G(1.0));
  if (b.event == 0) {
    r.outcome = Outcome::rebound;
    r.wet_restitution = b.y[1];
    r.kinetic_energy_lost = 0.5 * m * u0 * u0 * (1.0 - b.y[1] * b.y[1]);
  } else {
    r.outcome = Outcome::stopped_in_rebound;
    r.stop_distance = b.y[0] * h0;
    r.kinetic_energy_lost = 0.5 * m * u0 * u0;
  }
  return r;
}

CriticalVelocityResult critical_velocity_numerical(const Collision& c, const NumericalOptions& opt, double rel_tol) {
  const double ha = c.params().roughness, h1 = c.h1();
  long steps = 0;
  std::function<double(double)> phi = [&](double u0) {
    const NumericalCollision r = integrate_collision(c, u0, opt);
    steps += r.steps;
    if (r.outcome == Outcome::rebound) return r.wet_restitution;
    if (r.outcome == Outcome::stopped_in_rebound) return -(h1 - r.stop_distance) / (h1 - ha);
    return -1.0;
  };
  // Bracket around the analytic value, widening by factors of 2. If even a vanishing approach
  // speed rebounds (the capillary work gained on approach exceeds what the rebound to h1 needs,
  // possible when h1 < h0), there is no coalescence and the critical velocity is 0.
  double lo = critical_velocity(c), hi = lo;
  if (!(lo > 0.0) || !std::isfinite(lo)) throw core::SolverError("critical velocity: analytic estimate is not positive");
  for (int i = 0; phi(lo) >= 0.0; ++i, lo *= 0.5)
    if (i == 60) return {0.0, 0, steps};
  for (int i = 0; phi(hi) <= 0.0; ++i, hi *= 2.0)
    if (i == 60) throw core::SolverError("critical velocity: no rebound found up to 2^60 x the analytic estimate");
  static const bool gsl_handler_off = (gsl_set_error_handler_off(), true);  // errors come back as status codes
  (void)gsl_handler_off;
  gsl_function F{[](double x, void* ctx) { return (*static_cast<std::function<double(double)>*>(ctx))(x); }, &phi};
  std::unique_ptr<gsl_root_fsolver, void (*)(gsl_root_fsolver*)> s(gsl_root_fsolver_alloc(gsl_root_fsolver_brent),
                                                                   gsl_root_fsolver_free);
  int status = gsl_root_fsolver_set(s.get(), &F, lo, hi);
  int it = 0;
  if (status == GSL_SUCCESS) status = GSL_CONTINUE;
  while (status == GSL_CONTINUE && ++it < 200) {
    if ((status = gsl_root_fsolver_iterate(s.get())) != GSL_SUCCESS) break;
    status = gsl_root_test_interval(gsl_root_fsolver_x_lower(s.get()), gsl_root_fsolver_x_upper(s.get()), 0.0, rel_tol);
  }
  if (status != GSL_SUCCESS) throw core::SolverError("critical velocity: root finding did not converge");
  return {gsl_root_fsolver_root(s.get()), it, steps};
}

}  // namespace wp::collision

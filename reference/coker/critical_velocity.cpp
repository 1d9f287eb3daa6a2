#include "coker/critical_velocity.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>

#include "collision/energy_model.hpp"
#include "collision/parameters.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"

namespace wp::coker {

double critical_velocity_3_3(double critical_stokes, double viscosity, double density, double radius) {
  return 9.0 * viscosity * critical_stokes / (8.0 * density * radius);  // 3-3
}

namespace {

void validate(const CokerParams& p) {
  core::require_positive("radius", p.radius);
  core::require_positive("density", p.density);
  core::require_range("restitution", p.restitution, 0.0, 1.0, true, false);
  core::require_range("film", p.film, 0.0, p.radius, true, true);
  core::require_positive("initial_roughness", p.initial_roughness);
  if (p.roughness) core::require_range("roughness", *p.roughness, 0.0, p.radius, true, true);
  core::require_positive("viscosity.initial", p.viscosity.initial);
  core::require_non_negative("viscosity.slope", p.viscosity.slope);
}

using Fn = std::function<double(double)>;
double call(double x, void* fn) { return (*static_cast<Fn*>(fn))(x); }

// GSL Brent root of fn on [lo, hi] (fn(lo) > 0 >= fn(hi)) to an absolute width of `tol`.
double brent_root(Fn fn, double lo, double hi, double tol) {
  gsl_function F{&call, &fn};
  std::unique_ptr<gsl_root_fsolver, void (*)(gsl_root_fsolver*)> s(gsl_root_fsolver_alloc(gsl_root_fsolver_brent),
                                                                   gsl_root_fsolver_free);
  if (gsl_root_fsolver_set(s.get(), &F, lo, hi) != GSL_SUCCESS) throw core::SolverError("coker: root bracket rejected");
  for (int it = 0; it < 200; ++it) {
    gsl_root_fsolver_iterate(s.get());
    if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s.get()), gsl_root_fsolver_x_upper(s.get()), tol, 0.0) ==
        GSL_SUCCESS)
      break;
  }
  return gsl_root_fsolver_root(s.get());
}

// GSL Brent minimizer of fn on [lo, hi] from guess m with fn(m) < fn(lo), fn(hi), to a relative width rel_tol
// (below sqrt(machine epsilon) the flat minimum cannot be resolved: the iteration would stall).
double brent_min(Fn fn, double m, double lo, double hi, double rel_tol) {
  gsl_function F{&call, &fn};
  std::unique_ptr<gsl_min_fminimizer, void (*)(gsl_min_fminimizer*)> s(
      gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent), gsl_min_fminimizer_free);
  if (gsl_min_fminimizer_set(s.get(), &F, m, lo, hi) != GSL_SUCCESS)
    throw core::SolverError("coker: peak bracket rejected");
  for (int it = 0; it < 200; ++it) {
    gsl_min_fminimizer_iterate(s.get());
    if (gsl_min_test_interval(gsl_min_fminimizer_x_lower(s.get()), gsl_min_fminimizer_x_upper(s.get()), 0.0, rel_tol) ==
        GSL_SUCCESS)
      break;
  }
  return gsl_min_fminimizer_x_minimum(s.get());
}

constexpr double time_tol = 1e-12;     // root: absolute, in normalized time
constexpr double peak_rel_tol = 1e-7;  // peak time, relative: u* is flat there, its error is ~ (1e-7)^2
}  // namespace

CokerModel::CokerModel(const CokerParams& p) : p_(p), thick_(p.thickness) {
  validate(p_);
  ha_ = p_.roughness ? *p_.roughness : final_roughness(thick_, p_.film, p_.initial_roughness);
}

CriticalPoint CokerModel::at(double t) const {
  core::require_non_negative("normalized time", t);
  CriticalPoint cp;
  cp.time = t;
  if (t > 1.0) {
    cp.state = FilmState::dried_out;
    return cp;
  }
  const Film film = thick_.thickness(p_.film, t);
  cp.film = film.thickness;
  cp.viscosity = p_.viscosity.at(t);
  cp.state = film.state;
  if (film.state != FilmState::wet) return cp;
  if (!(film.thickness > ha_)) {
    cp.state = FilmState::thinner_than_roughness;
    return cp;
  }
  // 3-1 is 2-29 with a = h: V_b = 2 pi R h^2 (3-8, film_cap) and h1 = h (FinalSeparation::film).
  collision::CollisionParams c;
  c.radius = p_.radius;
  c.density = p_.density;
  c.viscosity = cp.viscosity;
  c.surface_tension = 0.0;  // 3.3.2: capillary effects neglected against the bitumen's viscous ones
  c.roughness = ha_;
  c.film = film.thickness;
  c.restitution = p_.restitution;
  c.final_separation = collision::FinalSeparation::film;
  c.volume_rule = collision::BridgeVolumeRule::film_cap;
  const collision::Collision col(c);
  cp.bridge_volume = col.bridge_volume();
  cp.critical_stokes = collision::critical_stokes_2_29(col);
  cp.critical_velocity = critical_velocity_3_3(cp.critical_stokes, cp.viscosity, p_.density, p_.radius);
  return cp;
}

std::vector<CriticalPoint> CokerModel::grid_curve(double step) const {
  core::require_range("time step", step, 0.0, 1.0, true, false);
  const double per_unit = 1.0 / step;  // t_i = i / per_unit: exactly 0.07 for i = 7, step 0.01 (7 * 0.01 is not)
  const auto n = static_cast<long>(std::floor(per_unit + 1e-9));
  std::vector<CriticalPoint> curve;
  curve.reserve(static_cast<std::size_t>(n) + 1);
  for (long i = 0; i <= n; ++i) curve.push_back(at(std::min(1.0, static_cast<double>(i) / per_unit)));
  return curve;
}

CurveSummary CokerModel::summarize(const std::vector<CriticalPoint>& curve) {
  CurveSummary s;
  for (const auto& cp : curve) {
    if (!cp.sticky()) continue;
    s.sticky = true;
    s.last_sticky_time = cp.time;
    if (cp.critical_velocity > s.peak_velocity) {
      s.peak_velocity = cp.critical_velocity;
      s.peak_time = cp.time;
      s.at_peak = cp;
    }
  }
  return s;
}

double CokerModel::sticky_end_time() const {
  const auto excess = [this](double t) { return thick_.thickness(p_.film, t).thickness - ha_; };
  if (!(excess(0.0) > 0.0)) return 0.0;
  if (excess(1.0) > 0.0) return 1.0;  // the film outlasts the dry-out
  // First sign change on a 0.01 grid, then Brent inside that cell.
  double lo = 0.0;
  for (int i = 1; i <= 100; ++i) {
    const double hi = i / 100.0;
    if (!(excess(hi) > 0.0)) return brent_root(excess, lo, hi, time_tol);
    lo = hi;
  }
  return 1.0;
}

CurveSummary CokerModel::exact_summary() const {
  CurveSummary s;
  const double end = sticky_end_time();
  if (end == 0.0) return s;
  s.sticky = true;
  s.last_sticky_time = end;
  const auto u = [this](double t) { return at(t).critical_velocity; };
  constexpr int n = 64;
  int best = 0;
  double best_u = -1.0;
  for (int i = 0; i <= n; ++i) {
    const double ui = u(end * i / n);
    if (ui > best_u) best_u = ui, best = i;
  }
  double t_peak = end * best / n;
  if (best > 0 && best < n)
    t_peak =
        brent_min([&u](double t) { return -u(t); }, t_peak, end * (best - 1) / n, end * (best + 1) / n, peak_rel_tol);
  s.peak_time = t_peak;
  s.at_peak = at(t_peak);
  s.peak_velocity = s.at_peak.critical_velocity;
  return s;
}

}  // namespace wp::coker

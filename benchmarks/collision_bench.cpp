// Chapter 2 speed against error: analytic vs numerical restitution and critical velocity
// (Table 2-1, mu = 0.1 Pa s, u0 = 2 u*). Errors are against the tightest numerical reference.
#include <benchmark/benchmark.h>

#include <cmath>

#include "collision/energy_model.hpp"
#include "collision/equation_of_motion.hpp"

namespace {
using namespace wp::collision;

const Collision& model() {
  static const Collision c(thesis::table_2_1(0.1));
  return c;
}
double u0() { return 2.0 * critical_velocity(model()); }

NumericalOptions tight() {
  NumericalOptions o;
  o.rel_tol = 1e-13;
  o.abs_tol = 1e-15;
  o.event_tol = 1e-13;
  return o;
}
double reference_restitution() {
  static const double e = integrate_collision(model(), u0(), tight()).wet_restitution;
  return e;
}
double reference_critical_velocity() {
  static const double u = critical_velocity_numerical(model(), tight(), 1e-13).velocity;
  return u;
}
double rel(double a, double b) { return std::abs(a / b - 1.0); }

void BM_WetRestitutionAnalytic(benchmark::State& state) {
  const Collision& c = model();
  double u = u0(), e = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(&u);  // the pointer overload: the value itself must not be clobbered
    e = wet_restitution(c, u);
    benchmark::DoNotOptimize(&e);
  }
  state.SetLabel("Ch2 e'(u0), analytic 2-8 (model error vs the numerical solution)");
  state.counters["rel_error"] = rel(e, reference_restitution());
}
BENCHMARK(BM_WetRestitutionAnalytic);

void BM_CollisionNumerical(benchmark::State& state) {
  NumericalOptions o;
  o.rel_tol = std::pow(10.0, -static_cast<double>(state.range(0)));
  o.abs_tol = 1e-2 * o.rel_tol;
  o.event_tol = o.rel_tol;
  double e = 0.0;
  for (auto _ : state) {
    e = integrate_collision(model(), u0(), o).wet_restitution;
    benchmark::DoNotOptimize(&e);
  }
  state.SetLabel("Ch2 e'(u0), ODE 2-1 (Dormand-Prince) at rel_tol 1e-" + std::to_string(state.range(0)));
  state.counters["rel_error"] = rel(e, reference_restitution());
}
BENCHMARK(BM_CollisionNumerical)->Arg(4)->Arg(6)->Arg(8)->Arg(10)->Unit(benchmark::kMicrosecond);

void BM_CriticalVelocityAnalytic(benchmark::State& state) {
  double u = 0.0;
  for (auto _ : state) {
    const Collision c(thesis::table_2_1(0.1));  // includes building the model from its parameters
    u = critical_velocity(c);
    benchmark::DoNotOptimize(&u);
  }
  state.SetLabel("Ch2 critical velocity, analytic (model error vs numerical)");
  state.counters["rel_error"] = rel(u, reference_critical_velocity());
}
BENCHMARK(BM_CriticalVelocityAnalytic);

void BM_CriticalVelocityNumerical(benchmark::State& state) {
  double u = 0.0;
  for (auto _ : state) {
    u = critical_velocity_numerical(model(), {}, 1e-8).velocity;
    benchmark::DoNotOptimize(&u);
  }
  state.SetLabel("Ch2 critical velocity, ODE + Brent to 1e-8 (ODE rel_tol 1e-10)");
  state.counters["rel_error"] = rel(u, reference_critical_velocity());
}
BENCHMARK(BM_CriticalVelocityNumerical)->Unit(benchmark::kMillisecond);

}  // namespace

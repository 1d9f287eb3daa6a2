// Chapter 3 speed against error: one whole critical-velocity curve (503 C, 30 um, printed roughness)
// on the thesis's 0.01 grid and exactly (Brent peak, Brent end), and the Ceres fits.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "coker/critical_velocity.hpp"
#include "coker/temperature_model.hpp"
#include "coker/thickness_fit.hpp"

namespace {
using namespace wp::coker;

const CokerModel& model() {
  static const CokerModel m = [] {
    CokerParams p = thesis::table_3_2(503.0, 30e-6);
    p.roughness = 8.3e-6;
    return CokerModel(p);
  }();
  return m;
}

// Reference peak: the largest u* of a 2e-7-step scan around the exact peak (outside the timed loops).
double reference_peak() {
  static const double u = [] {
    const double t0 = model().exact_summary().peak_time;
    double best = 0.0;
    for (int i = -5000; i <= 5000; ++i) best = std::max(best, model().at(t0 + 2e-7 * i).critical_velocity);
    return best;
  }();
  return u;
}
// Reference end: the closed form ((h0^p - h_a^p) / c)^(1/q) of 3-5.
double reference_end() { return std::pow((std::pow(30.0, 0.1534) - std::pow(8.3, 0.1534)) / 0.4708, 1.0 / 0.3); }

void BM_CokerCurveGrid(benchmark::State& state) {
  CurveSummary s;
  for (auto _ : state) {
    s = model().grid_summary(0.01);
    benchmark::DoNotOptimize(&s);
  }
  state.SetLabel("Ch3 u*(t) curve, thesis grid step 0.01 (101 points): peak error (vs a 2e-7-step scan)");
  state.counters["rel_error"] = std::abs(s.peak_velocity / reference_peak() - 1.0);
}
BENCHMARK(BM_CokerCurveGrid);

void BM_CokerCurveExact(benchmark::State& state) {
  CurveSummary s;
  for (auto _ : state) {
    s = model().exact_summary();
    benchmark::DoNotOptimize(&s);
  }
  state.SetLabel("Ch3 u*(t) curve, exact: 64-interval scan + Brent peak + Brent end: peak error (vs a 2e-7-step scan)");
  state.counters["rel_error"] = std::abs(s.peak_velocity / reference_peak() - 1.0);
  state.counters["end_rel_error"] = std::abs(s.last_sticky_time / reference_end() - 1.0);
}
BENCHMARK(BM_CokerCurveExact);

void BM_CokerPoint(benchmark::State& state) {
  CriticalPoint cp;
  double t = 0.07;
  for (auto _ : state) {
    benchmark::DoNotOptimize(&t);
    cp = model().at(t);
    benchmark::DoNotOptimize(&cp);
  }
  state.SetLabel("Ch3 one point u*(t): 3-4, 3-5, 3-8, 3-1 (via Ch2 Collision), 3-3");
}
BENCHMARK(BM_CokerPoint);

void BM_CokerThicknessFit(benchmark::State& state) {
  const ThicknessConstraints c = thesis::thickness_constraints();
  ThicknessFit f;
  for (auto _ : state) {
    f = fit_thickness(c);
    benchmark::DoNotOptimize(&f);
  }
  state.SetLabel("Ch3 Ceres fit of 3-5 to the 9 stated constraints, with covariance");
}
BENCHMARK(BM_CokerThicknessFit);

void BM_CokerArrheniusFit(benchmark::State& state) {
  const ArrheniusData d = thesis::arrhenius_data();
  ArrheniusFit f;
  for (auto _ : state) {
    f = fit_viscosity_rate(d);
    benchmark::DoNotOptimize(&f);
  }
  state.SetLabel("Ch3 Ceres Arrhenius fit (3 points) with covariance");
}
BENCHMARK(BM_CokerArrheniusFit);

}  // namespace

// One quasi-static rupture distance by each model (thesis Chapter 4, Table 4-1 bridge:
// V = 0.1, theta = 30 deg; and an unequal-angle case 30/50 deg). rel_error is against the exact
// Young-Laplace model at ODE tolerance 1e-12 (S* moves by < 1e-8 from 1e-10 to 1e-12).
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/constants.hpp"
#include "rupture/correlations.hpp"
#include "rupture/parabolic_bridge.hpp"
#include "rupture/young_laplace_bridge.hpp"

namespace {
using namespace wp::rupture;

BridgeParams bench_case(int k) {
  BridgeParams p = thesis::table_4_1();
  if (k == 1) p.contact_angle_j = wp::core::deg_to_rad(50.0);
  return p;
}
const char* case_name(int k) { return k == 0 ? "V 0.1, theta 30/30" : "V 0.1, theta 30/50"; }

double reference(int k) {
  YoungLaplaceOptions o;
  o.ode_tolerance = 1e-12;
  return YoungLaplaceBridge(bench_case(k)).rupture(o).rupture_distance;
}

void BM_RuptureYoungLaplace(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  YoungLaplaceOptions o;
  o.ode_tolerance = std::pow(10.0, -static_cast<double>(state.range(1)));
  const YoungLaplaceBridge m(bench_case(k));
  double s = 0.0;
  for (auto _ : state) {
    auto r = m.rupture(o);
    benchmark::DoNotOptimize(r);  // the result object: DoNotOptimize(double&) is unreliable with GCC in 1.7.1
    s = r.rupture_distance;
  }
  state.counters["rel_error"] = std::abs(s / reference(k) - 1.0);
  state.SetLabel(std::string("exact Young-Laplace S*, ode tol 1e-") + std::to_string(state.range(1)) + ", " + case_name(k));
}
BENCHMARK(BM_RuptureYoungLaplace)->Args({0, 6})->Args({0, 9})->Args({1, 6})->Args({1, 9})->Unit(benchmark::kMillisecond);

void BM_RuptureParabolic(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  const ParabolicBridge m(bench_case(k));
  double s = 0.0;
  for (auto _ : state) {
    auto r = m.solve();
    benchmark::DoNotOptimize(r);
    s = r.rupture_distance;
  }
  state.counters["rel_error"] = std::abs(s / reference(k) - 1.0);
  state.SetLabel(std::string("parabolic model S* (4-3..4-14), ") + case_name(k));
}
BENCHMARK(BM_RuptureParabolic)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_RuptureWillett(benchmark::State& state) {
  BridgeParams p = bench_case(0);
  double s = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p);
    s = correlation_rupture_distance(Correlation::willett, p);
    benchmark::ClobberMemory();
  }
  state.counters["rel_error"] = std::abs(s / reference(0) - 1.0);
  state.SetLabel("Willett et al. (2000) correlation S*, V 0.1, theta 30/30");
}
BENCHMARK(BM_RuptureWillett);
}  // namespace

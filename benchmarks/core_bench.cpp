// Speed of the shared validation helpers (a floor for every model's parameter checks).
#include <benchmark/benchmark.h>

#include "core/validate.hpp"

static void BM_RequireRange(benchmark::State& state) {
  double v = 0.5;
  for (auto _ : state) {
    wp::core::require_range("restitution", v, 0.0, 1.0, true, false);
    benchmark::DoNotOptimize(v);
  }
  state.SetLabel("one parameter range check");
}
BENCHMARK(BM_RequireRange);

// Chapter 5 coupled bed speed: the gas step (SIMPLE on 15 x 45), the coupled fluid step (one gas
// solve + the DEM sub-steps with voidage and drag at each), and a whole short run, as
// particle-steps per second; and the coupled step at 2400 / 4800 / 9600 particles in beds 0.15 /
// 0.30 / 0.60 m wide (15 / 30 / 60 cells across, the same density): a flat cost per
// particle-step means O(N). Start: the jittered 24-column lattice (positions.hpp), C3 inviscid,
// jet 42 m/s on the middle 1 cm. Machine: see the report header.
#include <benchmark/benchmark.h>

#include "bed/bed_case.hpp"
#include "bed/bed_run.hpp"

namespace {
using namespace wp::bed;

BedRun make_run(int widths, double time) {
  Lattice l;
  l.columns = 24 * widths;
  const Positions start = lattice_positions(l);
  BedInputs in = thesis::table_5_2();
  in.time = time;
  in.average_from = 0.0;
  BedCase c = make_bed_case(in, start);
  c.dem.box.width = 0.15 * widths;
  c.gas.grid.width = 0.15 * widths;
  c.gas.grid.nx = 15 * widths;
  c.gas.jet_x0 = 0.075 * widths - 0.005;  // the 1 cm jet in the middle
  c.gas.jet_x1 = 0.075 * widths + 0.005;
  return BedRun(c.dem, std::move(c.particles), c.gas, c.run);
}

void BM_BedGasStep(benchmark::State& state) {
  BedRun run = make_run(1, 1.0);
  for (int k = 0; k < 20; ++k) run.advance();  // a bed with the jet in it
  // The voidage of two consecutive fluid steps, alternated: each step sees a moving bed.
  const std::vector<double> eps_a = run.coupling().voidage();
  run.advance();
  const std::vector<double> eps_b = run.coupling().voidage();
  Gas gas(run.gas().params());
  GasSources src{std::vector<double>(eps_a.size(), 0.0), std::vector<double>(eps_a.size(), 0.0),
                 std::vector<double>(eps_a.size(), 0.0)};
  for (int k = 0; k < 20; ++k) gas.step(k % 2 ? eps_b : eps_a, src);
  long iterations = 0, n = 0;
  for (auto _ : state) iterations += gas.step(n++ % 2 ? eps_b : eps_a, src).iterations;
  state.SetLabel("one SIMPLE fluid step, 15 x 45 cells, bed voidage alternating between two steps");
  state.counters["simple_iterations"] = static_cast<double>(iterations) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_BedGasStep)->Unit(benchmark::kMicrosecond);

void BM_BedCoupledStep(benchmark::State& state) {
  const int widths = static_cast<int>(state.range(0));
  BedRun run = make_run(widths, 100.0);
  for (int k = 0; k < 5; ++k) run.advance();
  const double ps0 = run.result().particle_steps;
  for (auto _ : state) run.advance();
  const double ps = run.result().particle_steps - ps0;
  state.SetLabel(std::to_string(2400 * widths) + " particles: gas solve + DEM sub-steps with drag");
  state.counters["particle_steps_per_s"] = benchmark::Counter(ps, benchmark::Counter::kIsRate);
  state.counters["s_per_particle_step"] =
      benchmark::Counter(ps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BedCoupledStep)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond)->MinTime(0.2);

void BM_BedWholeRun(benchmark::State& state) {
  double ps = 0.0, h = 0.0;
  for (auto _ : state) {
    BedRun run = make_run(1, 0.02);
    run.run_to_end();
    ps += run.result().particle_steps;
    h = run.result().mean_bed_height;
  }
  state.SetLabel("whole run: 500 settling steps + 0.02 s coupled, 2400 particles");
  state.counters["particle_steps_per_s"] = benchmark::Counter(ps, benchmark::Counter::kIsRate);
  state.counters["checksum_mean_height_m"] = h;
}
BENCHMARK(BM_BedWholeRun)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

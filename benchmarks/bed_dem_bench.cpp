// Chapter 5 DEM kernel speed: one DEM step of a dense bed (close-packed, in contact) at 2400,
// 4800 and 9600 particles in beds 0.15, 0.30 and 0.60 m wide (same density), as particle-steps
// per second: flat across N means O(N) cost. Contact law of the LAMMPS comparison (k_n 800 N/m,
// e 0.95 also at walls, mu 0.3, dt 2e-5 s). Skin rows: the neighbour skin changes speed, not results.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "bed/dem.hpp"
#include "bed/positions.hpp"

namespace {
using namespace wp::bed;

constexpr double dt = 2e-5;

// 2400 particles per 0.15 m of width: close-packed rows filling the width (the first N centres of the
// lattice, the top row partly filled), neighbours just touching (0.02 % overlap), squeezed by gravity.
Dem dense_bed(int widths, double skin) {
  DemParams p;
  p.contact.kn = 800.0;
  p.contact.restitution = 0.95;
  p.contact.wall_restitution = 0.95;
  p.contact.friction = 0.3;
  p.box.width = 0.15 * widths;
  p.neighbour_skin = skin;
  Lattice l;
  const std::size_t n = 2400 * static_cast<std::size_t>(widths);
  l.columns = static_cast<int>((p.box.width - 7.5e-3) / 4e-3) + 1;  // the last centre about 1 mm from the wall
  l.rows = static_cast<int>(n / static_cast<std::size_t>(l.columns)) + 1;
  l.spacing = 4e-3 * (1.0 - 2e-4);
  l.origin = 2.5e-3;
  l.jitter = 0.0;
  l.hexagonal = true;
  Positions pos = lattice_positions(l);
  pos.x.resize(n);
  pos.y.resize(pos.x.size());
  Dem d(p, make_spheres(pos.x, pos.y, 2e-3, 2700.0));
  for (int k = 0; k < 1500; ++k) d.step(dt);  // past the first compression wave (not timed)
  return d;
}

double mean_height(const Dem& d) {
  double s = 0.0;
  for (const double y : d.particles().y) s += y;
  return s / static_cast<double>(d.particles().size());
}

void BM_BedDemStep(benchmark::State& state) {
  const int widths = static_cast<int>(state.range(0));
  Dem d = dense_bed(widths, DemParams{}.neighbour_skin);
  const auto n = static_cast<double>(d.particles().size());
  for (auto _ : state) d.step(dt);
  state.SetLabel("bed DEM step, dense bed, N = " + std::to_string(static_cast<long>(n)) + ", box " +
                 std::to_string(15 * widths) + " cm wide; particle-steps/s");
  state.counters["particle_steps_per_second"] =
      benchmark::Counter(n * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["contacts_per_particle"] = 2.0 * static_cast<double>(d.contacts()) / n;
}
BENCHMARK(BM_BedDemStep)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);

// The skin sets how long the lists are and how often they are rebuilt; the result is bitwise the
// same (rel_error: mean height after 300 steps against the default skin, computed outside the timed loop).
void BM_BedDemStepSkin(benchmark::State& state) {
  const double skin = static_cast<double>(state.range(0)) / 100.0;
  Dem d = dense_bed(1, skin);
  const auto n = static_cast<double>(d.particles().size());
  for (auto _ : state) d.step(dt);
  Dem a = dense_bed(1, skin), b = dense_bed(1, DemParams{}.neighbour_skin);
  for (int k = 0; k < 300; ++k) {
    a.step(dt);
    b.step(dt);
  }
  state.SetLabel("bed DEM step, dense bed, N = 2400, neighbour skin " + std::to_string(skin).substr(0, 4) +
                 (skin == 0.2 ? " (MFIX)" : ""));
  state.counters["particle_steps_per_second"] =
      benchmark::Counter(n * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["rel_error"] = std::abs(mean_height(a) / mean_height(b) - 1.0);
}
BENCHMARK(BM_BedDemStepSkin)->Arg(10)->Arg(20)->Arg(80)->Unit(benchmark::kMicrosecond);

}  // namespace

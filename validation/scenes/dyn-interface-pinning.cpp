// Ladder rung 1, the diagnosis behind it (issue 6): the lattice potential of an under-resolved
// diffuse interface. The discrete planar interface's energy depends on where the interface sits
// between two cell centres; a curved interface's Laplace pressure is dE / dV, so that dependence
// enters the pressure multiplied by radius / h. A straight liquid thread's pressure is measured
// against this prediction on grids that put the interface at different offsets in its cell.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "framework/scene.hpp"
#include "rupture/dynamic/discrete_interface_tension.hpp"
#include "scenes/dynamic_ladder.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::ladder;
using namespace wp::rupture::dynamic;
using wp::core::pi;

constexpr double kRadius = 0.35, kGap = 0.5;  // a straight thread r < a between two mirror planes; r_out = R
constexpr double kEndTime = 0.25;             // R / v, as for the static drop (Ca = 1, We = 100)

struct ThreadPressure {
  int n = 0;
  double cahn = 1.0, a_cells = 0.0;        // eps / dr; sharp radius / dr
  double measured = 0.0, predicted = 0.0;  // p a / sigma - 1
  double window_spread = 0.0;              // |prediction with a relaxing window of 16 eps - with 8 eps|
  double wall = 0.0;
};

// p a / sigma = sigma_h + (a / h) d sigma_h / d offset: E = 2 pi a L sigma_h(a), V = pi a^2 L, p = dE / dV;
// the interface lies a / h - 1/2 cells past the centre of the cell it is in.
double predicted_error(double cahn, double a_cells, double window = 12.0) {
  const DiscreteInterfaceTension t = discrete_interface_tension(cahn, a_cells - 0.5, window);
  return t.sigma - 1.0 + a_cells * t.slope;
}

ThreadPressure run_thread(int n, double cahn) {
  FlowCase c = mirror_box(kGap, 1.0, n, n / 2, liquid_thread(kRadius, 0.0, 1.0));  // dz = dr = 1 / n
  c.flow.ca = 1.0;
  c.flow.we = 100.0;
  c.grid.cahn = cahn;
  const auto t0 = std::chrono::steady_clock::now();
  DynamicBridge b(c);
  const double v0 = b.state().sharp_volume;
  while (b.state().time < kEndTime) b.step(kEndTime);
  const FlowState s = b.state();
  ThreadPressure r;
  r.n = n;
  r.cahn = cahn;
  const double a = kRadius * std::sqrt(s.sharp_volume / v0);
  r.a_cells = a * n;
  r.measured = s.liquid_pressure * a - 1.0;
  r.predicted = predicted_error(cahn, r.a_cells);
  r.window_spread = std::abs(predicted_error(cahn, r.a_cells, 16.0) - predicted_error(cahn, r.a_cells, 8.0));
  r.wall = seconds_since(t0);
  return r;
}

double spread(const std::vector<double>& v) {
  return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
}
double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

void write_potential(SceneContext& ctx, const std::vector<double>& cahns) {
  std::vector<double> mean, amp, per_cell;
  for (double c : cahns) {
    const LatticePotential p = lattice_potential(c);
    mean.push_back(100 * (p.mean - 1.0)), amp.push_back(p.half_amplitude),
        per_cell.push_back(2 * pi * p.half_amplitude);
  }
  ctx.write_csv("lattice.csv", {{"eps / dr (-)", cahns},
                                {"mean sigma_h / sigma - 1 (%)", mean},
                                {"half-amplitude (-)", amp},
                                {"pressure error amplitude per radius cell 2 pi A (-)", per_cell}});
  std::vector<double> offset, s1, s125;
  const double m1 = lattice_potential(1.0).mean, m125 = lattice_potential(1.25).mean;
  for (int k = 0; k <= 40; ++k) {
    offset.push_back(k / 40.0);
    s1.push_back(discrete_interface_tension(1.0, k / 40.0).sigma / m1 - 1.0);
    s125.push_back(discrete_interface_tension(1.25, k / 40.0).sigma / m125 - 1.0);
  }
  ctx.write_csv("potential.csv", {{"offset (cells)", offset}, {"eps = dr", s1}, {"eps = 1.25 dr", s125}});
}

void run(SceneContext& ctx) {
  const std::vector<double> cahns{1.0, 1.25, 1.5, 2.0, 3.0};
  write_potential(ctx, cahns);
  const int step = ctx.full() ? 2 : 4;
  const std::vector<double> widths{1.0, 1.5};
  std::vector<std::vector<ThreadPressure>> runs(widths.size());
  for (std::size_t w = 0; w < widths.size(); ++w)
    for (int n = 24; n <= 56; n += step) runs[w].push_back(run_thread(n, widths[w]));
  std::vector<std::vector<double>> meas(widths.size()), pred(widths.size());
  for (std::size_t w = 0; w < widths.size(); ++w) {
    std::vector<double> ns, ac, wall;
    for (const auto& r : runs[w]) {
      ns.push_back(r.n), ac.push_back(r.a_cells), wall.push_back(r.wall);
      meas[w].push_back(100 * r.measured), pred[w].push_back(100 * r.predicted);
    }
    ctx.write_csv(fmt::format("thread-eps{}.csv", w), {{"n (cells per R)", ns},
                                                       {"a / dr (-)", ac},
                                                       {"measured p a / sigma - 1 (%)", meas[w]},
                                                       {"predicted p a / sigma - 1 (%)", pred[w]},
                                                       {"wall time (s)", wall}});
  }
  const std::string m = "measured p a / sigma - 1 (%)", p = "predicted p a / sigma - 1 (%)";
  ctx.figure({"pressure.png",
              "Straight thread a = 0.35 R: Laplace pressure error against the radius in cells",
              "a / dr",
              "p a / sigma - 1 (%)",
              false,
              false,
              {{"eps = dr, measured", "thread-eps0.csv", "a / dr (-)", m, "points"},
               {"eps = dr, lattice potential", "thread-eps0.csv", "a / dr (-)", p, "dashed"},
               {"eps = 1.5 dr, measured", "thread-eps1.csv", "a / dr (-)", m, "points"},
               {"eps = 1.5 dr, lattice potential", "thread-eps1.csv", "a / dr (-)", p, "dashed"}}});
  ctx.figure({"potential.png",
              "Discrete planar interface: energy against its position in the cell",
              "offset past a cell centre (cells)",
              "sigma_h / mean - 1",
              false,
              false,
              {{"eps = dr", "potential.csv", "offset (cells)", "eps = dr", "line"},
               {"eps = 1.25 dr", "potential.csv", "offset (cells)", "eps = 1.25 dr", "line"}}});

  ctx.thesis_states(
      "Not in the thesis (its FLUENT VOF model has no diffuse interface). Issue 6, ladder rung 1: the capillary "
      "pressure must be right. Case: a straight liquid thread a = 0.35 R between two mirror planes 0.5 R apart, "
      "r_out = R, Ca = 1, We = 100, air/water ratios, the default l_d, walls still, run to t = 0.25 R/v; Laplace's "
      "p = sigma / a with a from the current sharp volume.");
  const LatticePotential l1 = lattice_potential(1.0), l15 = lattice_potential(1.5), l2 = lattice_potential(2.0);
  ctx.we_got(fmt::format(
      "The discrete planar interface (rupture/dynamic/discrete_interface_tension: the minimum of the solver's "
      "discrete free energy at a fixed volume, relaxed within 12 eps of the interface) has sigma_h / sigma = {:.4f} "
      "/ {:.4f} / {:.4f} at eps = 1 / 1.5 / 2 dr, and its energy changes with the interface's position in its cell "
      "by +-{:.1e} / {:.1e} / {:.1e} (potential.png, lattice.csv). The Laplace pressure is dE / dV, so for a thread "
      "p a / sigma = sigma_h + (a / dr) d sigma_h / d offset: the lattice potential's slope enters multiplied by the "
      "radius in cells, up to 2 pi A a / dr = {} at a = 20 dr with eps = dr, and {} with eps = 1.5 dr. At eps = dr "
      "the pressure error does not fall under refinement; it grows.",
      l1.mean, l15.mean, l2.mean, l1.half_amplitude, l15.half_amplitude, l2.half_amplitude,
      pc(2 * pi * l1.half_amplitude * 20), pc(2 * pi * l15.half_amplitude * 20)));
  std::string rows;
  for (std::size_t k = 0; k < runs[0].size(); ++k)
    rows += fmt::format("n = {} (a = {:.2f} dr): {:+.2f} % (predicted {:+.2f} %), at 1.5 dr {:+.2f} % ({:+.2f} %); ",
                        runs[0][k].n, runs[0][k].a_cells, meas[0][k], pred[0][k], meas[1][k], pred[1][k]);
  ctx.we_got("Thread pressure error, measured (lattice-potential prediction): " + rows);
  const double resid1 = max_abs_difference(meas[0], pred[0]), resid15 = max_abs_difference(meas[1], pred[1]);
  ctx.we_got(fmt::format(
      "The prediction, which has no free parameter, follows the measured error at eps = dr (spread {:.1f} % over "
      "these grids; largest difference {:.2f} %). What it leaves out (the truncation of the axisymmetric term and "
      "the O(eps / a) corrections) is at most {:.2f} % at eps = 1.5 dr, where the potential is {:.0f} x weaker and "
      "the spread is {:.2f} %. This is the pinning behind rung 1's and rung 4's pressure errors with eps = dr, and "
      "behind the thread that did not grow at eps = dr in rung 3 (dyn-rayleigh-plateau); it is why the solver's "
      "default interface width is eps = {} dr.",
      spread(meas[0]), resid1, resid15, l1.half_amplitude / l15.half_amplitude, spread(meas[1]), GridParams{}.cahn));

  double window = 0.0;  // the prediction's own uncertainty: half its change from a window of 8 to 16 eps
  for (const auto& r : runs[0]) window = std::max(window, 50 * r.window_spread);
  const double tol =
      resid15 * widths[1] * widths[1] + window;  // the unexplained part at 1.5 dr, scaled by (dr / eps)^2 to eps = dr
  ctx.check_true(
      "the lattice potential predicts the thread's pressure error at eps = dr",
      fmt::format("every grid within {:.2f} %", tol), fmt::format("largest difference {:.2f} %", resid1), resid1 <= tol,
      fmt::format("the rest of the error, measured at eps = 1.5 dr where the potential is negligible, scaled by "
                  "(dr / eps)^2 to eps = dr (a truncation error), plus the prediction's own uncertainty: half its "
                  "change between relaxing windows of 8 and 16 eps ({:.2f} %)",
                  window));
  ctx.check_true(
      "the spread over grids falls at least tenfold from eps = dr to 1.5 dr", "spread(1.5 dr) < spread(dr) / 10",
      fmt::format("{:.2f} % vs {:.2f} %", spread(meas[1]), spread(meas[0])), spread(meas[1]) < spread(meas[0]) / 10,
      fmt::format("the potential's amplitude falls {:.0f}-fold; what remains varies smoothly with eps / a",
                  l1.half_amplitude / l15.half_amplitude));
}

const SceneInfo kInfo{"dyn-interface-pinning",
                      "Dynamic bridge ladder 1b: the lattice potential of an under-resolved interface",
                      "issue 6 ladder rung 1 (verification; solver for thesis 4.5)", "1b"};
WP_REGISTER_SCENE(kInfo, run);
}  // namespace

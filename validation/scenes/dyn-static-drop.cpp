// Ladder rung 1 of the dynamic bridge (issue 6): a static drop. The Laplace pressure jump 2 sigma / a
// and the spurious currents of the Cahn-Hilliard-Navier-Stokes solver against the grid, for the
// default diffusion length and a small one, and against the interface width eps / dr.
#include <cmath>
#include <string>
#include <vector>

#include "framework/scene.hpp"
#include "scenes/dynamic_ladder.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::ladder;
using namespace wp::rupture::dynamic;
using wp::core::pi;

constexpr double kRadius = 0.35;  // a / R: a half drop on the lower mirror plane of a unit box
constexpr double kEndTime = 0.25;  // R / v (Ca = 1, We = 100: viscous time a^2 We / Ca = 12)

struct DropRun {
  int n = 0;
  double diffusion_length = 0.0, cahn = 1.0;
  double error_nominal = 0.0;  // p / (2 / a) - 1, a the initial radius
  double error_current = 0.0;  // p / (2 / a_s) - 1, a_s of the current sharp volume
  double pressure = 0.0, laplace_current = 0.0;  // mean liquid p and 2 / a_s (sigma / R)
  double max_speed = 0.0, kinetic_energy = 0.0, drift = 0.0, wall = 0.0;
  double put_back = 0.0;  // the liquid the volume constraint put back: the change of integral (1 + phi) / 2
  long steps = 0;
  std::vector<double> t, speed_t, drift_t, put_back_t;
};

DropRun run_drop(int n, double diffusion_length, double cahn) {
  FlowCase c = mirror_box(1.0, 1.0, n, n, sphere_drop(kRadius, -0.5));
  c.flow.ca = 1.0;
  c.flow.we = 100.0;
  c.flow.diffusion_length = diffusion_length;
  c.grid.cahn = cahn;
  const auto t0 = std::chrono::steady_clock::now();
  DynamicBridge b(c);
  DropRun r;
  r.n = n;
  r.diffusion_length = diffusion_length;
  r.cahn = cahn;
  const double v0 = b.state().sharp_volume, l0 = b.state().liquid_volume;
  while (b.state().time < kEndTime) {
    b.step(kEndTime);
    const FlowState s = b.state();
    if (s.step % 5 == 0 || s.time >= kEndTime) {
      r.t.push_back(s.time);
      r.speed_t.push_back(s.max_speed);
      r.drift_t.push_back(s.sharp_volume / v0 - 1.0);
      r.put_back_t.push_back(s.liquid_volume / l0 - 1.0);
    }
  }
  const FlowState s = b.state();
  const double a_now = std::cbrt(3.0 * s.sharp_volume / (2.0 * pi));  // half a sphere
  r.pressure = s.liquid_pressure;
  r.laplace_current = 2.0 / a_now;
  r.error_nominal = s.liquid_pressure * kRadius / 2.0 - 1.0;
  r.error_current = s.liquid_pressure * a_now / 2.0 - 1.0;
  r.max_speed = s.max_speed;
  r.kinetic_energy = s.kinetic_energy;
  r.drift = s.sharp_volume / v0 - 1.0;
  r.put_back = s.liquid_volume / l0 - 1.0;
  r.steps = s.step;
  r.wall = seconds_since(t0);
  return r;
}

std::string label(double ld) { return fmt::format("l_d {}", ld); }

void run(SceneContext& ctx) {
  const std::vector<int> grids = ctx.full() ? std::vector<int>{16, 24, 32, 48, 64} : std::vector<int>{16, 24, 32, 48};
  const double ld_default = FlowParams{}.diffusion_length, ld_small = 0.002;
  const std::vector<double> lds{ld_default, ld_small};
  std::vector<double> ns, dr, eps_a;
  for (int n : grids) {
    ns.push_back(n), dr.push_back(1.0 / n), eps_a.push_back(GridParams{}.cahn / (n * kRadius));
  }
  std::vector<Column> cols{{"n (cells per R)", ns}, {"dr (R)", dr}, {"eps / a (-)", eps_a}};
  std::vector<std::vector<DropRun>> runs(lds.size());
  for (std::size_t l = 0; l < lds.size(); ++l) {
    std::vector<double> en, ec, um, ke, dv, pb, wall;
    for (int n : grids) {
      runs[l].push_back(run_drop(n, lds[l], GridParams{}.cahn));
      const DropRun& r = runs[l].back();
      en.push_back(100 * r.error_nominal), ec.push_back(100 * r.error_current), um.push_back(r.max_speed);
      ke.push_back(r.kinetic_energy), dv.push_back(100 * r.drift), pb.push_back(100 * r.put_back), wall.push_back(r.wall);
    }
    const std::string L = label(lds[l]);
    cols.push_back({"Laplace error vs 2/a " + L + " (%)", en});
    cols.push_back({"Laplace error vs 2/a_s " + L + " (%)", ec});
    cols.push_back({"max |u| " + L + " (v)", um});
    cols.push_back({"kinetic energy " + L + " (rho_l v^2 R^3)", ke});
    cols.push_back({"sharp volume drift " + L + " (%)", dv});
    cols.push_back({"liquid put back " + L + " (%)", pb});
    cols.push_back({"wall time " + L + " (s)", wall});
  }
  ctx.write_csv("grid.csv", cols);
  // the history at n = 32 (index 2 of both sweeps)
  for (std::size_t l = 0; l < lds.size(); ++l) {
    const DropRun& r = runs[l][2];
    std::vector<double> dv, pb;
    for (double d : r.drift_t) dv.push_back(100 * d);
    for (double d : r.put_back_t) pb.push_back(100 * d);
    ctx.write_csv(fmt::format("history-ld{}.csv", l),
                  {{"t (R/v)", r.t}, {"max |u| (v)", r.speed_t}, {"sharp volume drift (%)", dv}, {"liquid put back (%)", pb}});
  }
  // the interface width at n = 32, l_d = 0.002
  const std::vector<double> cahns{1.0, 1.5, 2.0, 3.0};
  std::vector<DropRun> wide;
  for (double w : cahns) wide.push_back(w == GridParams{}.cahn ? runs[1][2] : run_drop(32, ld_small, w));
  std::vector<double> ce, cu, ceps;
  for (std::size_t k = 0; k < wide.size(); ++k) {
    ce.push_back(100 * wide[k].error_current), cu.push_back(wide[k].max_speed), ceps.push_back(cahns[k] / (32 * kRadius));
  }
  ctx.write_csv("cahn.csv", {{"eps / dr (-)", cahns}, {"eps / a (-)", ceps}, {"Laplace error vs 2/a_s (%)", ce}, {"max |u| (v)", cu}});

  const std::string Ld = label(ld_default), Ls = label(ld_small);
  ctx.figure(
      {"laplace.png",
       fmt::format("Static drop: Laplace pressure error (eps = {} dr)", GridParams{}.cahn),
       "n (cells per R)",
       "mean liquid p / (2 sigma / a) - 1 (%)",
       false,
       false,
       {{"default l_d, vs initial a", "grid.csv", "n (cells per R)", "Laplace error vs 2/a " + Ld + " (%)", "dashed"},
        {"default l_d, vs current sharp a", "grid.csv", "n (cells per R)", "Laplace error vs 2/a_s " + Ld + " (%)",
         "line"},
        {"l_d 0.002, vs current sharp a", "grid.csv", "n (cells per R)", "Laplace error vs 2/a_s " + Ls + " (%)",
         "line"}}});
  ctx.figure({"spurious.png", "Static drop: spurious currents at t = 0.25 R/v (Ca = 1)", "n (cells per R)", "max |u| / v = mu |u| / sigma",
              true, true,
              {{"default l_d", "grid.csv", "n (cells per R)", "max |u| " + Ld + " (v)", "line"},
               {"l_d 0.002", "grid.csv", "n (cells per R)", "max |u| " + Ls + " (v)", "line"}}});
  ctx.figure({"kinetic.png", "Static drop: kinetic energy of the spurious currents at t = 0.25", "n (cells per R)",
              "kinetic energy / (rho_l v^2 R^3)", true, true,
              {{"default l_d", "grid.csv", "n (cells per R)", "kinetic energy " + Ld + " (rho_l v^2 R^3)", "line"},
               {"l_d 0.002", "grid.csv", "n (cells per R)", "kinetic energy " + Ls + " (rho_l v^2 R^3)", "line"}}});
  ctx.figure({"volume.png", "Static drop, n = 32: sharp (phi > 0) volume, and the liquid the volume constraint put back", "t (R/v)",
              "change / V(0) (%)", false, false,
              {{"sharp volume, default l_d", "history-ld0.csv", "t (R/v)", "sharp volume drift (%)", "line"},
               {"sharp volume, l_d 0.002", "history-ld1.csv", "t (R/v)", "sharp volume drift (%)", "line"},
               {"put back, default l_d", "history-ld0.csv", "t (R/v)", "liquid put back (%)", "dashed"},
               {"put back, l_d 0.002", "history-ld1.csv", "t (R/v)", "liquid put back (%)", "dashed"}}});
  ctx.figure({"cahn.png", "Static drop: Laplace error vs interface width, n = 32, l_d = 0.002", "eps / dr", "p / (2 sigma / a_s) - 1 (%)",
              false, false, {{"n = 32", "cahn.csv", "eps / dr (-)", "Laplace error vs 2/a_s (%)", "points"}}});

  ctx.thesis_states(fmt::format(
      "Issue 6, ladder rung 1 (the thesis itself has no such test: its FLUENT VOF model was not verified this way): "
      "a static drop must hold the Laplace pressure jump 2 sigma / a, and its spurious currents must be reported "
      "against the grid. Case: a half drop a = 0.35 R on a mirror plane in a unit box (r_out = R, gap = R), Ca = 1, "
      "We = 100, air/water property ratios, walls still, eps = {} dr (the default), run to t = 0.25 R/v.",
      GridParams{}.cahn));
  const DropRun &d48 = runs[0][3], &s48 = runs[1][3], &s24 = runs[1][1], &d24 = runs[0][1];
  std::string rows;
  for (std::size_t k = 0; k < grids.size(); ++k)
    rows += fmt::format("n = {}: default l_d {} (vs 2/a_s {}, volume {}, put back {}), l_d 0.002 {} (volume {}, put back {}); "
                        "max |u| {:.2e} / {:.2e}; ",
                        grids[k], pc(runs[0][k].error_nominal), pc(runs[0][k].error_current), pc(runs[0][k].drift),
                        pc(runs[0][k].put_back), pc(runs[1][k].error_current), pc(runs[1][k].drift), pc(runs[1][k].put_back),
                        runs[0][k].max_speed, runs[1][k].max_speed);
  ctx.we_got(fmt::format("The default diffusion length is l_d = {} R. ", ld_default) +
             "Laplace error, sharp-volume drift and max |u| at t = 0.25: " + rows);
  ctx.we_got(fmt::format(
      "With the default diffusion length the Cahn-Hilliard step dissolves the drop into the gas (the shrinkage of "
      "small drops, Yue, Zhou & Feng 2007) at a steady rate: the volume constraint puts back {} of the liquid in "
      "0.25 R/v at n = 48 (volume.png), and the sharp volume changes by {}. Without the constraint that liquid is "
      "lost, the mean pressure rises with 2/a of the shrinking drop and partly cancels the real error against the "
      "initial radius (report at commit 8d81d20: -1.2 % volume at n = 48). Now the error is {} against the initial "
      "radius and {} against the current one.",
      pc(d48.put_back), pc(d48.drift), pc(d48.error_nominal), pc(d48.error_current)));
  ctx.we_got(fmt::format(
      "With l_d = 0.002 the volume holds ({} at n = 48); the pressure error is {} at n = 48 ({} at n = 16). At n = "
      "32 it is {} / {} / {} / {} for eps / dr = 1 / 1.5 / 2 / 3: at eps = dr the lattice potential of the "
      "under-resolved profile (dyn-interface-pinning) adds an error that depends on where the interface sits in its "
      "cell and grows with a / dr, and with this small mobility the initial tanh profile hardly relaxes toward the "
      "discrete equilibrium; at the larger widths a positive part grows with eps / a. With the default l_d the "
      "pressure error is {} at n = 48; the Cahn-Hilliard step's loss of volume is put back by the constraint.",
      pc(s48.drift), pc(s48.error_current), pc(runs[1][0].error_current), pc(wide[0].error_current),
      pc(wide[1].error_current), pc(wide[2].error_current), pc(wide[3].error_current), pc(d48.error_current)));
  ctx.we_got(fmt::format("Spurious currents (capillary number Ca_s = mu |u| / sigma = Ca max |u|): {:.1e} (default l_d) and {:.1e} "
                         "(l_d 0.002) at n = 48; larger where the profile is not relaxed, and at eps / dr = 3 "
                         "{:.1e}. Run time of the sweep at n = 48: {:.1f} s and {:.1f} s ({} steps).",
                         d48.max_speed, s48.max_speed, wide[3].max_speed, d48.wall, s48.wall, d48.steps));

  const double eps_a48 = 1.0 / (48 * kRadius);  // at eps = dr: not loosened when the default width became 1.5 dr
  const std::string why = fmt::format(
      "the diffuse interface shifts the jump by O(eps / a) = {:.3f} at n = 48 (Yue et al. 2007; eps = dr, kept at "
      "the default 1.5 dr); compared with the radius of the current sharp volume",
      eps_a48);
  ctx.check_close("Laplace jump, default l_d, n = 48", d48.laplace_current, d48.pressure, {0.0, eps_a48}, why);
  ctx.check_close("Laplace jump, l_d = 0.002, n = 48", s48.laplace_current, s48.pressure, {0.0, eps_a48}, why);
  ctx.check_true("spurious currents do not grow with the grid, default l_d", "max |u|(n = 48) <= max |u|(n = 24)",
                 fmt::format("{:.2e} vs {:.2e}", d48.max_speed, d24.max_speed), d48.max_speed <= d24.max_speed,
                 "a consistent surface-tension force: the currents are a discretisation error");
  ctx.check_true("spurious currents do not grow with the grid, l_d = 0.002", "max |u|(n = 48) <= max |u|(n = 24)",
                 fmt::format("{:.2e} vs {:.2e}", s48.max_speed, s24.max_speed), s48.max_speed <= s24.max_speed,
                 "a consistent surface-tension force: the currents are a discretisation error");
  ctx.check_close("sharp volume kept, default l_d, n = 48, t = 0.25", 0.0, d48.drift, {0.005, 0.0},
                  "issue 6: volume drift under 0.5 % (held by the volume constraint, which put back " + pc(d48.put_back) + ")");
  ctx.check_close("sharp volume kept, l_d = 0.002, n = 48, t = 0.25", 0.0, s48.drift, {0.005, 0.0},
                  "issue 6: volume drift under 0.5 % (held by the volume constraint, which put back " + pc(s48.put_back) + ")");
}

const SceneInfo kInfo{"dyn-static-drop", "Dynamic bridge ladder 1: static drop, Laplace pressure and spurious currents",
                      "issue 6 ladder rung 1 (verification; solver for thesis 4.5)", "1"};
WP_REGISTER_SCENE(kInfo, run);
}  // namespace

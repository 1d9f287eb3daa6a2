// Ladder rung 2 of the dynamic bridge (issue 6): the n = 2 shape oscillation of a drop, its frequency
// against Rayleigh's (with the outer gas, Lamb 1932 s. 275) on two grids and for shrinking time steps,
// and its damping against Lamb's viscous rate in the sharp-interface regime (l_d = eps / 4, three grids);
// the frequency error at the default width against the solver's own continuum model linearized about
// the drop (linear_drop_modes.hpp).
#include <cmath>
#include <string>
#include <vector>

#include "framework/convergence.hpp"
#include "framework/scene.hpp"
#include "rupture/dynamic/capillary_references.hpp"
#include "rupture/dynamic/discrete_interface_tension.hpp"
#include "rupture/dynamic/linear_drop_modes.hpp"
#include "scenes/dynamic_ladder.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::ladder;
using namespace wp::rupture::dynamic;
using wp::core::pi;

constexpr double kRadius = 0.35, kAmplitude = 0.1;  // r = a (1 + d P2(cos theta)), a half drop on the lower mirror
constexpr double kCa = 0.01, kWe = 1.0, kDiffusion = 0.002;  // Oh = Ca / sqrt(We) = 0.01
constexpr double kBox = 1.0;                                 // the mirror box's height and radius (R)

struct OscRun {
  int n = 0;
  double cfl = 0.0;
  DampedOscillation fit;
  double drift = 0.0, wall = 0.0;
  double put_back = 0.0;  // the liquid the volume constraint put back: the change of integral (1 + phi) / 2
  double mobility = 0.0;  // the Cahn-Hilliard mobility M of the run
  long steps = 0;
  std::vector<double> t, d;
};

FlowParams flow(double l_d = kDiffusion) {
  FlowParams f;
  f.ca = kCa;
  f.we = kWe;
  f.diffusion_length = l_d;
  f.speed = 0.0;
  return f;
}
double omega_rayleigh() { return drop_oscillation_frequency(2, kRadius, kWe, kWe * flow().density_ratio, 1.0); }
double gamma_lamb() { return lamb_damping_rate(2, kRadius, kCa / kWe); }  // nu = Ca / We in R^2 / (R / v)

// Runs to t_end, sampling d = (pole height - equator radius) / (3 a / 2) (the P2 amplitude) 400 times.
OscRun run_oscillation(int n, double cfl, double t_end, double cahn = GridParams{}.cahn, double l_d = kDiffusion,
                       PhaseAdvection advection = PhaseAdvection::van_leer) {
  FlowCase c = mirror_box(kBox, kBox, n, n, sphere_drop(kRadius, -kBox / 2, kAmplitude));
  c.flow = flow(l_d);
  c.grid.cfl = cfl;
  c.grid.cahn = cahn;
  c.grid.phase_advection = advection;
  const auto t0 = std::chrono::steady_clock::now();
  DynamicBridge b(c);
  OscRun r;
  r.n = n;
  r.cfl = cfl;
  r.mobility = mobility(c.flow, c.grid, c.grid.cahn * c.grid.r_out / n);  // eps = cahn dr, dr = r_out / n
  const double v0 = b.state().sharp_volume, l0 = b.state().liquid_volume, every = t_end / 400;
  double next = 0.0;
  while (b.state().time < t_end) {
    if (b.state().time >= next) {
      const FlowSnapshot s = b.snapshot();
      r.t.push_back(s.state.time);
      r.d.push_back((column_crossing(s, 0) + kBox / 2 - row_crossing(s, 0)) / (1.5 * kRadius));
      next += every;
    }
    b.step(t_end);
  }
  r.fit = fit_damped_oscillation(r.t, r.d, omega_rayleigh(), gamma_lamb());
  r.drift = b.state().sharp_volume / v0 - 1.0;
  r.put_back = b.state().liquid_volume / l0 - 1.0;
  r.steps = b.state().step;
  r.wall = seconds_since(t0);
  return r;
}

// First-order extrapolation to dt -> 0 from a rate at a step and at half that step.
double to_zero_step(double at_step, double at_half_step) { return 2.0 * at_half_step - at_step; }

double eps_default(int n) { return GridParams{}.cahn * kBox / n; }  // eps / R at the default width, dr = kBox / n
double eps_a(int n) { return eps_default(n) / kRadius; }

std::string name(const OscRun& r) { return fmt::format("n{}-cfl{}", r.n, r.cfl); }

// "v0 / v1 / ..." with `digits` decimals.
std::string joined(const std::vector<double>& v, int digits) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : " / ") + fmt::format("{:.{}f}", x, digits);
  return s;
}

// The relative tolerance on Lamb's rate: the boundary-layer corrections O((nu / (omega a^2))^(1/2)),
// doubled for the gas's share.
double damping_tolerance() { return 2.0 * std::sqrt(kCa / kWe / (omega_rayleigh() * kRadius * kRadius)); }
std::string damping_reason() {
  return fmt::format("boundary-layer corrections are O((nu / (omega a^2))^(1/2)) = {:.3f}, doubled for the gas's share",
                     damping_tolerance() / 2);
}

// The solver's continuum model linearized about the drop (linear_drop_modes.hpp) at the default width of
// grid n, fitted like the runs. 3200 radial intervals: omega within 2e-4 of 6400 with the sharp
// properties (first order in the interval there), within 1e-4 otherwise.
DampedOscillation continuum_fit(int n, DropBase base, bool sharp_properties = false) {
  LinearDropCase c;
  c.radius = kRadius;
  c.eps = eps_default(n);
  c.outer_radius = kBox;
  c.flow = flow();
  c.base = base;
  c.sharp_properties = sharp_properties;
  c.nodes = 3200;
  const LinearDropSeries s = linear_drop_oscillation(c);
  return fit_damped_oscillation(s.t, s.d, omega_rayleigh(), gamma_lamb());
}

// The frequency error at the default width against the continuum model's own: the runs (n = 24 extrapolated
// to dt -> 0, n = 32 at the default step) must lie between its two base states, the tanh layer the run
// starts from and the Cahn-Hilliard equilibrium it drifts toward.
void continuum_model(SceneContext& ctx, double w24, double w32) {
  const double w = omega_rayleigh();
  std::vector<double> n{24, 32, 48, 64}, ea, tanh_layer, equilibrium, sharp, runs{w24, w32};
  double gamma32 = 0.0;  // the tanh layer's damping on n = 32
  for (double k : n) {
    const int nn = static_cast<int>(k);
    const DampedOscillation t = continuum_fit(nn, DropBase::tanh_layer);
    if (nn == 32) gamma32 = t.gamma;
    ea.push_back(eps_a(nn));
    tanh_layer.push_back(t.omega / w);
    equilibrium.push_back(continuum_fit(nn, DropBase::equilibrium).omega / w);
    sharp.push_back(continuum_fit(nn, DropBase::tanh_layer, true).omega / w);
  }
  ctx.write_csv("continuum-model.csv", {{"n (cells per R)", n},
                                        {"eps / a (-)", ea},
                                        {"tanh layer (-)", tanh_layer},
                                        {"equilibrium (-)", equilibrium},
                                        {"tanh layer with rho and mu a step (-)", sharp}});
  ctx.write_csv("continuum-model-runs.csv", {{"eps / a (-)", {ea[0], ea[1]}}, {"run (-)", runs}});
  ctx.figure({"continuum-model.png",
              "Oscillating drop: omega / omega_Rayleigh of the runs and of the linearized model",
              "eps / a",
              "omega / omega_Rayleigh",
              false,
              false,
              {{"linearized, tanh layer", "continuum-model.csv", "eps / a (-)", "tanh layer (-)", "line"},
               {"linearized, equilibrium", "continuum-model.csv", "eps / a (-)", "equilibrium (-)", "line"},
               {"linearized, tanh layer, rho and mu a step", "continuum-model.csv", "eps / a (-)",
                "tanh layer with rho and mu a step (-)", "dashed"},
               {"runs (n = 24 at dt -> 0, n = 32)", "continuum-model-runs.csv", "eps / a (-)", "run (-)", "points"}}});
  const std::string why =
      "the diffuse interface's own O(eps / a) error, computed without the (r, z) discretization by the model "
      "linearized about the drop; the run's base state lies between the tanh layer it starts from and the "
      "Cahn-Hilliard equilibrium (no allowance added for the grid error or the finite amplitude)";
  for (std::size_t k : {std::size_t{0}, std::size_t{1}}) {
    const double lo = equilibrium[k], hi = tanh_layer[k];
    ctx.check_true(fmt::format("frequency, n = {} ({}), lies between the linearized continuum model's base states",
                               n[k], k == 0 ? "extrapolated to dt -> 0" : "cfl = 0.25, the default"),
                   fmt::format("omega / omega_Rayleigh in [{:.4f}, {:.4f}]", lo, hi), fmt::format("{:.4f}", runs[k]),
                   runs[k] >= lo && runs[k] <= hi, why);
  }
  ctx.we_got(fmt::format(
      "The continuum model (linear_drop_modes.hpp: the solver's equations without the Cahn-Hilliard diffusion, "
      "linearized about the spherical drop, a 1D radial model with no (r, z) discretization, fitted like the runs) "
      "at the default width's eps / a = {} (n = {}): omega / omega_Rayleigh {} with the tanh layer the run starts "
      "from, {} at the Cahn-Hilliard equilibrium (its bulks shifted, the gas toward the liquid: a layer state the "
      "degenerate mobility, zero at |phi| = 1, does not reach in the run), and {} for the tanh layer with rho and "
      "mu a step at r = a. The runs lie between the two base states ({:.4f} on n = 24 at dt -> 0, {:.4f} on n = 32): "
      "the frequency error at the default width is the diffuse-interface model's, not the discretization's. The "
      "density and viscosity smeared over the layer (10-90 % width 3.1 eps = {:.2f} a on n = 32) make {:.0f} % of "
      "the tanh layer's error there, the capillary layer the rest. The run on n = 32 lies {:.1f} points below the "
      "tanh layer's value; the grid at eps = 1.5 dr (0.7: 0.9108 / 0.9157 / 0.9175 at eps = 1.5 / 2 / 3 dr and "
      "fixed eps / a, probed), the finite amplitude (0.6, above) and the discrete tension (0.4, above) make about "
      "1.7 of it. Before, the tolerance of these two checks was half the O(eps / a) error of the Laplace pressure "
      "against Rayleigh's frequency (5.5 % on n = 32): that assumed the capillary pressure carried the error, "
      "but the static drop's Laplace error on n = 32 is about 2.4 % (dyn-static-drop), 1.2 % in omega; they "
      "failed at -8.9 / -12.0 %. Rayleigh's frequency is now the check of the eps = 2 dr Richardson limit "
      "(below). The model's damping is not the runs' ({:.2f} x Lamb's rate with the tanh layer on n = 32): without the "
      "Cahn-Hilliard diffusion every shell of the layer's tails oscillates at its own "
      "frequency (a continuous spectrum; inviscid its fit still decays), which the runs do not show.",
      joined(ea, 4), fmt::format("{}", fmt::join(n, " / ")), joined(tanh_layer, 4), joined(equilibrium, 4),
      joined(sharp, 4), w24, w32, 3.1 * ea[1], 100 * (sharp[1] - tanh_layer[1]) / (1.0 - tanh_layer[1]),
      100 * (tanh_layer[1] - w32), gamma32 / gamma_lamb()));
}

// eps = 2 dr, so that the tanh profile is resolved (rungs 3 and 4 need it), on n = 24 / 36 / 54 / 81
// (ratio 1.5) at the default step: the frequency's order and Richardson limit from the finest three
// (and from the coarsest three, to show the order settling), and the damping.
void resolved_interface(SceneContext& ctx, double t_end) {
  const double w = omega_rayleigh(), g = gamma_lamb();
  std::vector<double> n{24, 36, 54, 81}, rw, rg, rd;
  for (double k : n) {
    const OscRun r = run_oscillation(static_cast<int>(k), 0.25, t_end, 2.0);
    rw.push_back(r.fit.omega / w), rg.push_back(r.fit.gamma / g), rd.push_back(100 * r.drift);
  }
  ctx.write_csv("resolved-interface.csv", {{"n (cells per R)", n}, {"omega / omega_Rayleigh (-)", rw},
                                           {"gamma / gamma_Lamb (-)", rg}, {"sharp volume drift (%)", rd}});
  ctx.figure({"resolved-interface.png", "Oscillating drop with eps = 2 dr: fitted rates against the grid", "n (cells per R)",
              "fitted / linear theory", true, false,
              {{"omega / omega_Rayleigh", "resolved-interface.csv", "n (cells per R)", "omega / omega_Rayleigh (-)", "points"},
               {"gamma / gamma_Lamb", "resolved-interface.csv", "n (cells per R)", "gamma / gamma_Lamb (-)", "points"}}});
  const Convergence coarse = richardson(rw[0], rw[1], rw[2], 1.5), c = richardson(rw[1], rw[2], rw[3], 1.5);
  ctx.check_close(
      "frequency with eps = 2 dr: Richardson limit of n = 36 / 54 / 81", 1.0, c.limit, {0.0, kAmplitude * kAmplitude},
      "omega / omega_Rayleigh: the O(d0^2) finite-amplitude shift once the O(eps / a) error is extrapolated out");
  ctx.we_got(fmt::format(
      "With eps = 2 dr on n = {} / {} / {} / {}: omega / omega_Rayleigh {:.4f} / {:.4f} / {:.4f} / {:.4f}; from the "
      "finest three the ratio of differences is {:.2f}, the observed order {:.2f} and the Richardson limit {:.4f} "
      "(from the coarsest three {:.2f}, {:.2f} and {:.4f}: the order moves {} the first order of the diffuse "
      "interface's O(eps / a) error as the grids refine); gamma / gamma_Lamb {:.2f} / "
      "{:.2f} / {:.2f} / {:.2f}; volume {:.2f} / {:.2f} / {:.2f} / {:.2f} %. With eps = 2 dr the frequency {} and "
      "the damping falls toward "
      "Lamb's rate under refinement (2.62 / 1.85 / 1.57 / 1.40 in the report at 8a6782f, with the concave part of "
      "the double well explicit).",
      n[0], n[1], n[2], n[3], rw[0], rw[1], rw[2], rw[3], c.q, c.order, c.limit, coarse.q, coarse.order, coarse.limit,
      std::abs(c.order - 1.0) < std::abs(coarse.order - 1.0) ? "toward" : "away from", rg[0], rg[1], rg[2], rg[3],
      rd[0], rd[1], rd[2], rd[3],
      std::abs(c.limit - 1.0) <= kAmplitude * kAmplitude
          ? std::string("converges to Rayleigh's")
          : fmt::format(
                "converges toward {:+.1f} % off Rayleigh's at its observed order ({:+.1f} % at the formal first "
                "order)",
                100 * (c.limit - 1.0), 100 * (richardson_limit(rw[2], rw[3], 1.5, 1.0) - 1.0))));
}

// The Cahn-Hilliard diffusion's own share of the damping (it relaxes the P2 shape by moving liquid
// along the interface): on n = 24, the damping at a smaller and a larger diffusion length at the
// default step, and at the smaller one extrapolated to dt -> 0 (first order, from the two smallest
// steps) against the default l_d's extrapolation g0.
void mobility_effect(SceneContext& ctx, double t_end, const std::vector<double>& cfls, const OscRun& default24,
                     double g0) {
  constexpr double kSmall = 0.0005, kLarge = 0.006;
  const double w = omega_rayleigh(), g = gamma_lamb();
  std::vector<OscRun> small;
  for (double cfl : cfls) small.push_back(run_oscillation(24, cfl, t_end, GridParams{}.cahn, kSmall));
  const OscRun large = run_oscillation(24, 0.25, t_end, GridParams{}.cahn, kLarge);
  std::vector<double> gammas;
  for (const auto& r : small) gammas.push_back(r.fit.gamma / g);
  const std::size_t last = small.size() - 1;
  const double gs = to_zero_step(small[last - 1].fit.gamma, small[last].fit.gamma);
  ctx.write_csv("mobility.csv",
                {{"l_d (R)", {kSmall, kLarge}},
                 {"gamma / gamma_Lamb at cfl 0.25 (-)", {small[0].fit.gamma / g, large.fit.gamma / g}},
                 {"omega / omega_Rayleigh at cfl 0.25 (-)", {small[0].fit.omega / w, large.fit.omega / w}}});
  ctx.check_true(
      fmt::format("damping extrapolated to dt -> 0 nears Lamb's rate as the mobility falls (l_d {} -> {}), n = 24",
                  kDiffusion, kSmall),
      "smaller |gamma / gamma_Lamb - 1|", fmt::format("{:.3f} / {:.3f}", g0 / g, gs / g),
      std::abs(gs / g - 1.0) < std::abs(g0 / g - 1.0),
      "the Cahn-Hilliard diffusion relaxes the shape too: a damping of the model's own that falls with the mobility");
  ctx.we_got(fmt::format(
      "Mobility (n = 24): at cfl = 0.25 gamma / gamma_Lamb is {:.3f} / {:.3f} / {:.3f} and omega / omega_Rayleigh "
      "{:.4f} / {:.4f} / {:.4f} for l_d = {} / {} / {}; at l_d = {} the damping is {} x Lamb's at cfl {}, {:.3f} x "
      "extrapolated to dt -> 0 ({:.3f} x at the default l_d). Finding: the excess damping on n = 24 is "
      "the Cahn-Hilliard diffusion's, which relaxes the P2 shape by moving liquid along the interface and falls with "
      "the mobility, plus a first-order time error that is small at the default step (above). With both taken out "
      "the damping is within {:.0f} % of Lamb's rate on this grid; on finer grids a smaller mobility takes it "
      "below Lamb's rate instead (the sharp-interface regime, below: 0.44 x at l_d = 0.0005 on n = 48, probed).",
      small[0].fit.gamma / g, default24.fit.gamma / g, large.fit.gamma / g, small[0].fit.omega / w,
      default24.fit.omega / w, large.fit.omega / w, kSmall, kDiffusion, kLarge, kSmall,
      fmt::format("{:.3f}", fmt::join(gammas, " / ")), fmt::format("{}", fmt::join(cfls, " / ")), gs / g, g0 / g,
      100 * std::abs(gs / g - 1.0)));
}

// Yue, Zhou & Feng (2010): the phase field nears its sharp-interface limit where eps <= 4 l_d (their bound
// is for a constant mobility; here it is a guide, with the degenerate weight at its peak, 1). At the
// scene's l_d the drop is far outside (eps / l_d = 23 on n = 32), and there the damping is set by the
// error of phi's advection; tied as l_d = eps / 4 it is not. Both l_d with both face values of phi
// (PhaseAdvection) on n = 32 / 48 / 64 at the default step and width; `reused` is the
// scene's default run (van Leer, l_d = 0.002) on one of those grids.
void sharp_interface_regime(SceneContext& ctx, double t_end, const OscRun& reused) {
  const double g = gamma_lamb();
  const std::vector<double> n{32, 48, 64};
  std::vector<double> vl, ce, vl_tied, ce_tied;  // gamma / gamma_Lamb
  for (double k : n) {
    const int nn = static_cast<int>(k);
    const double tied = eps_default(nn) / 4.0;  // l_d = eps / 4
    auto rate = [&](double l_d, PhaseAdvection a) {
      return run_oscillation(nn, 0.25, t_end, GridParams{}.cahn, l_d, a).fit.gamma / g;
    };
    vl.push_back(nn == reused.n ? reused.fit.gamma / g : rate(kDiffusion, PhaseAdvection::van_leer));
    ce.push_back(rate(kDiffusion, PhaseAdvection::central));
    vl_tied.push_back(rate(tied, PhaseAdvection::van_leer));
    ce_tied.push_back(rate(tied, PhaseAdvection::central));
  }
  ctx.write_csv("sharp-interface.csv", {{"n (cells per R)", n},
                                        {"van Leer at l_d 0.002 (-)", vl},
                                        {"central at l_d 0.002 (-)", ce},
                                        {"van Leer at l_d eps / 4 (-)", vl_tied},
                                        {"central at l_d eps / 4 (-)", ce_tied}});
  auto line = [](const char* label, const char* col) {
    return Series{label, "sharp-interface.csv", "n (cells per R)", col, "points"};
  };
  ctx.figure({"sharp-interface.png",
              "Oscillating drop: gamma / gamma_Lamb by phi's face value and l_d",
              "n (cells per R)",
              "gamma / gamma_Lamb",
              false,
              false,
              {line("van Leer, l_d = 0.002", "van Leer at l_d 0.002 (-)"),
               line("central, l_d = 0.002", "central at l_d 0.002 (-)"),
               line("van Leer, l_d = eps / 4", "van Leer at l_d eps / 4 (-)"),
               line("central, l_d = eps / 4", "central at l_d eps / 4 (-)")}});
  const std::size_t f = n.size() - 1;
  auto off = [](double x) { return std::abs(x - 1.0); };
  ctx.check_true(
      fmt::format("damping with l_d = eps / 4 nears Lamb's rate under refinement, n = {}", fmt::join(n, " / ")),
      "falling |gamma / gamma_Lamb - 1|", joined(vl_tied, 3),
      off(vl_tied[1]) < off(vl_tied[0]) && off(vl_tied[2]) < off(vl_tied[1]),
      "in the sharp-interface regime the model's own damping (the Cahn-Hilliard diffusion's, the advection "
      "error's) falls with eps and l_d, leaving the viscosity's");
  ctx.check_close(fmt::format("damping with l_d = eps / 4, n = {}, cfl = 0.25", n[f]), 1.0, vl_tied[f],
                  {0.0, damping_tolerance()}, "gamma / gamma_Lamb: " + damping_reason());
  ctx.check_true(fmt::format("with l_d = eps / 4 phi's face value moves the damping less than at l_d = {}, n = {}",
                             kDiffusion, n[f]),
                 "smaller |van Leer - central|",
                 fmt::format("{:.3f} / {:.3f}", std::abs(vl_tied[f] - ce_tied[f]), std::abs(vl[f] - ce[f])),
                 std::abs(vl_tied[f] - ce_tied[f]) < std::abs(vl[f] - ce[f]),
                 "in the sharp-interface regime the interface's motion is the flow's, not the advection error's");
  auto list = [](const std::vector<double>& v) { return joined(v, 3); };
  ctx.we_got(fmt::format(
      "Sharp-interface regime (gamma / gamma_Lamb on n = {}, cfl 0.25, eps = {} dr): at l_d = {} (eps / l_d = {:.0f} "
      "on n = {}) {} with van Leer's limited face value of phi and {} with the central one; at l_d = eps / 4 {} and "
      "{}. Finding: where eps > 4 l_d, outside the regime in which the phase field nears its sharp-interface "
      "limit (Yue, Zhou & Feng 2010), the damping is set by the error of phi's advection, not by the viscosity: "
      "van Leer's upwinding takes it below Lamb's rate as the grid refines, the central face value above it, and a "
      "smaller mobility widens the gap (on n = 48 at l_d = 0.0005: 0.44 with van Leer and 1.41 central, probed at "
      "commit a77fd44 plus the option). This is why the default-width series above falls through Lamb's rate. With "
      "l_d tied to eps / 4 the gap is smaller from n = 48 on, and the damping falls toward Lamb's rate from above "
      "as the Cahn-Hilliard diffusion's own share falls with l_d: the limit in which Lamb's rate is the reference, "
      "and the scene's only check of it.",
      fmt::format("{}", fmt::join(n, " / ")), GridParams{}.cahn, kDiffusion,
      eps_default(static_cast<int>(n[f])) / kDiffusion, n[f], list(vl), list(ce), list(vl_tied), list(ce_tied)));
}

void run(SceneContext& ctx) {
  const double w = omega_rayleigh(), g = gamma_lamb(), t_end = 1.0;
  const std::vector<double> cfls = ctx.full() ? std::vector<double>{0.25, 0.125, 0.0625, 0.03125}
                                               : std::vector<double>{0.25, 0.125, 0.0625};
  std::vector<OscRun> sweep;  // n = 24 against the time step
  for (double cfl : cfls) sweep.push_back(run_oscillation(24, cfl, t_end));
  std::vector<OscRun> grids{sweep[0], run_oscillation(32, 0.25, t_end)};
  if (ctx.full()) {
    grids.push_back(run_oscillation(48, 0.25, t_end));
    grids.push_back(run_oscillation(32, 0.03125, t_end));
  }
  std::vector<const OscRun*> all;
  for (const auto& r : sweep) all.push_back(&r);
  for (std::size_t k = 1; k < grids.size(); ++k) all.push_back(&grids[k]);
  std::vector<double> rn, rc, rw, rg, rd, rs, rt, rrms;
  for (const OscRun* r : all) {
    ctx.write_csv("series-" + name(*r) + ".csv", {{"t (R/v)", r->t}, {"P2 amplitude d (-)", r->d}});
    rn.push_back(r->n), rc.push_back(r->cfl), rw.push_back(r->fit.omega / w), rg.push_back(r->fit.gamma / g);
    rd.push_back(100 * r->drift), rs.push_back(static_cast<double>(r->steps)), rt.push_back(r->wall), rrms.push_back(r->fit.rms);
  }
  ctx.write_csv("fits.csv", {{"n (cells per R)", rn},
                             {"cfl (-)", rc},
                             {"omega / omega_Rayleigh (-)", rw},
                             {"gamma / gamma_Lamb (-)", rg},
                             {"fit rms (-)", rrms},
                             {"sharp volume drift (%)", rd},
                             {"steps (-)", rs},
                             {"wall time (s)", rt}});
  // linear theory on the finest time step's samples
  const OscRun& fine = sweep.back();
  std::vector<double> lin;
  for (double t : fine.t) lin.push_back(kAmplitude * std::exp(-g * t) * std::cos(w * t));
  ctx.write_csv("linear-theory.csv", {{"t (R/v)", fine.t}, {"P2 amplitude d (-)", lin}});
  std::vector<double> sc, sw, sg;
  for (const auto& r : sweep) sc.push_back(r.cfl), sw.push_back(r.fit.omega / w), sg.push_back(r.fit.gamma / g);
  ctx.write_csv("timestep.csv", {{"cfl (-)", sc}, {"omega / omega_Rayleigh (-)", sw}, {"gamma / gamma_Lamb (-)", sg}});

  Figure series{"amplitude.png", "Oscillating drop: P2 amplitude (Oh = 0.01, d0 = 0.1)", "t (R/v)", "d = (h_pole - r_equator) / (1.5 a)",
                false, false, {}};
  series.series.push_back({"Rayleigh frequency, Lamb damping", "linear-theory.csv", "t (R/v)", "P2 amplitude d (-)", "dashed"});
  for (const OscRun* r : {&grids[0], &grids[1], &sweep.back()})
    series.series.push_back({fmt::format("n = {}, cfl = {}", r->n, r->cfl), "series-" + name(*r) + ".csv", "t (R/v)", "P2 amplitude d (-)", "line"});
  ctx.figure(series);
  ctx.figure({"timestep.png", "Oscillating drop, n = 24: fitted rates against the time step", "cfl (time step / stability limit)",
              "fitted / linear theory", false, false,
              {{"omega / omega_Rayleigh", "timestep.csv", "cfl (-)", "omega / omega_Rayleigh (-)", "points"},
               {"gamma / gamma_Lamb", "timestep.csv", "cfl (-)", "gamma / gamma_Lamb (-)", "points"}}});

  // first-order extrapolation in the time step from the two smallest, and the observed order
  const std::size_t last = sweep.size() - 1;
  const auto &s1 = sweep[last - 2], &s2 = sweep[last - 1], &s3 = sweep[last];
  const double g0 = to_zero_step(s2.fit.gamma, s3.fit.gamma), w0 = to_zero_step(s2.fit.omega, s3.fit.omega);
  const double order = std::log2((s1.fit.gamma - s2.fit.gamma) / (s2.fit.gamma - s3.fit.gamma));
  ctx.thesis_states(
      fmt::format("Issue 6, ladder rung 2: the n = 2 mode of a drop oscillates at Rayleigh's frequency omega^2 = 24 "
                  "sigma / (a^3 (3 rho_l + 2 rho_g)) (Lamb 1932, s. 275) = {:.4f} v/R here (period {:.4f} R/v) and "
                  "decays at Lamb's rate 5 nu / a^2 = {:.4f} v/R. Case: a = 0.35 R, d0 = 0.1, Ca = 0.01, We = 1 (Oh "
                  "= 0.01), air/water ratios, l_d = 0.002, eps = {} dr (the default), t to 1.0 R/v (2.2 periods); "
                  "the fit is c + exp(-gamma t) (A cos omega t + B sin omega t) over the whole run.",
                  w, 2 * pi / w, g, GridParams{}.cahn));
  const double sigma_h = lattice_potential(GridParams{}.cahn).mean;  // the discrete planar interface's tension / sigma
  std::string rows;
  for (const OscRun* r : all)
    rows += fmt::format("n = {}, cfl = {}: omega {} , gamma / gamma_Lamb {:.2f}, volume {}, {} steps in {:.1f} s; ", r->n, r->cfl,
                        pc(r->fit.omega / w - 1), r->fit.gamma / g, pc(r->drift), r->steps, r->wall);
  ctx.we_got(rows);
  ctx.we_got(fmt::format(
      "At the solver's default time step (cfl = 0.25) the damping is {:.2f} x Lamb's rate on n = 32 and {:.2f} x on "
      "n = 24. The Cahn-Hilliard step linearizes the double well implicitly where it is convex and extrapolates the "
      "concave part's linearization from the step before, an O(dt^2) error. Left explicit, as up to commit 8a6782f, "
      "the concave part acted as an interfacial drag of order |f''| sigma dt / (We rho a eps^2), which at a fixed "
      "cfl grows under refinement (dt ~ h^1.5, eps ~ h): 1.57 x Lamb's rate on n = 32, and 1.67 / 1.44 / 1.32 x at "
      "cfl 0.25 / 0.125 / 0.0625 on n = 24 (that report); with a constant s = 2 and eps = dr, 6.6 x on n = 32. "
      "At the default width the damping keeps falling under refinement, below Lamb's rate: 0.77 / 0.69 x on n = "
      "48 / 64 (probed; 0.768 at cfl 0.25 and 0.125 on n = 48, so not a time error): on n = 32 the series crosses "
      "Lamb's rate, it has not converged there. Why: the sharp-interface regime below, where eps > 4 l_d (eps / l_d "
      "= {:.0f} / {:.0f} on n = 24 / 32) the damping is not the viscosity's alone. So Lamb's rate is checked only "
      "in that regime (l_d = eps / 4, below); these rates, as the smaller l_d's and the eps = 2 dr series' below, "
      "are reported, not checked against it. Until commit 1c9adbe they were checked, the n = 24 one failing at 1.21 x "
      "(tolerance 1.155) and the others passing. What remains of the time error is first order and small: the "
      "damping changes by {:+.4f}, then {:+.4f} "
      "(in units of Lamb's rate) from cfl {} to {} to {} on n = 24, observed order {:.2f}, and its extrapolation to "
      "dt -> 0 is {:.2f} x Lamb's rate; the rest of the excess on n = 24 is the Cahn-Hilliard diffusion's (the "
      "mobility study below). (Fully implicit, s = f'', the step is not robust: the CLI's 16 x 11 test bridge "
      "ruptured within its first 20 steps, probed before.) The frequency extrapolated to dt -> "
      "0 is {} off Rayleigh's on n = 24, and {} on n = 32 at the default step: {:.2f} and {:.2f} times eps / a. The "
      "error is about first order in eps / a (so is the eps = 2 dr series below; probed outside the report at the "
      "default width and l_d on n = 48 / 64 it is -6.38 / -5.17 %, -0.71 / -0.77 times eps / a, close to 1.4 % + "
      "0.56 eps / a over n = 32..64 (-3.83 % on n = 96 with the concave part explicit, the report at 8a6782f): a part "
      "that does not fall with eps once M eps is held, of "
      "which the discrete planar interface's own tension, sigma_h = {:.4f} sigma at eps = {} dr (dyn-interface-"
      "pinning), gives {:.2f} % through omega ~ sigma^(1/2) and the finite amplitude about 0.6 % (0.9153 at d0 = "
      "0.05 against 0.9108 at 0.1 on n = 32, probed: 0.45 %, times 4 / 3 for the O(d0^2) shift from d0 = 0); and l_d "
      "-> 0 gave no limit, the frozen interface "
      "growing unstable on n >= 64). The interface is thick for this drop (a = {:.1f} eps on n = 32), and the "
      "continuum model linearized (below) puts the error in the model, not the grid. With eps = dr the frequency was "
      "5.7 % low on n = 32 (the report at commit "
      "85144f9), where the lattice potential (dyn-interface-pinning) made its own error. The sharp volume changes by "
      "{} over the run on n = 32, held by the volume constraint, which puts back {} of the liquid (mobility {:.1e} "
      "on n = 32 at this Ca: the Cahn-Hilliard step dissolves the drop slowly into the gas). Without the constraint "
      "the drop shrank by 1.0 % and omega ~ a^(-3/2) rose by 0.5 % (12.94 on n = 32 in the report at commit "
      "8d81d20): that shrinkage had hidden part of the frequency error.",
      grids[1].fit.gamma / g, sweep[0].fit.gamma / g, eps_default(24) / kDiffusion, eps_default(32) / kDiffusion,
      (s2.fit.gamma - s1.fit.gamma) / g, (s3.fit.gamma - s2.fit.gamma) / g, s1.cfl, s2.cfl, s3.cfl, order, g0 / g,
      pc(w0 / w - 1), pc(grids[1].fit.omega / w - 1), (w0 / w - 1) / eps_a(24),
      (grids[1].fit.omega / w - 1) / eps_a(32), sigma_h, GridParams{}.cahn, 100 * (1.0 - std::sqrt(sigma_h)),
      1.0 / eps_a(32), pc(grids[1].drift), pc(grids[1].put_back), grids[1].mobility));

  continuum_model(ctx, w0 / w, grids[1].fit.omega / w);
  ctx.check_close("observed order of the time-step error in the damping", 1.0, order, {0.3, 0.0},
                  "the projection / Cahn-Hilliard splitting is first order in dt");
  ctx.check_close("sharp volume kept, n = 32, t = 1", 0.0, grids[1].drift, {0.005, 0.0},
                  "issue 6: volume drift under 0.5 % (held by the volume constraint, which put back " + pc(grids[1].put_back) + ")");
  mobility_effect(ctx, t_end, cfls, sweep[0], g0);
  sharp_interface_regime(ctx, t_end, grids[1]);
  resolved_interface(ctx, t_end);
}

const SceneInfo kInfo{"dyn-oscillating-drop",
                      "Dynamic bridge ladder 2: oscillating drop, Rayleigh frequency and Lamb damping",
                      "issue 6 ladder rung 2 (verification; solver for thesis 4.5)", "2"};
WP_REGISTER_SCENE(kInfo, run);
}  // namespace

// Ladder rung 3 of the dynamic bridge (issue 6): the capillary (Rayleigh-Plateau) instability of a
// liquid thread, its growth rate against Rayleigh's inviscid rate (with the outer gas) and
// Chandrasekhar's exact viscous rate, for k a = 0.4, 0.7, 0.9, two grids and two interface widths.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "framework/grid.hpp"
#include "framework/scene.hpp"
#include "rupture/dynamic/capillary_references.hpp"
#include "rupture/dynamic/discrete_interface_tension.hpp"
#include "scenes/dynamic_ladder.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::ladder;
using namespace wp::rupture::dynamic;
using wp::core::pi;

constexpr double kRadius = 0.2, kAmplitude = 0.02;  // r = a (1 + d sin(k z)), half a wavelength between mirrors
constexpr double kCa = 0.01, kWe = 1.0, kDiffusion = 0.002;
constexpr double kStop = 6.0;  // run until the amplitude is this many times its start

struct ThreadRun {
  double ka = 0.0, cahn = 1.0;
  int nr = 0, nz = 0;
  double rate_rest = 0.0;  // fit of c1 exp(s t) + c2 exp(-s t) up to 5 x the start
  double rate_log = 0.0;   // slope of ln(amplitude) between 1.5 x and 5 x the start
  bool grew = false;       // reached 5 x its start before t_max
  double rupture_time = std::nan(""), rupture_z = 0.0;  // when ruptured() first holds (if asked for)
  double wall = 0.0;
  long steps = 0;
  std::vector<double> t, amp;
};


double viscous_rate(double ka) { return viscous_thread_growth_rate(ka, kRadius, kWe, kCa, 1.0); }
double inviscid_rate(double ka) {
  return rayleigh_plateau_growth_rate(ka, kRadius, kWe, kWe * FlowParams{}.density_ratio, 1.0);
}

// The time for d0 cosh(s t) to reach 1 (the linear estimate of the break-up time).
double linear_breakup_time(double ka) { return std::acosh(1.0 / kAmplitude) / viscous_rate(ka); }

// Runs until the amplitude reaches kStop x its start, or t = horizon / s (s: Chandrasekhar's rate);
// then, if `to_rupture`, on until DynamicBridge::ruptured() or twice the linear break-up time.
ThreadRun run_thread(double ka, int nr, double cahn, double horizon = 3.0, bool to_rupture = false) {
  const double k = ka / kRadius, gap = pi / k, r_out = 3.0 * kRadius;
  const int nz = static_cast<int>(std::lround(nr * gap / r_out));  // dz = dr
  FlowCase c = mirror_box(gap, r_out, nr, nz, liquid_thread(kRadius, kAmplitude, k));
  c.flow.ca = kCa;
  c.flow.we = kWe;
  c.flow.diffusion_length = kDiffusion;
  c.grid.cahn = cahn;
  const double s_ref = viscous_rate(ka), t_max = horizon / s_ref, every = 0.005 / s_ref;
  const auto t0 = std::chrono::steady_clock::now();
  DynamicBridge b(c);
  ThreadRun r;
  r.ka = ka;
  r.cahn = cahn;
  r.nr = nr;
  r.nz = nz;
  double next = 0.0;
  for (;;) {
    if (b.state().time >= next) {
      const FlowSnapshot s = b.snapshot();
      // crest on the upper plane minus neck on the lower one, over 2 a: the amplitude d
      r.t.push_back(s.state.time);
      r.amp.push_back((row_crossing(s, nz - 1) - row_crossing(s, 0)) / (2.0 * kRadius));
      next += every;
      if (r.amp.back() >= kStop * r.amp.front() || s.state.time >= t_max) break;
    }
    b.step();
  }
  while (to_rupture && !b.ruptured() && b.state().time < 2.0 * linear_breakup_time(ka)) b.step();
  if (to_rupture && b.ruptured()) r.rupture_time = b.state().time, r.rupture_z = b.state().neck_z;
  const double a0 = r.amp.front();
  r.grew = r.amp.back() >= 5.0 * a0;
  std::vector<double> tw, aw;
  for (std::size_t i = 0; i < r.t.size() && r.amp[i] <= 5.0 * a0; ++i) tw.push_back(r.t[i]), aw.push_back(r.amp[i]);
  r.rate_rest = fit_growth_from_rest(tw, aw, 0.0, 3.0 * s_ref);
  r.rate_log = log_slope(r.t, r.amp, 1.5 * a0, 5.0 * a0);
  r.steps = b.state().step;
  r.wall = seconds_since(t0);
  return r;
}

std::string name(const ThreadRun& r) { return fmt::format("ka{}-n{}-cahn{}", r.ka, r.nr, r.cahn); }

void run(SceneContext& ctx) {
  // the default interface width first, then eps = dr (over t = 2 / s: cosh(2) = 3.8 if it grows)
  const double w0 = GridParams{}.cahn;
  std::vector<ThreadRun> runs{run_thread(0.7, 24, w0), run_thread(0.7, 24, 1.0, 2.0),
                              run_thread(0.7, 24, 2.0, 3.0, true), run_thread(0.9, 24, 2.0)};
  if (ctx.full()) {
    runs.push_back(run_thread(0.4, 24, 2.0));
    for (double ka : {0.4, 0.7, 0.9}) runs.push_back(run_thread(ka, 32, 2.0));
    runs.push_back(run_thread(0.7, 48, 2.0));
    runs.push_back(run_thread(0.7, 32, 1.0, 2.0));
  }
  std::vector<double> cka, cnr, ccahn, crest, clog, cvisc, cinv, cwall, csteps;
  for (const auto& r : runs) {
    std::vector<double> ratio;
    for (double a : r.amp) ratio.push_back(a / r.amp.front());
    ctx.write_csv("series-" + name(r) + ".csv", {{"t (R/v)", r.t}, {"d / d0 (-)", ratio}});
    cka.push_back(r.ka), cnr.push_back(r.nr), ccahn.push_back(r.cahn), crest.push_back(r.rate_rest), clog.push_back(r.rate_log);
    cvisc.push_back(viscous_rate(r.ka)), cinv.push_back(inviscid_rate(r.ka)), cwall.push_back(r.wall);
    csteps.push_back(static_cast<double>(r.steps));
  }
  ctx.write_csv("rates.csv", {{"k a (-)", cka},
                              {"nr (cells over 3 a)", cnr},
                              {"eps / dr (-)", ccahn},
                              {"growth rate fit from rest (v/R)", crest},
                              {"growth rate log slope 1.5-5 d0 (v/R)", clog},
                              {"Chandrasekhar viscous (v/R)", cvisc},
                              {"Rayleigh inviscid with gas (v/R)", cinv},
                              {"steps (-)", csteps},
                              {"wall time (s)", cwall}});
  const auto ka = lin_space(0.05, 0.999, 60);
  std::vector<double> sv, si;
  for (double x : ka) sv.push_back(viscous_rate(x)), si.push_back(inviscid_rate(x));
  ctx.write_csv("dispersion.csv", {{"k a (-)", ka}, {"Chandrasekhar viscous (v/R)", sv}, {"Rayleigh inviscid with gas (v/R)", si}});
  std::vector<double> dka, drate;
  for (const auto& r : runs)
    if (r.nr == 24 && r.cahn == 2.0) dka.push_back(r.ka), drate.push_back(r.rate_rest);
  ctx.write_csv("dispersion-measured.csv", {{"k a (-)", dka}, {"growth rate (v/R)", drate}});

  ctx.figure({"dispersion.png", "Rayleigh-Plateau growth rate (a = 0.2 R, Oh = 0.022)", "k a", "growth rate (v / R)", false, false,
              {{"Chandrasekhar, viscous thread in vacuum", "dispersion.csv", "k a (-)", "Chandrasekhar viscous (v/R)", "line"},
               {"Rayleigh, inviscid, with the gas", "dispersion.csv", "k a (-)", "Rayleigh inviscid with gas (v/R)", "dashed"},
               {"solver, nr = 24, eps = 2 dr", "dispersion-measured.csv", "k a (-)", "growth rate (v/R)", "points"}}});
  Figure growth{"amplitude.png", "Rayleigh-Plateau, k a = 0.7: amplitude growth", "t (R/v)", "d / d0", false, false, {}};
  for (const auto& r : runs)
    if (r.ka == 0.7)
      growth.series.push_back({fmt::format("nr = {}, eps = {} dr", r.nr, r.cahn), "series-" + name(r) + ".csv", "t (R/v)", "d / d0 (-)", "line"});
  ctx.figure(growth);

  ctx.thesis_states(fmt::format(
      "Issue 6, ladder rung 3: a liquid thread r = a (1 + d sin(k z)) is unstable for k a < 1; from rest the mode "
      "grows as cosh(s t) with Rayleigh's inviscid rate (with the gas, {:.4f} v/R at k a = 0.7) or, for the viscous "
      "liquid, the root of Chandrasekhar's exact dispersion relation ({:.4f} v/R). Case: a = 0.2 R, d0 = 0.02, half "
      "a wavelength between two mirror planes, r_out = 3 a, Ca = 0.01, We = 1 (Oh = Ca / sqrt(We a) = 0.022), "
      "air/water ratios, l_d = 0.002, dz = dr.",
      inviscid_rate(0.7), viscous_rate(0.7)));
  std::string rows;
  for (const auto& r : runs)
    rows += fmt::format("k a = {}, nr = {}, eps = {} dr: {} (fit from rest {:.3f}, log slope {:.3f} v/R, {} steps, {:.1f} s); ", r.ka,
                        r.nr, r.cahn, r.grew ? pc(r.rate_rest / viscous_rate(r.ka) - 1) + " vs Chandrasekhar" : "did not grow",
                        r.rate_rest, r.rate_log, r.steps, r.wall);
  ctx.we_got(rows);
  const ThreadRun &def = runs[0], &pinned = runs[1];
  const double pinned_peak = *std::max_element(pinned.amp.begin(), pinned.amp.end()) / pinned.amp.front();
  ctx.we_got(fmt::format(
      "With eps = dr the thread does not break up at nr = 24 (8 cells across a): its amplitude peaks at {:.2f} d0 "
      "and ends at {:.2f} d0 (amplitude.png), as if the mode were stable. The driving pressure difference 2 d0 (1 - "
      "(k a)^2) sigma / a = {:.2f} sigma/R is smaller than the lattice potential's pressure error at eps = dr "
      "(dyn-interface-pinning: up to 2 pi A a / dr = {:.2f} sigma/R here), so the grid pins the interface. At the "
      "default eps = {} dr the thread grows ({}), and with eps = 2 dr too. The log slope between 1.5 and 5 d0 is "
      "lower than the fit from rest because from rest the decaying mode is still present early on (cosh, not exp).",
      pinned_peak, pinned.amp.back() / pinned.amp.front(), 2 * kAmplitude * (1 - 0.49) / kRadius,
      2 * pi * lattice_potential(1.0).half_amplitude * (pinned.nr / 3.0) / kRadius, w0,  // a / dr = nr / 3
      def.grew ? pc(def.rate_rest / viscous_rate(def.ka) - 1) + " against Chandrasekhar"
               : std::string("it did not grow")));

  const std::string why = "growth rate ~ sigma^(1/2): half the O(eps / a) diffuse-interface error of the capillary pressure, "
                          "plus the O(d^2) nonlinear part at the end of the fit window (d = 5 d0 = 0.1)";
  const ThreadRun& broke = runs[2];
  ctx.we_got(fmt::format(
      "Pinch-off (k a = 0.7, nr = 24, eps = 2 dr): DynamicBridge::ruptured() first holds at t = {:.3f} R/v, the neck "
      "then at z = {:.3f} R, off the mirror plane z = {:.3f} where the linear neck sits: the thread breaks on both "
      "sides of a satellite drop on that plane. Linear growth alone would take d0 cosh(s t) to 1 at t = {:.3f}. "
      "ruptured() looks for liquid-gas-liquid up the axis with the column mirrored at symmetry planes, so a break on "
      "a mirror plane counts as well.",
      broke.rupture_time, broke.rupture_z, -pi * kRadius / (2 * 0.7), linear_breakup_time(0.7)));
  ctx.check_true("the thread pinches off, k a = 0.7, nr = 24, eps = 2 dr", "ruptured() before twice the linear break-up time",
                 std::isnan(broke.rupture_time) ? std::string("no") : fmt::format("t = {:.3f} (linear {:.3f})", broke.rupture_time, linear_breakup_time(0.7)),
                 !std::isnan(broke.rupture_time), "issue 6: the bridge must be able to pinch off");
  const double peak = *std::max_element(def.amp.begin(), def.amp.end()) / def.amp.front();
  ctx.check_true(fmt::format("the thread is unstable at k a = 0.7, nr = 24, eps = {} dr (default)", w0),
                 "amplitude reaches 5 d0 by t = 3 / s",
                 fmt::format("at most {:.3f} d0 up to t = {:.3f}", peak, def.t.back()), def.grew,
                 "Rayleigh: every k a < 1 grows (as cosh(s t) from rest: 10 d0 at t = 3 / s)");
  for (const auto& r : runs)
    if (r.cahn > 1.0) {
      const double eps_a = r.cahn * 3.0 / r.nr;  // eps / a = cahn dr / a with dr = 3 a / nr
      ctx.check_close(fmt::format("growth rate, k a = {}, nr = {}, eps = {} dr", r.ka, r.nr, r.cahn),
                      viscous_rate(r.ka), r.rate_rest, {0.0, 0.5 * eps_a + 0.01},
                      why + fmt::format(" (eps / a = {:.3f})", eps_a));
    }
}

const SceneInfo kInfo{"dyn-rayleigh-plateau",
                      "Dynamic bridge ladder 3: Rayleigh-Plateau growth rate of a liquid thread",
                      "issue 6 ladder rung 3 (verification; solver for thesis 4.5)", "3"};
WP_REGISTER_SCENE(kInfo, run);
}  // namespace

// Figs. 4-10 and 4-11: the bridge's evolution to rupture without gravity and with gravity pointing
// to the right-hand sphere j (4.5.4.1), as meridians (phi = 0) at chosen separations. The thesis's
// conditions are Table 4-1's (V = 0.1, theta = 30 deg, water on R = 1 mm spheres); we run its base
// case at Ca = 1e-3 with inertia negligible (We = 0.01, see dynamic_ladder.hpp), and with gravity at
// Table 4-1's own Bond number, rho g R^2 / sigma of water at R = 1 mm (thesis::water_bond). The
// figures are not digitized.
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "framework/scene.hpp"
#include "rupture/dynamic/dynamic_bridge.hpp"
#include "rupture/young_laplace_bridge.hpp"
#include "scenes/dynamic_ladder.hpp"
#include "scenes/rupture_common.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::rupture_scenes;
using namespace wp::rupture;
namespace dyn = wp::rupture::dynamic;

// The meridian phi = 0 along each grid row, going out from the axis (NaN where the axis cell is gas).
struct Meridian {
  std::vector<double> z, r;
};
Meridian meridian(const dyn::FlowSnapshot& s) {
  Meridian m;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  for (int j = 0; j < s.nz; ++j) {
    const auto p = s.phi[static_cast<std::size_t>(j * s.nr)] > 0.0 ? ladder::row_crossing_point(s, j) : std::nullopt;
    m.z.push_back(p ? p->second : nan), m.r.push_back(p ? p->first : nan);
  }
  return m;
}

struct Evolution {
  dyn::DynamicRupture r;
  double s0 = 0.0;
  std::vector<double> separations, necks;  // of the snapshots, the last one before rupture included
};

Evolution evolve(double bond, int nr, SceneContext& ctx, const std::string& tag, Figure& fig) {
  const double s_qs = YoungLaplaceBridge(angles(0.1, 30, 30, bond)).rupture().rupture_distance;
  dyn::RuptureOptions opt;
  for (double frac : {0.8001, 0.85, 0.9, 0.95, 1.0}) opt.snapshot_separations.push_back(frac * s_qs);
  Evolution ev;
  ev.s0 = 0.8 * s_qs;  // where stretch_at starts
  ev.r = ladder::stretch_at(0.1, 30, 30, 1e-3, ladder::kInertiaFreeWe, bond, nr, s_qs, opt).r;
  std::vector<Column> cols;
  for (const auto& snap : ev.r.snapshots) {
    const Meridian m = meridian(snap);
    const double s = snap.state.separation;
    ev.separations.push_back(s), ev.necks.push_back(snap.state.neck_radius);
    const std::string zc = fmt::format("z S={:.4f} (R)", s), rc = fmt::format("r S={:.4f} (R)", s);
    cols.push_back({zc, m.z});
    cols.push_back({rc, m.r});
    fig.series.push_back({fmt::format("S = {:.3f}", s), tag + ".csv", zc, rc, "line"});
  }
  ctx.write_csv(tag + ".csv", cols);
  return ev;
}

void fig_4_10_11(SceneContext& ctx) {
  const int nr = ctx.full() ? 72 : 48;
  Figure f10{"fig4-10.png",
             "Bridge evolution without gravity (V = 0.1, theta = 30, Ca = 1e-3, We = 0.01)",
             "z / R",
             "r / R",
             false,
             false,
             {}};
  Figure f11{"fig4-11.png",
             fmt::format("Bridge evolution with gravity toward the right-hand sphere (Bo = {:.3f})",
                         dyn::thesis::water_bond()),
             "z / R",
             "r / R",
             false,
             false,
             {}};
  const Evolution none = evolve(0.0, nr, ctx, "fig4-10", f10);
  const Evolution grav = evolve(dyn::thesis::water_bond(), nr, ctx, "fig4-11", f11);
  ctx.figure(f10);
  ctx.figure(f11);
  const double tf_none = 1.0 - none.r.transfer_fraction, tf_grav = 1.0 - grav.r.transfer_fraction;  // on sphere j
  for (const auto* ev : {&none, &grav}) {
    const std::string which = ev == &none ? "without gravity" : "with gravity";
    ctx.check_true("the neck narrows at every snapshot up to rupture, " + which, "decreasing", f3_list(ev->necks),
                   decreasing(ev->necks),
                   "thesis 4.5.4.1 (Figs. 4-10, 4-11): the neck becomes narrower until the bridge breaks");
  }
  ctx.check_close("without gravity the liquid splits evenly", 0.5, tf_none, wp::core::Tolerance{0.02, 0.0},
                  "equal angles and spheres; 0.02 is the thesis's plotting precision of TF (Figs. 4-22..4-26)");
  ctx.check_true("with gravity toward the right-hand sphere more liquid stays on it",
                 "TF_j > 0.5 and > TF_j without gravity",
                 fmt::format("{:.3f} (without gravity {:.3f})", tf_grav, tf_none), tf_grav > 0.5 && tf_grav > tf_none,
                 "thesis 4.5.4.1 (Fig. 4-11): more liquid accumulates on the right-hand side particle");
  ctx.no_data("bridge shapes of Figs. 4-10 and 4-11", nullptr,
              "the figures are missing from the thesis text and not digitized");
  ctx.thesis_states(
      "As the particles move apart the bridge deforms and its neck narrows until the bridge can no longer "
      "withstand the elongation and breaks (Fig. 4-10: frames to t = 0.1344 'ms'); with gravity toward the "
      "right-hand particle more liquid accumulates on it (Fig. 4-11: frames to t = 0.1175) (4.5.4.1).");
  ctx.we_got(fmt::format(
      "On {} x {} cells from the Young-Laplace equilibrium at 0.8 of the quasi-static S*: without gravity S* = {:.4f} "
      "(travel S* - S0 = {:.4f} R), TF_j = {:.3f}, necks {} at S = {}; with Bo = {:.3f} toward sphere j S* = {:.4f} "
      "(travel {:.4f} R), TF_j = {:.3f}, necks {} at S = {}. The thesis's caption unit reads as s, not ms: at "
      "Table 4-1's 1 mm/s, 0.1344 ms would move the spheres 0.13 um; 0.1344 s moves them 0.134 R, which from S0 = 0.5 "
      "ends at Table 4-3's S* = 0.634 (a reading: the thesis does not state S0). This Bond number moves S* by {:+.4f} "
      "(Fig. 4-17 puts S* at its asymptote for Bo <= 0.1), so the captions' earlier last frame with gravity "
      "(t = 0.1175 against 0.1344) is not checked: Fig. 4-11's frames start at t = 0.015, from an unstated start.",
      nr, 2 * nr / 3, none.r.rupture_distance, none.r.rupture_distance - none.s0, tf_none, f3_list(none.necks),
      f3_list(none.separations), dyn::thesis::water_bond(), grav.r.rupture_distance, grav.r.rupture_distance - grav.s0,
      tf_grav, f3_list(grav.necks), f3_list(grav.separations), grav.r.rupture_distance - none.r.rupture_distance));
}

const SceneInfo kInfo{"fig4-10-11", "Bridge evolution to rupture, without and with gravity",
                      "Figs. 4-10, 4-11, 4.5.4.1"};
WP_REGISTER_SCENE(kInfo, fig_4_10_11);
}  // namespace

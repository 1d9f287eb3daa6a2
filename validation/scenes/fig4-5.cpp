// Fig. 4-5: simplified-model rupture distance vs volume at theta = 10 deg (Mazzone et al.), and
// the gravity explanation the thesis gives for the over-prediction, tested with the exact model.
#include "framework/scene.hpp"
#include "rupture/parabolic_bridge.hpp"
#include "rupture/young_laplace_bridge.hpp"
#include "scenes/rupture_common.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::rupture_scenes;
using namespace wp::rupture;

void run(SceneContext& ctx) {
  const auto V = lin_space(0.01, 0.3, ctx.full() ? 59 : 12);
  const double bond = 1.254;  // the Bond number of the thesis's Mazzone comparison (4.6.1)
  std::vector<double> par, ex, exg;
  for (double v : V) {
    par.push_back(ParabolicBridge(angles(v, 10, 10)).solve().rupture_distance);
    ex.push_back(YoungLaplaceBridge(angles(v, 10, 10)).rupture().rupture_distance);
    exg.push_back(YoungLaplaceBridge(angles(v, 10, 10, bond)).rupture().rupture_distance);
  }
  ctx.write_csv("fig4-5.csv", {{"V (-)", V}, {"S* parabolic (-)", par}, {"S* exact Bo 0 (-)", ex}, {"S* exact Bo 1.254 (-)", exg}});
  ctx.figure({"fig4-5.png", "Rupture distance at theta = 10 deg (Fig. 4-5)", "V = V_b / R^3", "S* = S_c / R", false, false,
              {{"parabolic", "fig4-5.csv", "V (-)", "S* parabolic (-)", "line"},
               {"exact, Bo = 0", "fig4-5.csv", "V (-)", "S* exact Bo 0 (-)", "dashed"},
               {"exact, Bo = 1.254 (gravity along the axis)", "fig4-5.csv", "V (-)", "S* exact Bo 1.254 (-)", "dotted"}}});
  ctx.thesis_states("The simplified model with theta = 10 deg over-predicts Mazzone et al.'s data; the thesis attributes "
                    "this to gravity, which reduces the rupture distance.");
  bool lower = true;
  for (std::size_t k = 0; k < V.size(); ++k) lower = lower && exg[k] < ex[k];
  ctx.check_true("gravity (Bo = 1.254) lowers the exact quasi-static S* at every V", "S*(Bo) < S*(0)", lower ? "yes" : "no",
                 lower, "the thesis's explanation of Fig. 4-5, tested with the exact model");
  ctx.no_data("agreement with Mazzone et al. [85]", "simplified model over-predicts",
              "the measured rupture distances of Mazzone et al. are not available to this project");
  const std::size_t last = V.size() - 1;
  ctx.we_got(fmt::format("At V = {}: parabolic {}, exact {} (Bo = 0), exact {} (Bo = 1.254): gravity lowers S* by {}, "
                         "while the parabolic model is {} above the exact model without gravity.",
                         f3(V[last]), f3(par[last]), f3(ex[last]), f3(exg[last]), pct(exg[last], ex[last]), pct(par[last], ex[last])));
}
const SceneInfo kInfo{"fig4-5", "Simplified-model rupture distance vs volume, theta 10 deg; effect of gravity", "Fig. 4-5, 4.4.3.1"};
WP_REGISTER_SCENE(kInfo, run);
}  // namespace

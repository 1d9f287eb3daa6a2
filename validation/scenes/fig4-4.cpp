// Fig. 4-4: simplified-model rupture distance vs volume for theta = 0, 10, 20 deg (Mason & Clark).
#include "framework/scene.hpp"
#include "rupture/parabolic_bridge.hpp"
#include "rupture/young_laplace_bridge.hpp"
#include "scenes/rupture_common.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::rupture_scenes;
using namespace wp::rupture;

void run(SceneContext& ctx) {
  const auto V = lin_space(0.01, 0.3, ctx.full() ? 59 : 15);
  std::vector<Column> cols{{"V (-)", V}};
  std::vector<std::vector<double>> s(3);
  std::vector<double> exact0;
  for (std::size_t a = 0; a < 3; ++a)
    for (double v : V) s[a].push_back(ParabolicBridge(angles(v, 10.0 * static_cast<double>(a), 10.0 * static_cast<double>(a))).solve().rupture_distance);
  for (double v : V) exact0.push_back(YoungLaplaceBridge(angles(v, 0, 0)).rupture().rupture_distance);
  Figure fig{"fig4-4.png", "Rupture distance, simplified model (Fig. 4-4)", "V = V_b / R^3", "S* = S_c / R", false, false, {}};
  for (std::size_t a = 0; a < 3; ++a) {
    const std::string col = fmt::format("S* parabolic theta {} deg (-)", 10 * a);
    cols.push_back({col, s[a]});
    fig.series.push_back({fmt::format("parabolic, theta = {} deg", 10 * a), "fig4-4.csv", "V (-)", col, "line"});
  }
  cols.push_back({"S* exact theta 0 deg (-)", exact0});
  fig.series.push_back({"exact Young-Laplace, theta = 0", "fig4-4.csv", "V (-)", "S* exact theta 0 deg (-)", "dashed"});
  ctx.write_csv("fig4-4.csv", cols);
  ctx.figure(fig);
  ctx.thesis_states("S* grows with V; with theta = 0 the simplified model underestimates Mason & Clark's measurements, "
                    "theta = 10 and 20 deg agree better.");
  bool ordered = true;
  for (std::size_t k = 0; k < V.size(); ++k) ordered = ordered && s[0][k] < s[1][k] && s[1][k] < s[2][k];
  ctx.check_true("S* increases with theta at every V", "S*(0) < S*(10) < S*(20 deg)", ordered ? "yes" : "no", ordered,
                 "ordering stated in 4.4.3.1");
  ctx.check_true("S* increases with V (theta = 0)", "increasing", increasing(s[0]) ? "yes" : "no", increasing(s[0]),
                 "trend stated in 4.4.3.2");
  ctx.no_data("agreement with Mason & Clark [114]", "theta = 0 under, 10-20 deg closer",
              "the measured rupture distances of Mason & Clark are not available to this project");
  ctx.we_got(fmt::format("Parabolic S* at V = 0.1: {} / {} / {} for theta = 0 / 10 / 20 deg; the exact quasi-static "
                         "Young-Laplace model at theta = 0 gives {} (parabolic {} relative to it).",
                         f3(s[0][3]), f3(s[1][3]), f3(s[2][3]), f3(exact0[3]), pct(s[0][3], exact0[3])));
}
const SceneInfo kInfo{"fig4-4", "Simplified-model rupture distance vs volume, theta 0/10/20 deg", "Fig. 4-4, 4.4.3.1"};
WP_REGISTER_SCENE(kInfo, run);
}  // namespace

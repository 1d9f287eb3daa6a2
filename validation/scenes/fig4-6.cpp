// Fig. 4-6: simplified-model rupture distance vs contact angle and volume.
#include "framework/scene.hpp"
#include "rupture/parabolic_bridge.hpp"
#include "scenes/rupture_common.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::rupture_scenes;
using namespace wp::rupture;

void run(SceneContext& ctx) {
  const auto theta = lin_space(0, 50, ctx.full() ? 51 : 11);
  const std::vector<double> volumes{0.01, 0.05, 0.1, 0.2, 0.3};
  std::vector<Column> cols{{"theta (deg)", theta}};
  Figure fig{"fig4-6.png", "Rupture distance vs contact angle, simplified model (Fig. 4-6)", "theta (deg)", "S* = S_c / R", false, false, {}};
  bool grows_theta = true, grows_v = true;
  std::vector<double> prev;
  for (double v : volumes) {
    std::vector<double> s;
    for (double t : theta) s.push_back(ParabolicBridge(angles(v, t, t)).solve().rupture_distance);
    grows_theta = grows_theta && increasing(s);
    for (std::size_t k = 0; k < prev.size(); ++k) grows_v = grows_v && s[k] > prev[k];
    prev = s;
    const std::string col = fmt::format("S* V {} (-)", v);
    cols.push_back({col, s});
    fig.series.push_back({fmt::format("V = {}", v), "fig4-6.csv", "theta (deg)", col, "line"});
  }
  ctx.write_csv("fig4-6.csv", cols);
  ctx.figure(fig);
  ctx.thesis_states("The rupture distance increases as the bridge volume and the contact angle increase (4.4.3.2).");
  ctx.check_true("S* increases with theta (each V)", "increasing", grows_theta ? "yes" : "no", grows_theta, "trend stated in 4.4.3.2");
  ctx.check_true("S* increases with V (each theta)", "increasing", grows_v ? "yes" : "no", grows_v, "trend stated in 4.4.3.2");
  ctx.we_got(fmt::format("At V = 0.3 the parabolic S* runs from {} (0 deg) to {} (50 deg).", f3(prev.front()), f3(prev.back())));
}
const SceneInfo kInfo{"fig4-6", "Simplified-model rupture distance vs contact angle and volume", "Fig. 4-6, 4.4.3.2"};
WP_REGISTER_SCENE(kInfo, run);
}  // namespace

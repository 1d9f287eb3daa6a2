// Section 4.6.2: the simplified model's rupture distances 0.65, 0.76, 0.78 for the three cases.
#include "framework/scene.hpp"
#include "rupture/correlations.hpp"
#include "rupture/parabolic_bridge.hpp"
#include "rupture/young_laplace_bridge.hpp"
#include "scenes/rupture_common.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::rupture_scenes;
using namespace wp::rupture;

void run(SceneContext& ctx) {
  const double stated[3] = {0.65, 0.76, 0.78};
  const auto cases = thesis::cases_4_6_2();
  std::vector<double> idx, par, ex, wil, st;
  std::string got;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& p = cases[k];
    const double s = ParabolicBridge(p).solve().rupture_distance;
    const double e = YoungLaplaceBridge(p).rupture().rupture_distance;
    const double w = willett_rupture_distance(p.volume, p.contact_angle_i);
    idx.push_back(static_cast<double>(k + 1));
    par.push_back(s), ex.push_back(e), wil.push_back(w), st.push_back(stated[k]);
    ctx.check_close(fmt::format("case {} (V = {}, theta = {:.0f} deg) parabolic S*", k + 1, p.volume,
                                p.contact_angle_i * 180 / wp::core::pi),
                    stated[k], s, wp::core::Tolerance{0.005, 0.0}, "the thesis prints two decimals");
    got += fmt::format("case {}: parabolic {:.4f} ({} vs stated), exact {:.4f}, Willett {:.4f}; ", k + 1, s, pct(s, stated[k]), e, w);
  }
  ctx.write_csv("values-4-6-2.csv", {{"case (-)", idx}, {"stated (-)", st}, {"parabolic (-)", par}, {"exact (-)", ex}, {"Willett (-)", wil}});
  ctx.thesis_states("Simplified-model rupture distances 0.65, 0.76 and 0.78 for (V, theta) = (0.1, 30), (0.2, 20), (0.3, 10 deg).");
  ctx.we_got(got + "Reading used (EQUATIONS.md): 4-4..4-9 as printed, the closure 4-12 with droplet areas 2 pi u T = "
             "pi (T^2 + y^2) from 4-13/4-14, the liquid split at the parabola's vertex. The root is unique over a wide range "
             "of starts (test RuptureParabolic.StartValuesFarFromTheRoot), so the differences are not a second root, and a "
             "separate Python/scipy implementation of the same reading (written while developing this scene) gave the same "
             "three values to 4 decimals; readings without the cap volumes in 4-9 or in 4-14 give 0.77/1.01/1.25 and "
             "0.50/0.50/0.41, far off. "
             "case 3 matches, cases 1 and 2 come out 1-2 % low. The thesis does not give its Matlab tolerances or the "
             "exact closure it coded; we did not tune the model.");
}
const SceneInfo kInfo{"values-4-6-2", "Simplified-model S* for the three cases of 4.6.2", "Section 4.6.2"};
WP_REGISTER_SCENE(kInfo, run);
}  // namespace

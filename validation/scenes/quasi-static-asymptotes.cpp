// Figs. 4-15..4-17: the quasi-static asymptotes of the thesis's Navier-Stokes (VOF) rupture
// distances against the exact quasi-static Young-Laplace model and the parabolic model.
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
  // (lowest, highest) of the three asymptotes quoted in 4.6.2 (Figs. 4-15, 4-16, 4-17).
  const double lo[3] = {0.62, 0.80, 0.87}, hi[3] = {0.64, 0.83, 0.90};
  const auto cases = thesis::cases_4_6_2();
  std::vector<double> idx, ex, par, nlo, nhi;
  std::string got;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto r = YoungLaplaceBridge(cases[k]).rupture();
    const double s = ParabolicBridge(cases[k]).solve().rupture_distance;
    idx.push_back(static_cast<double>(k + 1)), ex.push_back(r.rupture_distance), par.push_back(s);
    nlo.push_back(lo[k]), nhi.push_back(hi[k]);
    const double mid = 0.5 * (lo[k] + hi[k]);
    ctx.check_close(fmt::format("case {}: exact quasi-static S* vs NS asymptotes {}..{}", k + 1, lo[k], hi[k]), mid,
                    r.rupture_distance, wp::core::Tolerance{0.5 * (hi[k] - lo[k]) + 0.01 * mid, 0.0},
                    "the spread of the thesis's three asymptotes plus its 1 % grid error (Table 4-3)");
    got += fmt::format("case {}: exact {:.4f} ({}, loss of stability at a {}), NS {}..{} ({} from their middle), "
                       "parabolic {:.4f}; ",
                       k + 1, r.rupture_distance, "quasi-static", r.kind, lo[k], hi[k], pct(r.rupture_distance, 0.5 * (lo[k] + hi[k])), s);
  }
  // Tables 4-5 and 4-6 (medium grid, Ca = 1e-3, the edge of the thesis's quasi-static zone):
  // cases 5 and 6, V = 0.1, theta 30/40 and 30/50, TF of the right particle (larger angle).
  const struct {
    double tj, s, tf;
  } ns[2] = {{40.0, 0.596, 0.160}, {50.0, 0.560, 0.049}};
  for (const auto& c : ns) {
    const auto r = YoungLaplaceBridge(angles(0.1, 30, c.tj)).rupture();
    ctx.check_close(fmt::format("theta 30/{:.0f}: NS S* at Ca = 1e-3 vs exact quasi-static", c.tj), r.rupture_distance, c.s,
                    wp::core::Tolerance{0.0, 0.05}, "the thesis: within 5 % of the quasi-static value up to Ca = 1e-3 (4.6.2)");
    const double qs_tf = 1.0 - r.transfer_fraction;
    got += fmt::format("theta 30/{:.0f} (Tables 4-5/4-6, Ca = 1e-3): NS S* {} and TF_j {} against exact quasi-static {:.3f} "
                       "and {:.3f} (the NS split is {} the quasi-static one, whereas the thesis finds that higher Ca evens the split towards 0.5); ",
                       c.tj, c.s, c.tf, r.rupture_distance, qs_tf, c.tf < qs_tf ? "more uneven than" : "closer to 0.5 than");
  }
  ctx.write_csv("quasi-static-asymptotes.csv", {{"case (-)", idx}, {"exact (-)", ex}, {"parabolic (-)", par},
                                                {"NS lowest (-)", nlo}, {"NS highest (-)", nhi}});
  ctx.thesis_states("Tables 4-5/4-6 (Ca = 1e-3, medium grid): case 5 (30/40 deg) S* = 0.596, TF = 0.160; case 6 (30/50) "
                    "S* = 0.560, TF = 0.049 (right particle).");
  ctx.thesis_states("Navier-Stokes rupture distances approach 0.64/0.83/0.90 (We <= 1e-4), 0.62/0.80/0.87 (Ca <= 1e-4) and "
                    "0.64/0.83/0.90 (Bo <= 0.1) for cases 1-3, 'fairly close' to the simplified model's 0.65/0.76/0.78.");
  ctx.we_got(got + "Where the checks fail, the NS values lie above the exact quasi-static rupture distance by the "
             "percentages above, while the exact model agrees with Willett et al.'s (2000) correlation of exact bridges "
             "(scene fig4-7). Reading: there the thesis's larger-volume 'asymptotes' still carry "
             "dynamic (Ca = 1e-3 or 1e-4 is not yet quasi-static for these volumes) or VOF-resolution effects; the "
             "parabolic model is closer to the exact limit than the NS runs there.");
}
const SceneInfo kInfo{"quasi-static-asymptotes", "Quasi-static limit of Figs. 4-15..4-17: exact model vs NS asymptotes", "Figs. 4-15..4-17, 4.6.2"};
WP_REGISTER_SCENE(kInfo, run);
}  // namespace

// Fig. 4-7: simplified model against Lian (4-15) and Mikami (4-16), with Willett and the exact model.
#include <algorithm>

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
  const auto V = lin_space(0.01, 0.3, ctx.full() ? 59 : 12);
  std::vector<std::string> failures;
  std::string got;
  for (double deg : {10.0, 30.0}) {
    const double th = wp::core::deg_to_rad(deg);
    std::vector<double> par, lian, mik, wil, ex;
    double worst = 0.0, worst_v = 0.0, worst_ex = 0.0;
    for (double v : V) {
      par.push_back(ParabolicBridge(angles(v, deg, deg)).solve().rupture_distance);
      lian.push_back(lian_rupture_distance(v, th));
      mik.push_back(mikami_rupture_distance(v, th));
      wil.push_back(willett_rupture_distance(v, th));
      const auto r = try_exact(angles(v, deg, deg), failures);
      ex.push_back(r ? r->rupture_distance : missing);
      const double d = std::max(std::abs(par.back() / lian.back() - 1), std::abs(par.back() / mik.back() - 1));
      if (d > worst) worst = d, worst_v = v;
      if (r) worst_ex = std::max(worst_ex, std::abs(ex.back() / wil.back() - 1));
    }
    const std::string file = fmt::format("fig4-7-theta{}.csv", deg);
    ctx.write_csv(file, {{"V (-)", V}, {"parabolic (-)", par}, {"Lian 4-15 (-)", lian}, {"Mikami 4-16 (-)", mik},
                         {"Willett 2000 (-)", wil}, {"exact (-)", ex}});
    ctx.figure({fmt::format("fig4-7-theta{}.png", deg), fmt::format("Rupture distance, theta = {} deg (Fig. 4-7)", deg),
                "V = V_b / R^3", "S* = S_c / R", false, false,
                {{"parabolic (simplified)", file, "V (-)", "parabolic (-)", "line"},
                 {"Lian (4-15)", file, "V (-)", "Lian 4-15 (-)", "dashed"},
                 {"Mikami (4-16)", file, "V (-)", "Mikami 4-16 (-)", "dashed"},
                 {"Willett (2000)", file, "V (-)", "Willett 2000 (-)", "dotted"},
                 {"exact Young-Laplace", file, "V (-)", "exact (-)", "points"}}});
    ctx.check_true(fmt::format("parabolic within 10 % of Lian and Mikami, theta = {} deg", deg), "<= 10 %",
                   fmt::format("{:.1f} % (worst, at V = {:.3g})", 100 * worst, worst_v), worst <= 0.10,
                   "'good agreement' read as the 10 % by which the published correlations differ among themselves");
    got += fmt::format("theta = {} deg: exact model within {:.1f} % of Willett (2000) at worst. ", deg, 100 * worst_ex);
  }
  ctx.thesis_states("The simplified model agrees well with the expressions of Lian et al. (4-15) and Mikami et al. (4-16).");
  ctx.check_true("exact model solved at every point", "all points", join(failures), failures.empty(),
                 "a continuation failure is a defect of our exact solver, reported rather than hidden");
  ctx.we_got(got + "See the checks: the worst relative difference of the parabolic model from the two correlations, and of our "
             "exact Young-Laplace model from Willett et al.'s (2000) correlation, over V = 0.01..0.3.");
}
const SceneInfo kInfo{"fig4-7", "Simplified model vs Lian, Mikami (and Willett, exact)", "Fig. 4-7, 4.4.3.2"};
WP_REGISTER_SCENE(kInfo, run);
}  // namespace

// Figs. 4-21 and 4-24: quasi-static S* and transfer fraction vs theta_j (5..60 deg), theta_i = 30,
// V = 0.01 and 0.03 (Table 4-4 cases 1-2): exact model and parabolic model.
#include <algorithm>
#include <cmath>

#include "framework/scene.hpp"
#include "rupture/parabolic_bridge.hpp"
#include "rupture/young_laplace_bridge.hpp"
#include "scenes/rupture_common.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::rupture_scenes;
using namespace wp::rupture;

void run(SceneContext& ctx) {
  const auto tj = lin_space(5, 60, ctx.full() ? 56 : 12);
  Figure fs{"fig4-21.png", "Quasi-static rupture distance vs theta_j, theta_i = 30 deg (Fig. 4-21)", "theta_j (deg)", "S* = S_c / R", false, false, {}};
  Figure ft{"fig4-24.png", "Quasi-static liquid on particle j vs theta_j, theta_i = 30 deg (Fig. 4-24)", "theta_j (deg)", "TF_j = V_j / V", false, false, {}};
  std::string got;
  std::vector<std::string> failures;
  for (double V : {0.01, 0.03}) {
    std::vector<double> se, te, sp, tp;
    for (double t : tj) {
      const auto r = try_exact(angles(V, 30, t), failures);
      const auto q = ParabolicBridge(angles(V, 30, t)).solve();
      se.push_back(r ? r->rupture_distance : missing), te.push_back(r ? 1.0 - r->transfer_fraction : missing);
      sp.push_back(q.rupture_distance), tp.push_back(1.0 - q.transfer_fraction);
    }
    const std::string file = fmt::format("fig4-21-24-V{}.csv", V);
    ctx.write_csv(file, {{"theta_j (deg)", tj}, {"S* exact (-)", se}, {"TF_j exact (-)", te}, {"S* parabolic (-)", sp}, {"TF_j parabolic (-)", tp}});
    fs.series.push_back({fmt::format("exact, V = {}", V), file, "theta_j (deg)", "S* exact (-)", "line"});
    fs.series.push_back({fmt::format("parabolic, V = {}", V), file, "theta_j (deg)", "S* parabolic (-)", "dashed"});
    ft.series.push_back({fmt::format("exact, V = {}", V), file, "theta_j (deg)", "TF_j exact (-)", "line"});
    ft.series.push_back({fmt::format("parabolic, V = {}", V), file, "theta_j (deg)", "TF_j parabolic (-)", "dashed"});
    const auto imax = static_cast<std::size_t>(std::max_element(se.begin(), se.end()) - se.begin());
    ctx.check_true(fmt::format("V = {}: exact S* largest at equal angles", V), "argmax theta_j = 30 deg (grid 5 deg)",
                   fmt::format("{:.0f} deg", tj[imax]), std::abs(tj[imax] - 30.0) <= 2.5, "stated in 4.8.3.1 for Fig. 4-21");
    bool side = true;
    std::size_t k30 = 0;
    for (std::size_t k = 0; k < tj.size(); ++k) {
      if (tj[k] < 30 - 1e-9) side = side && te[k] > 0.5;
      if (tj[k] > 30 + 1e-9) side = side && te[k] < 0.5;
      if (std::abs(tj[k] - 30) < 1e-9) k30 = k;
    }
    ctx.check_true(fmt::format("V = {}: more liquid to the smaller contact angle", V), "TF_j > 0.5 for theta_j < 30, < 0.5 above",
                   side ? "yes" : "no", side, "stated in 4.8.3.2 for Fig. 4-24");
    ctx.check_close(fmt::format("V = {}: TF = 0.5 at equal angles", V), 0.5, te[k30], wp::core::Tolerance{1e-12, 0},
                    "exact by symmetry");
    double dS = 0, dT = 0, atS = 0, atT = 0;
    for (std::size_t k = 0; k < tj.size(); ++k) {
      if (std::abs(sp[k] / se[k] - 1) > dS) dS = std::abs(sp[k] / se[k] - 1), atS = tj[k];
      if (std::abs(tp[k] - te[k]) > dT) dT = std::abs(tp[k] - te[k]), atT = tj[k];
    }
    const auto pmax = static_cast<std::size_t>(std::max_element(sp.begin(), sp.end()) - sp.begin());
    got += fmt::format("V = {}: the parabolic S* peaks at theta_j = {:.0f} deg, not at equal angles (the exact S* has a cusp "
                       "maximum there). ", V, tj[pmax]);
    got += fmt::format("V = {}: exact TF_j from {:.3f} (theta_j = 5) to {:.3f} (60 deg); parabolic vs exact: S* differs by up "
                       "to {:.0f} % (at theta_j = {:.0f} deg), TF_j by up to {:.3f} (at {:.0f} deg). ",
                       V, te.front(), te.back(), 100 * dS, atS, dT, atT);
  }
  // Near equal angles (V = 0.03): local exponent of |TF - 0.5| against theta_j - theta_i.
  const auto tf_at = [](double t) { return YoungLaplaceBridge(angles(0.03, 30, t)).rupture().transfer_fraction - 0.5; };
  const double e1 = tf_at(30.1), e5 = tf_at(30.5);
  got += fmt::format("Near equal angles (V = 0.03) TF_i - 0.5 = {:.4f} at theta_j = 30.1 deg and {:.4f} at 30.5 deg: local "
                     "exponent {:.2f} in (theta_j - theta_i), a square-root-like sensitivity of the quasi-static split to the "
                     "angle difference. ", e1, e5, std::log(e5 / e1) / std::log(5.0));
  ctx.figure(fs);
  ctx.figure(ft);
  ctx.check_true("exact model solved at every point", "all points", join(failures), failures.empty(),
                 "a continuation failure is a defect of our exact solver, reported rather than hidden");
  ctx.thesis_states("Quasi-static NS (cases 1-2): S* is largest at equal contact angles and falls as they differ; TF = 0.5 at "
                    "equal angles and more liquid goes to the particle with the smaller angle.");
  ctx.we_got(got + "The thesis's 4.6.3 conclusion that the parabola is not appropriate for unequal angles is borne out in S* "
             "and TF against the exact quasi-static model.");
}
const SceneInfo kInfo{"fig4-21-24", "Quasi-static S* and TF vs theta_j, theta_i 30 deg, V 0.01/0.03", "Figs. 4-21, 4-24, 4.8.3"};
WP_REGISTER_SCENE(kInfo, run);
}  // namespace

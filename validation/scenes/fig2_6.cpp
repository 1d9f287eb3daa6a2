// Fig. 2-6: capillary work, rupture energy and contact loss against the dry restitution, for a
// capillary-dominated collision (2.3.3): viscosity neglected, u0 at the capillary-limit critical velocity.
#include <fmt/format.h>

#include "collision/energy_model.hpp"
#include "framework/grid.hpp"
#include "framework/scene.hpp"

namespace wp::validation {
namespace {

void run(SceneContext& ctx) {
  Column e_col{"e (-)", {}}, wcap{"W_cap / (W_cap + L_c) (-)", {}}, wrup{"W_rup / (W_cap + L_c) (-)", {}},
      lc{"L_c / (W_cap + L_c) (-)", {}};
  double ratio = 0.0, lc_above = 0.0, lc_at_090 = 0.0, max_norm = 0.0;
  for (double e : lin_space(0.5, 1.0, ctx.full() ? 501 : 51)) {
    auto p = collision::thesis::table_2_1(0.0);  // capillary-dominated: no viscous work
    p.restitution = e;
    const collision::Collision c(p);
    const double u0 = collision::critical_velocity_capillary_limit(c);
    const auto b = collision::energy_budget(c, u0);
    // Pair quantities: 2 W_cap,t, 2 L_c (2-23 at u_c = u0), W_rup of the pair (2-21).
    const double sum = 2.0 * (b.capillary_work + b.contact_loss);
    e_col.values.push_back(e);
    wcap.values.push_back(2.0 * b.capillary_work / sum);
    wrup.values.push_back(collision::rupture_energy(c) / sum);
    lc.values.push_back(2.0 * b.contact_loss / sum);
    ratio = collision::rupture_energy(c) / (2.0 * b.capillary_work);
    if (e >= 0.95) lc_above = std::max(lc_above, lc.values.back());
    if (std::abs(e - 0.9) < 1e-9) lc_at_090 = lc.values.back();
    max_norm = std::max({max_norm, wcap.values.back(), wrup.values.back(), lc.values.back()});
  }
  ctx.write_csv("energies.csv", {e_col, wcap, wrup, lc});
  ctx.figure({"fig2-6.png", "Fig. 2-6: capillary work, rupture energy, contact loss (pair, Table 2-1, mu = 0)",
              "dry restitution e (-)", "energy / (W_cap + L_c) (-)", false, false,
              {{"capillary work", "energies.csv", "e (-)", "W_cap / (W_cap + L_c) (-)", "line"},
               {"rupture energy", "energies.csv", "e (-)", "W_rup / (W_cap + L_c) (-)", "dashed"},
               {"contact loss", "energies.csv", "e (-)", "L_c / (W_cap + L_c) (-)", "dotted"}}});
  ctx.thesis_states("all values lie between 0 and 1; the contact loss is negligible for e >= 0.95 and not below; the "
                    "rupture energy is only slightly greater than the capillary work (2.3.3)");
  ctx.we_got(fmt::format("At the capillary critical velocity the normalised capillary work is e^2 and the contact "
                         "loss 1 - e^2 exactly; the rupture energy is {:.3f} x the capillary work at every e (it does "
                         "not depend on e), so its normalised value e^2 x {:.3f} exceeds 1 for e > {:.3f}.",
                         ratio, ratio, 1.0 / std::sqrt(ratio)));
  ctx.check_true("every normalised value in [0, 1]", "max <= 1", max_norm, max_norm <= 1.0,
                 "the thesis's statement; exact inequality");
  ctx.check_true("contact loss negligible for e >= 0.95", "<= 0.10", lc_above, lc_above <= 0.10,
                 "'negligible' read as under 10 % of the dissipation: 1 - e^2 at the thesis's threshold 0.95 is 9.75 %");
  ctx.check_true("contact loss not negligible at e = 0.9", "> 0.10", lc_at_090, lc_at_090 > 0.10,
                 "the same 10 % reading of 'negligible'");
  ctx.check_true("rupture energy slightly above the capillary work", "1 < W_rup / W_cap <= 1.2", ratio,
                 ratio > 1.0 && ratio <= 1.2, "'only slightly greater' read as by at most 20 %");
}

WP_REGISTER_SCENE(SceneInfo({"fig2-6", "Capillary work, rupture energy and contact loss vs dry restitution",
                             "Fig. 2-6, section 2.3.3"}),
                  run);

}  // namespace
}  // namespace wp::validation

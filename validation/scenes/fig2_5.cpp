// Fig. 2-5: general model, viscous limit and the Stokes-number forms 2-24, 2-29, 2-30 (2.3.2).
#include <fmt/format.h>

#include "collision_sweep.hpp"
#include "framework/scene.hpp"

namespace wp::validation {
namespace {

void run(SceneContext& ctx) {
  const auto s = ch2::viscosity_sweep(collision::thesis::table_2_1(), ctx.full() ? 401 : 121, false);
  ctx.write_csv("stokes.csv", ch2::sweep_columns(s, false));
  ctx.figure({"fig2-5.png", "Fig. 2-5: general model, viscous limit and Stokes models", "Ca (-)", "u* (m/s)", true, true,
              {{"general", "stokes.csv", "Ca (-)", "u_general (m/s)", "line"},
               {"viscous limit", "stokes.csv", "Ca (-)", "u_viscous_limit (m/s)", "dashed"},
               {"Ennis 2-24", "stokes.csv", "Ca (-)", "u_stokes_2_24 (m/s)", "dotted"},
               {"2-29 (h1 = h0)", "stokes.csv", "Ca (-)", "u_stokes_2_29 (m/s)", "points"},
               {"2-30 (h1 = h_rup/2)", "stokes.csv", "Ca (-)", "u_stokes_2_30 (m/s)", "dashed"}}});
  const auto& hi = s.back();
  const auto& lo = s.front();
  ctx.thesis_states("the general model, the viscous limit and 2-30 match very well at very large Ca; at small Ca the "
                    "Stokes models and the viscous limit underestimate the critical velocity (2.3.2)");
  ctx.we_got(fmt::format("at Ca = {:.3g}: general {:.4g}, viscous limit {:.4g}, 2-30 {:.4g}, 2-29 {:.4g}, 2-24 {:.4g} "
                         "m/s. At Ca = {:.3g}: general {:.4g}, viscous limit {:.4g}, 2-24 {:.4g}, 2-29 {:.4g}, "
                         "2-30 {:.4g} m/s.",
                         hi.capillary_number, hi.general, hi.viscous_limit, hi.stokes_2_30, hi.stokes_2_29,
                         hi.stokes_2_24, lo.capillary_number, lo.general, lo.viscous_limit, lo.stokes_2_24,
                         lo.stokes_2_29, lo.stokes_2_30));
  ctx.we_got("2-30 is the viscous limit itself when h1 = h_rup/2 (identical curves); 2-24 and 2-29 differ from it "
             "by their final separation and volume correction, which does not vanish at large Ca.");
  const std::string why = "'match very well' read as within a few percent: 5 %";
  ctx.check_close("viscous limit vs general at the largest Ca", hi.general, hi.viscous_limit, {0.0, 0.05}, why);
  ctx.check_close("2-30 vs general at the largest Ca", hi.general, hi.stokes_2_30, {0.0, 0.05}, why);
  const bool under = lo.viscous_limit < lo.general && lo.stokes_2_24 < lo.general && lo.stokes_2_29 < lo.general &&
                     lo.stokes_2_30 < lo.general;
  ctx.check_true("Stokes models and viscous limit below the general model at the smallest Ca",
                 "all four below general", fmt::format("max ratio {:.3g}", std::max({lo.viscous_limit, lo.stokes_2_24,
                                                                                      lo.stokes_2_29, lo.stokes_2_30}) /
                                                                             lo.general),
                 under, "a strict inequality: the thesis's statement, no tolerance needed");
}

WP_REGISTER_SCENE(SceneInfo({"fig2-5", "Critical velocity: general model vs Stokes models", "Fig. 2-5, section 2.3.2"}),
                  run);

}  // namespace
}  // namespace wp::validation

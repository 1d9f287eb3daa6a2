// Fig. 2-4: general model vs its viscous and capillary limiting cases (2.3.1).
#include <fmt/format.h>

#include "collision_sweep.hpp"
#include "framework/scene.hpp"

namespace wp::validation {
namespace {

// Smallest Ca above which (or largest below which) the limit stays within tol of the general model.
double threshold(const std::vector<ch2::SweepPoint>& s, bool viscous, double tol) {
  double t = viscous ? s.back().capillary_number : s.front().capillary_number;
  if (viscous) {
    for (auto it = s.rbegin(); it != s.rend() && std::abs(it->viscous_limit / it->general - 1) <= tol; ++it)
      t = it->capillary_number;
  } else {
    for (auto it = s.begin(); it != s.end() && std::abs(it->capillary_limit / it->general - 1) <= tol; ++it)
      t = it->capillary_number;
  }
  return t;
}

void run(SceneContext& ctx) {
  const auto s = ch2::viscosity_sweep(collision::thesis::table_2_1(), ctx.full() ? 401 : 121, false);
  ctx.write_csv("limits.csv", ch2::sweep_columns(s, false));
  ctx.figure({"fig2-4.png", "Fig. 2-4: general model and its limiting cases (Table 2-1)", "Ca (-)", "u* (m/s)", true,
              true,
              {{"general", "limits.csv", "Ca (-)", "u_general (m/s)", "line"},
               {"viscous limit", "limits.csv", "Ca (-)", "u_viscous_limit (m/s)", "dashed"},
               {"capillary limit", "limits.csv", "Ca (-)", "u_capillary_limit (m/s)", "dotted"}}});
  const double vis = ch2::max_rel_diff(
      s, [](auto& p) { return p.viscous_limit; }, [](auto& p) { return p.general; },
      [](auto& p) { return p.capillary_number >= 100.0; });
  const double cap = ch2::max_rel_diff(
      s, [](auto& p) { return p.capillary_limit; }, [](auto& p) { return p.general; },
      [](auto& p) { return p.capillary_number <= 0.01; });
  ctx.thesis_states("at Ca >= 100 the viscous limiting model matches the general model; at Ca <= 0.01 the "
                    "capillary limiting model does (2.3.1)");
  ctx.we_got(fmt::format("viscous limit: max difference {:.2f} % over Ca >= 100; within 5 % for Ca >= {:.3g}, "
                         "within 1 % for Ca >= {:.3g}",
                         100 * vis, threshold(s, true, 0.05), threshold(s, true, 0.01)));
  ctx.we_got(fmt::format("capillary limit: max difference {:.2f} % over Ca <= 0.01; within 5 % for Ca <= {:.3g}, "
                         "within 1 % for Ca <= {:.3g}",
                         100 * cap, threshold(s, false, 0.05), threshold(s, false, 0.01)));
  const std::string why = "'match' read as within a few percent (the issue's reading of 2.3.1): 5 %";
  ctx.check_close("viscous limit vs general, max over Ca >= 100", 0.0, vis, {0.05, 0.0}, why);
  ctx.check_close("capillary limit vs general, max over Ca <= 0.01", 0.0, cap, {0.05, 0.0}, why);
}

WP_REGISTER_SCENE(SceneInfo({"fig2-4", "Critical velocity: general model vs limiting cases", "Fig. 2-4, section 2.3.1"}),
                  run);

}  // namespace
}  // namespace wp::validation

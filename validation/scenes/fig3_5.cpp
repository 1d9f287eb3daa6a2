// Fig. 3-5: critical velocity against normalized reaction time at 530 C for initial bitumen films of
// 15, 20, 30 um (3.4.1).
#include "coker_support.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::coker_scenes;
using wp::core::Tolerance;

void fig3_5(SceneContext& ctx) {
  const auto g = run_films(ctx, {530.0, "Fig. 3-5"});
  ctx.thesis_states(
      "At 530 C the peak for 30 um is around 1.75 m/s, lower than at 503 C; mu = 1472 mPa.s at t = 0.07.");
  ctx.check_close("peak u*, 30 um, 530 C", 1.75, g[2].peak_velocity, Tolerance{0.005, 0}, "printed to 3 s.f.");
  ctx.check_close("mu(t = 0.07), 530 C (mPa.s)", 1472.0, g[2].at_peak.viscosity * 1e3, Tolerance{0.5, 0},
                  "printed as an integer in mPa.s");
  bool lower = true;
  std::string text;
  for (double h0 : films_um) {
    const double u503 = thesis_model(503.0, h0).grid_summary(thesis_step).peak_velocity;
    const double u530 = thesis_model(530.0, h0).grid_summary(thesis_step).peak_velocity;
    lower = lower && u530 < u503;
    text += fmt::format("{}: {:.3f} < {:.3f}; ", um_label(h0), u530, u503);
  }
  ctx.check_true("peak at 530 C below the peak at 503 C for every film", "u*(530) < u*(503)", text, lower,
                 "a trend stated in 3.4.1 and 3.5");
  rule_note(ctx, 530.0, g[2].peak_velocity);
}

WP_REGISTER_SCENE({"fig3-5", "Critical velocity vs normalized reaction time at 530 C", "Fig. 3-5, section 3.4.1"},
                  fig3_5);

}  // namespace

// Fig. 3-4: critical velocity against normalized reaction time at 503 C for initial bitumen films of
// 15, 20, 30 um (3.4.1).
#include "coker_support.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::coker_scenes;
using wp::core::Tolerance;

void fig3_4(SceneContext& ctx) {
  const auto g = run_films(ctx, {503.0, "Fig. 3-4"});
  ctx.thesis_states("At 503 C the peak for 30 um is u* = 2.50 m/s; mu = 2110 mPa.s at t = 0.07 (3.4.1).");
  ctx.check_close("peak u*, 30 um, 503 C", 2.50, g[2].peak_velocity, Tolerance{0.01, 0},
                  "printed 2.50 (3 s.f.); ours 2.507 would print 2.51, so one unit of the last printed digit: the "
                  "thesis truncates (3.4.2 uses 2.50 again); both values are at the same grid point t = 0.07");
  ctx.check_close("mu(t = 0.07), 503 C (mPa.s)", 2110.0, g[2].at_peak.viscosity * 1e3, Tolerance{0.5, 0},
                  "printed as an integer in mPa.s");
  ctx.check_true("20 and 30 um peaks exceed the intermediate region's average collision velocity", "> 0.5 m/s (3.4.2)",
                 fmt::format("{:.3f}, {:.3f}", g[1].peak_velocity, g[2].peak_velocity),
                 g[1].peak_velocity > 0.5 && g[2].peak_velocity > 0.5, "a comparison stated in 3.4.1");
  rule_note(ctx, 503.0, g[2].peak_velocity);
}

WP_REGISTER_SCENE({"fig3-4", "Critical velocity vs normalized reaction time at 503 C", "Fig. 3-4, section 3.4.1"},
                  fig3_4);

}  // namespace

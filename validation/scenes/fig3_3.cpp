// Fig. 3-3: critical velocity against normalized reaction time at 400 C for initial bitumen films of
// 15, 20, 30 um (3.4.1).
#include "coker_support.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::coker_scenes;
using wp::core::Tolerance;

void fig3_3(SceneContext& ctx) {
  const auto g = run_films(ctx, {400.0, "Fig. 3-3"});
  ctx.thesis_states(
      "At 400 C the largest critical velocity is around 2 m/s (30 um), above the jet's 1.5 m/s, but it "
      "occurs at t = 0.07, i.e. ten seconds or more, longer than the jet residence time (about 1 s).");
  ctx.check_close("peak u*, 30 um, 400 C", 2.0, g[2].peak_velocity, Tolerance{0.5, 0},
                  "'around 2 m/s': one significant digit");
  ctx.check_true("30 um peak exceeds the jet's collision velocity", "> 1.5 m/s (Table 3-1)", g[2].peak_velocity,
                 g[2].peak_velocity > wp::coker::thesis::table_3_1(wp::coker::FlowRegion::jet).velocity_min,
                 "a comparison stated in 3.4.1");
  const double seconds = g[2].peak_time * wp::coker::thesis::dry_out_time(400.0);
  ctx.check_true("peak occurs at ten seconds or more of reaction", ">= 10 s", seconds, seconds >= 10.0,
                 "t = 0.07 times the 240 s dry-out time (3.3.2, 3.4.1)");
  rule_note(ctx, 400.0, g[2].peak_velocity);
}

WP_REGISTER_SCENE({"fig3-3", "Critical velocity vs normalized reaction time at 400 C", "Fig. 3-3, section 3.4.1"},
                  fig3_3);

}  // namespace

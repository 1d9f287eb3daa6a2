// Figs. 5-2, 5-3: snapshots of the bed of C3 with an inviscid and a 100 mPa s coating, at 2.8 and
// 3.36 m/s superficial (5.3.1). The runs are those of fig5-4..5-6 (shared in one reproduce).
#include <fmt/format.h>

#include <cmath>

#include "bed_scenes.hpp"
#include "framework/scene.hpp"

namespace wp::validation {
namespace {

struct Spread {
  double mean = 0.0, sd = 0.0;  // of the particle heights, averaged over the snapshots
};

Spread snapshots(SceneContext& ctx, const nlohmann::json& result, const std::string& stem, const std::string& title) {
  constexpr double panel = 0.2;  // snapshots side by side: x shifted by 0.2 m per time
  Figure f{stem + ".png", title, "x (m), one panel per time (+0.2 m each)", "y (m)", false, false, {}};
  Spread s;
  const auto& shots = result.at("snapshots");
  for (std::size_t k = 0; k < shots.size(); ++k) {
    std::vector<double> x = shots[k].at("x").get<std::vector<double>>(), y = shots[k].at("y").get<std::vector<double>>();
    double m = 0.0, v = 0.0;
    for (double yy : y) m += yy / static_cast<double>(y.size());
    for (double yy : y) v += (yy - m) * (yy - m) / static_cast<double>(y.size());
    s.mean += m / static_cast<double>(shots.size());
    s.sd += std::sqrt(v) / static_cast<double>(shots.size());
    for (double& xx : x) xx += panel * static_cast<double>(k);
    const std::string file = fmt::format("{}_{}.csv", stem, k);
    ctx.write_csv(file, {{"x (m)", x}, {"y (m)", y}});
    f.series.push_back({fmt::format("t = {:.2f} s", shots[k].at("time").get<double>()), file, "x (m)", "y (m)", "points"});
  }
  ctx.figure(f);
  return s;
}

void run_snapshots(SceneContext& ctx, double jet, const std::string& fig) {
  const BedSceneMode mode = bed_scene_mode(ctx.full());
  const auto r = run_bed_cases({bed_matrix_case("C3", 0.0, jet), bed_matrix_case("C3", 0.1, jet)}, ctx);
  const double u = jet / 15.0;
  const Spread dry = snapshots(ctx, r[0], fig + "a", fmt::format("Fig. {}a: C3, {:.2f} m/s, inviscid coating", fig.substr(3), u));
  const Spread wet = snapshots(ctx, r[1], fig + "b", fmt::format("Fig. {}b: C3, {:.2f} m/s, 100 mPa s", fig.substr(3), u));
  ctx.thesis_states("with an inviscid coating the bed expands and the particles are scattered everywhere; at 100 mPa s "
                    "the gas passes through the bed as slugs (more slugs at the higher superficial velocity)");
  const std::string why = ctx.full() ? "averaged over the snapshots at 5, 10, 15, 20 s"
                                     : "fast mode: three snapshots in the first second, noisy";
  ctx.check_true("inviscid bed more expanded: mean height", "inviscid > 100 mPa s", nlohmann::json::array({dry.mean, wet.mean}),
                 dry.mean > wet.mean, "'the bed expands' read as a larger mean particle height; " + why);
  ctx.check_true("inviscid bed more scattered: spread of the heights", "inviscid > 100 mPa s",
                 nlohmann::json::array({dry.sd, wet.sd}), dry.sd > wet.sd,
                 "'scattered everywhere' read as a larger standard deviation of the particle heights; " + why);
  ctx.we_got(fmt::format("{}. Mean particle height over the snapshots {:.1f} mm (inviscid) and {:.1f} mm (100 mPa s); "
                         "spread (standard deviation of y) {:.1f} mm and {:.1f} mm. Slugs are judged by eye on the "
                         "figures; there is no automated slug measure.",
                         mode.text, 1e3 * dry.mean, 1e3 * wet.mean, 1e3 * dry.sd, 1e3 * wet.sd));
}

void fig5_2(SceneContext& ctx) { run_snapshots(ctx, 42.0, "fig5-2"); }
void fig5_3(SceneContext& ctx) { run_snapshots(ctx, 50.4, "fig5-3"); }

WP_REGISTER_SCENE(SceneInfo({"fig5-2", "Bed snapshots, C3, 2.8 m/s: inviscid vs 100 mPa s", "Fig. 5-2, 5.3.1"}), fig5_2);
WP_REGISTER_SCENE(SceneInfo({"fig5-3", "Bed snapshots, C3, 3.36 m/s: inviscid vs 100 mPa s", "Fig. 5-3, 5.3.1"}), fig5_3);

}  // namespace
}  // namespace wp::validation

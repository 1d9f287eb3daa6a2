// Figs. 5-7, 5-8: time-averaged wet restitution and normal collision velocity of all coatings
// C1..C5 over the coating viscosity at 2.8 m/s superficial (jet 42 m/s), 5.3.3.
#include <fmt/format.h>

#include <map>

#include "bed/coatings.hpp"
#include "bed_scenes.hpp"
#include "framework/scene.hpp"

namespace wp::validation {
namespace {

using Values = std::map<std::pair<std::string, double>, double>;

Values run_matrix(SceneContext& ctx, const char* key, double scale, const std::string& fig, const std::string& label) {
  const BedSceneMode mode = bed_scene_mode(ctx.full());
  std::vector<bed::BedInputs> cases;
  for (const char* c : bed::thesis::coating_names)
    for (double mu : mode.coating_viscosities) cases.push_back(bed_matrix_case(c, mu, 42.0));
  const auto results = run_bed_cases(cases, ctx);
  Values v;
  for (std::size_t k = 0; k < cases.size(); ++k) v[{cases[k].coating, cases[k].viscosity}] = json_number(results[k].at(key)) * scale;
  std::vector<Column> cols{{"viscosity (mPa s)", {}}};
  for (double mu : mode.coating_viscosities) cols[0].values.push_back(1e3 * mu);
  Figure f{fig + ".png", fmt::format("Fig. {}: {}, 2.8 m/s superficial", fig.substr(3), label), "coating viscosity (mPa s)",
           label, true, false, {}};
  for (const char* c : bed::thesis::coating_names) {
    Column col{fmt::format("{} {}", label, c), {}};
    for (double mu : mode.coating_viscosities) col.values.push_back(v[{c, mu}]);
    f.series.push_back({c, fig + ".csv", "viscosity (mPa s)", col.name, "line"});
    cols.push_back(col);
  }
  ctx.write_csv(fig + ".csv", cols);
  ctx.figure(f);
  std::string got = mode.text + ". Values at 1 / 10 / 100 mPa s:";
  for (const char* c : bed::thesis::coating_names) {
    got += fmt::format(" {}", c);
    for (double mu : mode.coating_viscosities) got += fmt::format(" {:.4g}", v[{c, mu}]);
    got += ";";
  }
  ctx.we_got(got);
  return v;
}

std::string noise(const SceneContext& ctx) {
  return ctx.full() ? "one 20 s run per point, as the thesis (which quotes ~5 % change from 20 s to 60 s)"
                    : "fast mode: short runs with the start-up transient inside the window; trend checks with such "
                      "runs are noisy, a pass or a fail is weak evidence";
}

void thickness_checks(SceneContext& ctx, const Values& v, const std::string& what) {
  const double c1 = v.at({"C1", 0.01});
  double others = 0.0;
  for (const char* c : {"C2", "C3", "C4", "C5"}) others = std::max(others, v.at({c, 0.01}));
  ctx.check_true("C1 clearly above C2..C5 at 10 mPa s (" + what + ")", "C1 > max(C2..C5)",
                 nlohmann::json::array({c1, others}), c1 > others, "the thesis: 'an obvious difference between case 1 "
                 "and the other cases'; " + noise(ctx));
  for (const char* c : bed::thesis::coating_names) {
    const double lo = v.at({c, 0.001}), hi = v.at({c, 0.1});
    ctx.check_true(fmt::format("{}: {} falls from 1 to 100 mPa s", c, what), "first > last", nlohmann::json::array({lo, hi}),
                   lo > hi, "the thesis's trend; " + noise(ctx));
  }
}

// Measured once outside the scene (20 s runs of C3, 10 mPa s, 42 m/s, 2026-12-12), recorded as a finding.
constexpr const char* sensitivity =
    "Finding from separate 20 s runs (C3, 10 mPa s, 2.8 m/s; not re-run here): mean e' 0.40 and collision velocity "
    "0.093 m/s with the project's bridge-volume rule (whole coating, collision/parameters.hpp), against the thesis's "
    "0.39 and 0.101; with the film-cap volume 2 pi R h0^2 the same run gives 0.55 and 0.100. The gas solver tolerance "
    "(1e-3, 1e-4, 1e-5) changes e' by < 2 % (0.404 / 0.402 / 0.407) and the bed height by < 0.5 %. The mean e' over "
    "impacts is dominated by how many slow, sub-critical contacts occur in the dense regions, so it depends on the "
    "Chapter 2 inputs much more than the bed height does.";

void fig5_7(SceneContext& ctx) {
  const Values v = run_matrix(ctx, "mean_wet_restitution", 1.0, "fig5-7", "e' (-)");
  ctx.we_got(sensitivity);
  ctx.thesis_states("e' decreases as the coating viscosity and thickness increase; at 1 mPa s it is very close to the dry "
                    "e = 0.95, it drops substantially by 10 mPa s and approaches zero at 100 mPa s; C1 differs clearly "
                    "from the others; C3 at 10 mPa s, 2.8 m/s: e' = 0.39 after 20 s (0.37 after 60 s, 5.2.4)");
  ctx.check_close("C3, 10 mPa s: e'", 0.39, v.at({"C3", 0.01}), {0.0, 0.1},
                  "10 %: twice the thesis's own change from 20 s to 60 s runs (0.39 -> 0.37); " + noise(ctx));
  double mean1 = 0.0;
  for (const char* c : bed::thesis::coating_names) mean1 += v.at({c, 0.001}) / 5.0;
  ctx.check_close("mean over C1..C5 of e' at 1 mPa s ('very close to 0.95')", 0.95, mean1, {0.05, 0.0},
                  "'very close' read as within 0.05 of the dry 0.95");
  double max100 = 0.0;
  for (const char* c : {"C2", "C3", "C4", "C5"}) max100 = std::max(max100, v.at({c, 0.1}));
  ctx.check_true("C2..C5 at 100 mPa s: e' approaches zero", "< 0.1", max100, max100 < 0.1,
                 "'approaches zero' read as below 0.1");
  thickness_checks(ctx, v, "e'");
}

void fig5_8(SceneContext& ctx) {
  const Values v = run_matrix(ctx, "mean_collision_velocity", 1.0, "fig5-8", "v_n (m/s)");
  ctx.we_got(sensitivity);
  ctx.thesis_states("the normal collision velocity decreases as viscosity and thickness increase, C1 differs clearly "
                    "from the others; C3 at 10 mPa s, 2.8 m/s: 0.101 m/s after 20 s (0.100 after 60 s, 5.2.4)");
  ctx.check_close("C3, 10 mPa s: collision velocity (m/s)", 0.101, v.at({"C3", 0.01}), {0.0, 0.1},
                  "10 %: the thesis's 20 s vs 60 s change is 1 %, our definition of the collision velocity (normal "
                  "relative velocity at first touch, particle pairs only) is a reading; " + noise(ctx));
  thickness_checks(ctx, v, "collision velocity");
}

WP_REGISTER_SCENE(SceneInfo({"fig5-7", "Wet restitution vs coating viscosity and thickness, 2.8 m/s", "Fig. 5-7, 5.3.3"}),
                  fig5_7);
WP_REGISTER_SCENE(SceneInfo({"fig5-8", "Collision velocity vs coating viscosity and thickness, 2.8 m/s", "Fig. 5-8, 5.3.3"}),
                  fig5_8);

}  // namespace
}  // namespace wp::validation

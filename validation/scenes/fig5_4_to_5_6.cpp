// Figs. 5-4, 5-5, 5-6: time-averaged bed height, wet restitution and normal collision velocity of
// C1 and C3 over coating viscosity and jet velocity (5.3.2). One matrix of runs, three figures.
#include <fmt/format.h>

#include <map>

#include "bed_scenes.hpp"
#include "framework/scene.hpp"

namespace wp::validation {
namespace {

struct Quantity {
  const char* key;     // result key
  const char* column;  // CSV column stem
  const char* label;   // axis label
  double scale;        // SI -> plotted unit
  bool constant_at_zero_viscosity;  // e' = e exactly when mu = 0
};

double superficial(double jet) { return jet / 15.0; }  // jet on 1/15 of the width (5.2.4)

void run_figure(SceneContext& ctx, const Quantity& q, const std::string& fig, const std::string& statement) {
  const BedSceneMode mode = bed_scene_mode(ctx.full());
  const std::vector<std::string> coatings{"C1", "C3"};
  std::vector<bed::BedInputs> cases;
  for (const auto& c : coatings)
    for (double mu : mode.viscosities)
      for (double jet : mode.jets) cases.push_back(bed_matrix_case(c, mu, jet));
  const auto results = run_bed_cases(cases, ctx);
  std::map<std::tuple<std::string, double, double>, double> value;
  for (std::size_t k = 0; k < cases.size(); ++k)
    value[{cases[k].coating, cases[k].viscosity, cases[k].jet_velocity}] = json_number(results[k].at(q.key)) * q.scale;

  const std::string noise =
      ctx.full() ? "20 s runs as the thesis; a single run per point, so a difference within the run-to-run scatter "
                   "(the thesis quotes ~5 % between 20 s and 60 s runs) is not significant"
                 : "fast mode: short runs whose averages include the start-up transient; trend checks with such runs "
                   "are noisy, so a pass or a fail here is weak evidence either way";
  for (std::size_t ci = 0; ci < coatings.size(); ++ci) {
    const auto& c = coatings[ci];
    std::vector<Column> cols{{"viscosity (mPa s)", {}}};
    for (double mu : mode.viscosities) cols[0].values.push_back(1e3 * mu);
    Figure f{fmt::format("{}{}.png", fig, ci == 0 ? "a" : "b"),
             fmt::format("Fig. {}{}: {} ({})", fig.substr(3), ci == 0 ? "a" : "b", q.label, c),
             "coating viscosity (mPa s)", q.label, false, false, {}};
    for (double jet : mode.jets) {
      Column col{fmt::format("{} U={:.2f} m/s", q.column, superficial(jet)), {}};
      for (double mu : mode.viscosities) col.values.push_back(value[{c, mu, jet}]);
      f.series.push_back({fmt::format("superficial {:.2f} m/s", superficial(jet)), fmt::format("{}_{}.csv", fig, c),
                          "viscosity (mPa s)", col.name, "line"});
      cols.push_back(col);
      const double lo = value[{c, mode.viscosities.front(), jet}], hi = value[{c, mode.viscosities.back(), jet}];
      ctx.check_true(fmt::format("{} at {:.2f} m/s: falls from {:g} to {:g} mPa s", c, superficial(jet),
                                 1e3 * mode.viscosities.front(), 1e3 * mode.viscosities.back()),
                     "first > last", nlohmann::json::array({lo, hi}), lo > hi, "the thesis's trend (5.3.2); " + noise);
    }
    for (double mu : mode.viscosities) {
      if (mu == 0.0 && q.constant_at_zero_viscosity) continue;  // e' = 0.95 at every jet by construction
      const double lo = value[{c, mu, mode.jets.front()}], hi = value[{c, mu, mode.jets.back()}];
      ctx.check_true(fmt::format("{} at {:g} mPa s: rises from {:.2f} to {:.2f} m/s superficial", c, 1e3 * mu,
                                 superficial(mode.jets.front()), superficial(mode.jets.back())),
                     "first < last", nlohmann::json::array({lo, hi}), lo < hi, "the thesis's trend (5.3.2); " + noise);
    }
    ctx.write_csv(fmt::format("{}_{}.csv", fig, c), cols);
    ctx.figure(f);
  }
  ctx.thesis_states(statement);
  std::string got = mode.text + ". Values (" + q.label + "):";
  for (const auto& c : coatings)
    for (double jet : mode.jets) {
      got += fmt::format(" {} {:.2f} m/s:", c, superficial(jet));
      for (double mu : mode.viscosities) got += fmt::format(" {:.4g}", value[{c, mu, jet}]);
      got += ";";
    }
  got += " (over the viscosities in mPa s: ";
  for (double mu : mode.viscosities) got += fmt::format("{:g} ", 1e3 * mu);
  got += "). Definitions: see reference/bed/bed_run.hpp (mean over the particle-particle impacts that begin in the "
         "averaging window; collision velocity = normal relative velocity at first touch).";
  ctx.we_got(got);
}

void fig5_4(SceneContext& ctx) {
  run_figure(ctx, {"mean_bed_height", "H (mm)", "time-averaged mean particle height (mm)", 1e3, false}, "fig5-4",
             "the average particle height decreases as the coating viscosity increases and increases with the "
             "superficial velocity (C1 and C3, 2.8 / 3.08 / 3.36 m/s)");
}
void fig5_5(SceneContext& ctx) {
  run_figure(ctx, {"mean_wet_restitution", "e' (-)", "time-averaged wet restitution e' (-)", 1.0, true}, "fig5-5",
             "at constant superficial velocity the wet restitution decreases as the viscosity increases; at constant "
             "viscosity it increases with the superficial velocity");
}
void fig5_6(SceneContext& ctx) {
  run_figure(ctx, {"mean_collision_velocity", "v_n (mm/s)", "time-averaged normal collision velocity (mm/s)", 1e3, false},
             "fig5-6",
             "the relative normal collision velocity decreases as the viscosity increases and increases with the "
             "superficial velocity");
}

WP_REGISTER_SCENE(SceneInfo({"fig5-4", "Bed height vs coating viscosity and jet velocity, C1 and C3", "Fig. 5-4, 5.3.2"}),
                  fig5_4);
WP_REGISTER_SCENE(SceneInfo({"fig5-5", "Wet restitution vs coating viscosity and jet velocity, C1 and C3", "Fig. 5-5, 5.3.2"}),
                  fig5_5);
WP_REGISTER_SCENE(SceneInfo({"fig5-6", "Collision velocity vs coating viscosity and jet velocity, C1 and C3",
                             "Fig. 5-6, 5.3.2"}),
                  fig5_6);

}  // namespace
}  // namespace wp::validation

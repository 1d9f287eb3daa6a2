#pragma once
// Shared by the Chapter 3 scenes: the thesis's three films with their printed roughness, and the
// critical-velocity curves they plot (grid of step 0.01 as in the thesis, plus the exact peak/end).
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "coker/critical_velocity.hpp"
#include "coker/flow_regions.hpp"
#include "framework/scene.hpp"

namespace wp::validation::coker_scenes {

inline constexpr std::array<double, 3> films_um{15.0, 20.0, 30.0};  // Figs 3-3..3-5
inline constexpr double thesis_step = 0.01;                         // the thesis's grid (3.4.1)

// Table 3-2 at temperature T for film h0 (um) with the printed roughness 7.2, 7.5, 8.3 um.
inline coker::CokerModel thesis_model(double temperature_c, double film_um) {
  coker::CokerParams p = coker::thesis::table_3_2(temperature_c, film_um * 1e-6);
  p.roughness = coker::thesis::printed_roughness(p.film);
  return coker::CokerModel(p);
}

// Writes the wet points of a curve (dry points are left out, as in the thesis's figures).
inline void write_curve(SceneContext& ctx, const std::string& file, const std::vector<coker::CriticalPoint>& curve) {
  std::vector<double> t, u, mu, h;
  for (const auto& cp : curve) {
    if (!cp.sticky()) continue;
    t.push_back(cp.time);
    u.push_back(cp.critical_velocity);
    mu.push_back(cp.viscosity);
    h.push_back(cp.film * 1e6);
  }
  ctx.write_csv(file, {{"t (-)", t}, {"u_crit (m/s)", u}, {"mu (Pa s)", mu}, {"h (um)", h}});
}

inline std::string um_label(double film_um) { return fmt::format("{:g}um", film_um); }

// Figs 3-3..3-5 (3.4.1): the peak and cut-off times shared by the three temperatures.
inline constexpr std::array<double, 3> peak_times{0.01, 0.03, 0.07};  // 3.4.1, bullet 3
inline constexpr std::array<double, 3> last_times{0.02, 0.08, 0.22};  // 3.4.1, bullet 4
inline const std::string grid_reason =
    "the thesis reads it off its grid of step 0.01; grid times i / 100 are the printed decimals exactly";

struct FigureSpec {
  double temperature_c;
  const char* figure;
};

// Grid and exact summaries for the three films; writes their curves; checks what all three figures share.
inline std::array<wp::coker::CurveSummary, 3> run_films(SceneContext& ctx, const FigureSpec& spec) {
  std::array<wp::coker::CurveSummary, 3> grid{};
  Figure fig{"critical_velocity.png",
             std::string(spec.figure) + fmt::format(": critical velocity at {:g} C", spec.temperature_c),
             "normalized reaction time t (-)",
             "critical velocity u* (m/s)",
             false,
             false,
             {}};
  const double fine = ctx.full() ? 1e-4 : 1e-3;
  for (std::size_t i = 0; i < films_um.size(); ++i) {
    const auto model = thesis_model(spec.temperature_c, films_um[i]);
    const auto curve = model.grid_curve(thesis_step);
    grid[i] = wp::coker::CokerModel::summarize(curve);
    const auto exact = model.exact_summary();
    const std::string l = um_label(films_um[i]);
    write_curve(ctx, "grid_" + l + ".csv", curve);
    write_curve(ctx, "fine_" + l + ".csv", model.grid_curve(fine));
    fig.series.push_back({"h0 = " + l + " (grid 0.01)", "grid_" + l + ".csv", "t (-)", "u_crit (m/s)", "points"});
    fig.series.push_back(
        {"h0 = " + l + fmt::format(" (step {:g})", fine), "fine_" + l + ".csv", "t (-)", "u_crit (m/s)"});
    ctx.check_close("peak time on the grid, h0 = " + l, peak_times[i], grid[i].peak_time, core::Tolerance{0, 0},
                    grid_reason);
    ctx.check_close("last sticky grid time, h0 = " + l, last_times[i], grid[i].last_sticky_time, core::Tolerance{0, 0},
                    grid_reason);
    ctx.check_true("exact end of stickiness in (last grid time, next grid time], h0 = " + l,
                   fmt::format("in ({:g}, {:g}]", last_times[i], last_times[i] + thesis_step), exact.last_sticky_time,
                   exact.last_sticky_time > last_times[i] && exact.last_sticky_time <= last_times[i] + thesis_step,
                   "the grid can only bracket the root h(t) = h_a to one step");
    ctx.check_true(
        "exact peak >= grid peak, within one grid step of it, h0 = " + l,
        fmt::format(">= {:.4f} m/s at abs(t - {:g}) < {:g}", grid[i].peak_velocity, grid[i].peak_time, thesis_step),
        fmt::format("{:.4f} m/s at t = {:.5f}", exact.peak_velocity, exact.peak_time),
        exact.peak_velocity >= grid[i].peak_velocity && std::abs(exact.peak_time - grid[i].peak_time) < thesis_step,
        "the optimizer's maximum cannot be below a grid point, and a grid maximum brackets it to one step");
    ctx.we_got(
        fmt::format("h0 = {}: grid peak u* = {:.4f} m/s at t = {:g}, last sticky grid t = {:g}; exact peak "
                    "{:.4f} m/s at t = {:.5f}, film thins to h_a = {:g} um at t = {:.5f}.",
                    l, grid[i].peak_velocity, grid[i].peak_time, grid[i].last_sticky_time, exact.peak_velocity,
                    exact.peak_time, model.roughness() * 1e6, exact.last_sticky_time));
  }
  ctx.figure(fig);
  const bool increasing =
      grid[0].peak_velocity < grid[1].peak_velocity && grid[1].peak_velocity < grid[2].peak_velocity;
  ctx.check_true(
      "peak u* increases with the film thickness", "u*(15) < u*(20) < u*(30)",
      fmt::format("{:.3f} < {:.3f} < {:.3f}", grid[0].peak_velocity, grid[1].peak_velocity, grid[2].peak_velocity),
      increasing, "a trend stated in 3.4.1 (bullet 2)");
  ctx.thesis_states(
      "The critical velocity rises, peaks and falls; the peak grows with the film; peaks at t = 0.01, "
      "0.03, 0.07 and no critical velocity beyond t = 0.02, 0.08, 0.22 for h0 = 15, 20, 30 um (3.4.1).");
  ctx.no_data("the curves for h0 = 15 and 20 um against the figure", std::string(spec.figure),
              "the thesis prints no numbers for them and the figure is not digitized");
  return grid;
}

inline double roughness_rule_peak(double temperature_c) {
  wp::coker::CokerParams p = wp::coker::thesis::table_3_2(temperature_c, 30e-6);
  return wp::coker::CokerModel(p).grid_summary(thesis_step).peak_velocity;
}

inline void rule_note(SceneContext& ctx, double temperature_c, double printed_peak) {
  ctx.we_got(
      fmt::format("With the unrounded 3.3.2 roughness rule (h_a = 6.5 + h(1)/2 = 8.27 um instead of the "
                  "printed 8.3 um) the 30 um grid peak is {:.4f} m/s instead of {:.4f} m/s: u* is sensitive to "
                  "h_a because St* = (1 + 1/e) ln(f(h)/f(h_a)) with h only 1.5 h_a at the peak.",
                  roughness_rule_peak(temperature_c), printed_peak));
}

}  // namespace wp::validation::coker_scenes

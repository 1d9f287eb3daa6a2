// Beyond the thesis: peak critical velocity, its reaction time and the maximum agglomerate over
// temperature (400..530 C, fitted Arrhenius laws) and initial film (15..30 um).
#include <cmath>

#include "coker/agglomerate.hpp"
#include "coker/temperature_model.hpp"
#include "coker_support.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::coker_scenes;
using wp::core::Tolerance;
namespace ck = wp::coker;

constexpr std::array<double, 4> map_films_um{15.0, 20.0, 25.0, 30.0};
constexpr double map_collision_velocity = 0.5;  // m/s, the intermediate region's average used in 3.4.2

ck::CurveSummary peak(const ck::LinearViscosity& mu, double film_um) {
  ck::CokerParams p;  // Table 3-2 with the 3.3.2 roughness rule, as the CLI
  p.film = film_um * 1e-6;
  p.viscosity = mu;
  return ck::CokerModel(p).grid_summary(thesis_step);
}

void temperature_map(SceneContext& ctx) {
  const ck::TemperatureModel& tm = ck::thesis_temperature_model();
  const double dT = ctx.full() ? 1.0 : 5.0;
  std::vector<double> T, tdry;
  std::vector<std::vector<double>> u(map_films_um.size()), r(map_films_um.size()), n(map_films_um.size()),
      secs(map_films_um.size());
  bool increasing = true, same_times = true, faster = true;
  for (double tc = 400.0; tc <= 530.0 + 1e-9; tc += dT) {
    const ck::ReactionConditions rc = tm.arrhenius(tc);
    if (!tdry.empty()) faster = faster && rc.dry_out_time < tdry.back();
    T.push_back(tc), tdry.push_back(rc.dry_out_time);
    double prev = 0.0;
    for (std::size_t i = 0; i < map_films_um.size(); ++i) {
      const ck::CurveSummary s = peak(rc.viscosity, map_films_um[i]);
      const ck::Agglomerate a = ck::max_agglomerate(75e-6, s.peak_velocity, map_collision_velocity);
      u[i].push_back(s.peak_velocity), r[i].push_back(a.radius * 1e6), n[i].push_back(a.particles);
      secs[i].push_back(s.peak_time * rc.dry_out_time);
      increasing = increasing && s.peak_velocity > prev;
      prev = s.peak_velocity;
      constexpr std::array<double, 4> stated{0.01, 0.03, -1.0, 0.07};  // 25 um: no thesis value
      if (stated[i] > 0) same_times = same_times && std::abs(s.peak_time - stated[i]) < 1e-9;
    }
  }
  std::vector<Column> cu{{"T (C)", T}}, cr{{"T (C)", T}}, cn{{"T (C)", T}},
      cs{{"T (C)", T}, {"dry-out time (s)", tdry}};
  Figure fu{"peak_velocity_map.png",
            "Peak critical velocity over temperature (fitted Arrhenius)",
            "T (C)",
            "peak u* (m/s)",
            false,
            false,
            {}};
  Figure fr{"agglomerate_map.png",
            fmt::format("Maximum agglomerate radius at u_c = {:g} m/s (3-9)", map_collision_velocity),
            "T (C)",
            "R_agg (um)",
            false,
            false,
            {}};
  Figure fs{
      "peak_time_map.png", "Reaction time of the peak (s) and dry-out time", "T (C)", "time (s)", false, true, {}};
  fs.series.push_back({"dry-out time", "peak_time_map.csv", "T (C)", "dry-out time (s)", "dashed"});
  for (std::size_t i = 0; i < map_films_um.size(); ++i) {
    const std::string l = um_label(map_films_um[i]);
    cu.push_back({"u " + l + " (m/s)", u[i]}), cr.push_back({"R_agg " + l + " (um)", r[i]});
    cn.push_back({"N " + l + " (-)", n[i]}), cs.push_back({"peak time " + l + " (s)", secs[i]});
    fu.series.push_back({"h0 = " + l, "peak_velocity_map.csv", "T (C)", "u " + l + " (m/s)"});
    fr.series.push_back({"h0 = " + l, "agglomerate_map.csv", "T (C)", "R_agg " + l + " (um)"});
    fs.series.push_back({"peak, h0 = " + l, "peak_time_map.csv", "T (C)", "peak time " + l + " (s)"});
  }
  // The thesis correlation at its three nodes, drawn as points over the fitted map.
  std::vector<double> Tn, un;
  for (double tc : ck::thesis::reaction_temperatures_c) {
    Tn.push_back(tc), un.push_back(peak(ck::thesis::viscosity_3_4(tc), 30.0).peak_velocity);
    const ck::ReactionConditions fit = tm.arrhenius(tc);
    const double thesis_slope = ck::thesis::viscosity_3_4(tc).slope;
    const double jump = peak(fit.viscosity, 30.0).peak_velocity / un.back() - 1.0;
    ctx.check_close(fmt::format("jump of the 30 um peak at the {:g} C node = viscosity-slope mismatch", tc),
                    fit.viscosity.slope / thesis_slope - 1.0, jump, Tolerance{1e-3, 0},
                    "u* = 9 mu St*/(8 rho R) with the film (hence St*) independent of T: the peak scales with mu(0.07) "
                    "= 1 mPa.s + 0.07 s, and the fixed 1 mPa.s shifts it by < 0.1 %");
    ctx.we_got(
        fmt::format("{:g} C: thesis 3-4 peak (30 um, rule roughness) {:.4f} m/s; Arrhenius map {:.4f} m/s ({:+.1f} %); "
                    "dry-out time {:.2f} s (thesis {:g} s).",
                    tc, un.back(), un.back() * (1 + jump), 100 * jump, fit.dry_out_time, ck::thesis::dry_out_time(tc)));
  }
  ctx.write_csv("thesis_nodes.csv", {{"T (C)", Tn}, {"u 30um thesis (m/s)", un}});
  fu.series.push_back({"30um, thesis 3-4 at its nodes", "thesis_nodes.csv", "T (C)", "u 30um thesis (m/s)", "points"});
  ctx.write_csv("peak_velocity_map.csv", cu);
  ctx.write_csv("agglomerate_map.csv", cr);
  ctx.write_csv("particles_map.csv", cn);
  ctx.write_csv("peak_time_map.csv", cs);
  ctx.figure(fu), ctx.figure(fr), ctx.figure(fs);
  ctx.check_true("peak u* increases with the film at every temperature", "u*(15) < u*(20) < u*(25) < u*(30)",
                 increasing ? "yes" : "no", increasing, "the trend of 3.4.1 (bullet 2) must survive the interpolation");
  ctx.check_true("peak normalized times 0.01/0.03/0.07 at every temperature", "as at 400, 503, 530 C",
                 same_times ? "yes" : "no", same_times,
                 "the film, hence the peak position, is temperature-independent (3.3.2, condition 4); only mu scales");
  ctx.check_true("dry-out time decreases with temperature", "strictly decreasing", faster ? "yes" : "no", faster,
                 "the three stated dry-out times decrease (3.3.2)");
  ctx.thesis_states(
      "The thesis evaluates the model at 400, 503 and 530 C only; agglomeration tendency is lower at 530 "
      "than at 503 C (3.4.1, 3.5).");
  ctx.we_got(
      "Between the nodes the model uses Arrhenius laws fitted to the dry-out times and to the viscosity growth "
      "rate in real time (coker-fits). The dry-out law is excellent; the viscosity law is not (3-4's real-time "
      "rates are not Arrhenius), so the fitted map is smooth but differs from 3-4 at the nodes by the amounts "
      "above, and the fitted peak at 30 um rises only gently from 530 down to 400 C instead of peaking at 503 C "
      "as 3-4 does. The CLI uses 3-4 at the nodes and this map in between, so its output jumps at 503 and 530 C.");
}

WP_REGISTER_SCENE({"coker-temperature-map", "Peak critical velocity and agglomerate size over temperature and film",
                   "beyond Chapter 3 (Arrhenius fits of 3-4 and 3.3.2)"},
                  temperature_map);

}  // namespace

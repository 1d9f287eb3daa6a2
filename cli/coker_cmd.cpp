// wetparticles coker: do bitumen-coated coke particles stick, and how big can agglomerates get?
// (thesis Chapter 3, with the fitted Arrhenius laws between 400 and 530 C)
#include <fmt/format.h>

#include <memory>
#include <optional>

#include "coker/agglomerate.hpp"
#include "coker/critical_velocity.hpp"
#include "coker/flow_regions.hpp"
#include "coker/temperature_model.hpp"
#include "command.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"

namespace {

struct CokerOptions {
  double temperature_c = 0.0, film_um = 0.0, porosity = 0.5;
  std::optional<double> time, collision_velocity, roughness_um;
  bool extrapolate = false, json = false;
};

void validate(const CokerOptions& o) {
  using wp::core::format_value;
  if (!o.extrapolate && !(o.temperature_c >= 400.0 && o.temperature_c <= 530.0))
    throw wp::core::ParameterError("--temperature-c", format_value(o.temperature_c),
                                   "[400, 530] (the thesis's data; pass --extrapolate to go beyond)");
  if (o.extrapolate) wp::core::require_range("--temperature-c", o.temperature_c, -273.15, 1e4, true, false);
  wp::core::require_range("--film-um", o.film_um, 0.0, 75.0, true, true);
  if (o.roughness_um) wp::core::require_range("--roughness-um", *o.roughness_um, 0.0, 75.0, true, true);
  if (o.time) wp::core::require_non_negative("--time", *o.time);
  if (o.collision_velocity) wp::core::require_positive("--collision-velocity", *o.collision_velocity);
  wp::core::require_range("--porosity", o.porosity, 0.0, 1.0, false, true);
}

nlohmann::json point_json(const wp::coker::CriticalPoint& cp) {
  return {{"normalized_time", cp.time},
          {"state", wp::coker::to_string(cp.state)},
          {"sticky", cp.sticky()},
          {"film", cp.film},
          {"viscosity", cp.viscosity},
          {"critical_stokes", cp.critical_stokes},
          {"critical_velocity", cp.critical_velocity}};
}

// How far the fitted viscosity law is from 3-4 at the thesis's nodes: the output jumps by about this there.
std::string arrhenius_note() {
  using namespace wp::coker;
  std::string note = "fitted viscosity growth rate vs 3-4 at 400/503/530 C:";
  for (const double tc : thesis::reaction_temperatures_c)
    note += fmt::format(
        " {:+.1f} %",
        100 * (thesis_temperature_model().arrhenius(tc).viscosity.slope / thesis::viscosity_3_4(tc).slope - 1.0));
  return note + " (3-4 is not Arrhenius in real time; see scene coker-fits)";
}

void run(const CokerOptions& o) {
  using namespace wp::coker;
  validate(o);
  const ReactionConditions rc = thesis_temperature_model().at(o.temperature_c, o.extrapolate);
  CokerParams p;
  p.film = o.film_um / 1e6;  // um -> m, correctly rounded (30 um prints as 3e-05)
  p.viscosity = rc.viscosity;
  if (o.roughness_um) p.roughness = *o.roughness_um / 1e6;
  const CokerModel model(p);
  const CurveSummary exact = model.exact_summary();
  const CurveSummary grid = model.grid_summary(0.01);
  nlohmann::json r;
  r["temperature_c"] = o.temperature_c;
  r["model"] = to_string(rc.source);
  if (rc.source != ViscositySource::thesis_correlation) r["model_note"] = arrhenius_note();
  r["film"] = p.film;
  r["roughness"] = model.roughness();
  r["roughness_rule"] = o.roughness_um ? "--roughness-um" : "3.3.2: 6.5 um + h(1)/2";
  r["dry_out_time"] = rc.dry_out_time;
  r["viscosity_slope"] = rc.viscosity.slope;
  r["sticky"] = exact.sticky;
  if (!exact.sticky) r["dry_reason"] = "initial film not thicker than the roughness";
  r["peak_critical_velocity"] = exact.peak_velocity;
  r["peak_normalized_time"] = exact.peak_time;
  r["peak_reaction_time"] = exact.peak_time * rc.dry_out_time;
  r["last_sticky_normalized_time"] = exact.last_sticky_time;
  r["viscosity_at_peak"] = exact.at_peak.viscosity;
  r["film_at_peak"] = exact.at_peak.film;
  r["grid_peak_critical_velocity"] = grid.peak_velocity;
  r["grid_peak_normalized_time"] = grid.peak_time;
  r["grid_last_sticky_normalized_time"] = grid.last_sticky_time;
  std::optional<CriticalPoint> now;
  if (o.time) {
    now = model.at(*o.time);
    r["at_time"] = point_json(*now);
  }
  if (o.collision_velocity) {
    const double uc = *o.collision_velocity;
    const auto region = region_for_velocity(uc);
    r["collision_velocity"] = uc;
    r["flow_region"] = region ? to_string(*region) : "below Table 3-1 (< 0.2 m/s)";
    r["outcome_basis"] = now ? "critical velocity at --time" : "peak critical velocity";
    r["outcome"] = to_string(collision_outcome(now ? now->critical_velocity : exact.peak_velocity, uc));
    const Agglomerate agg = max_agglomerate(p.radius, exact.peak_velocity, uc, o.porosity);
    r["agglomerate_grows"] = agg.grows;
    r["max_agglomerate_radius"] = agg.radius;
    r["particles_per_agglomerate"] = agg.particles;
  }
  wp::cli::print_result(r, o.json);
}

void add_coker(CLI::App& app) {
  auto* sub = app.add_subcommand("coker",
                                 "Bitumen-coated coke in a fluid coker (thesis Chapter 3): critical "
                                 "velocity over reaction time, collision outcome, agglomerate size");
  auto o = std::make_shared<CokerOptions>();
  sub->add_option("--temperature-c", o->temperature_c, "Reaction temperature, C (400..530)")->required();
  sub->add_option("--film-um", o->film_um, "Initial bitumen film h0, um (thesis: 15..30)")->required();
  sub->add_option("--time", o->time, "Normalized reaction time t = time / dry-out time (>= 0)");
  sub->add_option("--collision-velocity", o->collision_velocity, "Inter-particle collision velocity u_c, m/s");
  sub->add_option(
      "--roughness-um", o->roughness_um,
      "Roughness h_a, um (default 3.3.2 rule 6.5 + h(1)/2; the thesis printed 7.2, 7.5, 8.3 for 15, 20, 30)");
  sub->add_option("--porosity", o->porosity, "Agglomerate porosity (3.4.2: 0.5)")->capture_default_str();
  sub->add_flag("--extrapolate", o->extrapolate, "Allow temperatures outside 400..530 C (Arrhenius extrapolation)");
  sub->add_flag("--json", o->json, "Print JSON");
  sub->callback([o] { run(*o); });
}

const wp::cli::CommandRegistrar reg("coker", add_coker);

}  // namespace

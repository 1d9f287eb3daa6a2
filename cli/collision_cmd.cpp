// wetparticles collision: the Chapter 2 model for one set of parameters (Table 2-1 defaults).
#include <fmt/format.h>

#include "collision/energy_model.hpp"
#include "collision/equation_of_motion.hpp"
#include "command.hpp"
#include "core/constants.hpp"
#include "core/validate.hpp"

namespace {

using namespace wp::collision;

struct Options {
  CollisionParams p = thesis::table_2_1();
  double contact_angle_deg = 0.0;
  double bridge_volume = 0.0;
  bool bridge_volume_given = false;
  double velocity = 0.0;
  bool velocity_given = false;
  bool json = false;
};

nlohmann::json evaluate(const Options& o) {
  CollisionParams p = o.p;
  wp::core::require_range("--contact-angle-deg", o.contact_angle_deg, 0.0, 90.0, false, true);
  p.contact_angle = wp::core::deg_to_rad(o.contact_angle_deg);
  if (o.bridge_volume_given) p.bridge_volume = o.bridge_volume;
  const Collision c(p);
  const double u_star = critical_velocity(c);
  nlohmann::json r = {
      {"bridge_volume", c.bridge_volume()},
      {"bridge_volume_rule", p.bridge_volume ? "explicit" : to_string(p.volume_rule)},
      {"final_separation", to_string(p.final_separation)},
      {"final_half_separation", c.h1()},
      {"rupture_distance", c.rupture_distance()},
      {"critical_velocity", u_star},
      {"critical_velocity_numerical", critical_velocity_numerical(c).velocity},
      {"critical_velocity_viscous_limit", critical_velocity_viscous_limit(c)},
      {"critical_velocity_capillary_limit", critical_velocity_capillary_limit(c)},
      {"critical_stokes_2_24", critical_stokes_2_24(c)},
      {"critical_stokes_2_29", critical_stokes_2_29(c)},
      {"critical_stokes_2_30", critical_stokes_2_30(c)},
      {"capillary_number", capillary_number(c, u_star)},
      {"rupture_energy", rupture_energy(c)},
  };
  if (o.velocity_given) {
    const EnergyBudget b = energy_budget(c, o.velocity);
    const NumericalCollision n = integrate_collision(c, o.velocity);
    r["velocity"] = o.velocity;
    r["stokes_number"] = b.stokes;
    r["wet_restitution"] = b.wet_restitution;
    r["wet_restitution_numerical"] = n.wet_restitution;
    r["viscous_work"] = b.viscous_work;
    r["capillary_work"] = b.capillary_work;
    r["contact_loss"] = b.contact_loss;
  }
  return r;
}

void add_collision(CLI::App& app) {
  auto* sub = app.add_subcommand("collision",
                                 "Binary collision of two identical wet spheres (thesis Ch. 2): critical velocity, "
                                 "Stokes numbers, and with --velocity the wet restitution. Defaults: Table 2-1");
  auto o = std::make_shared<Options>();
  sub->add_option("--radius", o->p.radius, "Particle radius R (m)")->capture_default_str();
  sub->add_option("--density", o->p.density, "Particle density rho (kg/m^3)")->capture_default_str();
  sub->add_option("--viscosity", o->p.viscosity, "Liquid viscosity mu (Pa s)")->capture_default_str();
  sub->add_option("--surface-tension", o->p.surface_tension, "Liquid surface tension sigma (N/m)")->capture_default_str();
  sub->add_option("--contact-angle-deg", o->contact_angle_deg, "Contact angle theta (degrees, [0, 90))")
      ->capture_default_str();
  sub->add_option("--roughness", o->p.roughness, "Asperity height h_a (m)")->capture_default_str();
  sub->add_option("--film", o->p.film, "Initial liquid layer height h0 (m), > h_a")->capture_default_str();
  sub->add_option("--restitution", o->p.restitution, "Dry coefficient of restitution e, (0, 1]")->capture_default_str();
  sub->add_option("--final-separation", o->p.final_separation,
                  "Final half-separation h1: film (h1 = h0) or half-rupture (h1 = 0.5 h_rup)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, FinalSeparation>{{"film", FinalSeparation::film},
                                                 {"half-rupture", FinalSeparation::half_rupture}}))
      ->default_str("half-rupture");
  sub->add_option("--volume-rule", o->p.volume_rule,
                  "Bridge volume when --bridge-volume is not given: film-cap (2 pi R h0^2) or whole-coating "
                  "(4 pi R^2 h0)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, BridgeVolumeRule>{
          {"film-cap", BridgeVolumeRule::film_cap}, {"whole-coating", BridgeVolumeRule::whole_coating}}))
      ->default_str("whole-coating");
  sub->add_option("--bridge-volume", o->bridge_volume, "Liquid bridge volume V_b (m^3); overrides --volume-rule");
  sub->add_option("--velocity", o->velocity, "Approach speed u0 of each particle (m/s): adds e' and the works");
  sub->add_flag("--json", o->json, "Print JSON (SI units) instead of a table");
  sub->callback([o, sub] {
    o->bridge_volume_given = sub->count("--bridge-volume") > 0;
    o->velocity_given = sub->count("--velocity") > 0;
    wp::cli::print_result(evaluate(*o), o->json);
  });
}

const wp::cli::CommandRegistrar reg("collision", add_collision);

}  // namespace

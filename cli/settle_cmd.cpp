// wetparticles settle: the bed's DEM alone (no gas) settling the particles of a positions file under
// gravity in the 0.15 m x 0.9 m box; the scene on which the DEM kernel is compared, run for run,
// with established DEM engines (LAMMPS gran/hooke/history in 2D, MFIX-DEM).
#include <chrono>
#include <ctime>
#include <memory>
#include <string>

#include "bed/dem.hpp"
#include "bed/particles.hpp"
#include "command.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"
#include "framework/csv.hpp"

namespace {

struct SettleOptions {
  std::string positions;
  double kn = 1000.0, restitution = 0.95, friction = 0.1, kt_factor = 2.0 / 7.0, eta_t_factor = 0.5;
  double dt = 0.0;  // 0: the MFIX step t_coll / 50
  double time = 1.0;
  bool json = false;
};

constexpr double radius = 2e-3;     // m, the Chapter 5 dry particle (Table 5-4)
constexpr double density = 2700.0;  // kg/m^3

nlohmann::json settle(const SettleOptions& o) {
  const auto table = wp::validation::read_csv(o.positions);
  wp::bed::DemParams p;
  p.contact.kn = o.kn;
  p.contact.restitution = o.restitution;
  p.contact.wall_restitution = o.restitution;  // walls with the same restitution, m_eff = m there
  p.contact.friction = o.friction;
  p.contact.kt_factor = o.kt_factor;
  p.contact.eta_t_factor = o.eta_t_factor;
  wp::core::require_positive("--time", o.time);
  wp::bed::Dem dem(p, wp::bed::make_spheres(table.column("x_m").values, table.column("y_m").values, radius, density));
  const double dt = o.dt > 0.0 ? o.dt : dem.stable_time_step();
  if (!(dt > 0.0 && dt <= dem.max_time_step()))
    throw wp::core::ParameterError("--dt", wp::core::format_value(dt),
                                   "(0, " + wp::core::format_value(dem.max_time_step()) + "] (the stability limit)");
  const auto steps = static_cast<long>(std::ceil(o.time / dt - 1e-9));

  const std::clock_t cpu0 = std::clock();
  const auto wall0 = std::chrono::steady_clock::now();
  for (long s = 0; s < steps; ++s) dem.step(dt);
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  const auto& q = dem.particles();
  const double n = static_cast<double>(q.size());
  double sum_y = 0.0, max_y = 0.0;
  for (const double y : q.y) {
    sum_y += y;
    max_y = std::max(max_y, y);
  }
  const double particle_steps = n * static_cast<double>(steps);
  nlohmann::json r;
  r["particles"] = q.size();
  r["steps"] = steps;
  r["dt"] = dt;
  r["stable_dt"] = dem.stable_time_step();
  r["max_dt"] = dem.max_time_step();
  r["simulated_time"] = dem.time();
  r["mean_height"] = sum_y / n;  // mean centre height, m
  r["max_height"] = max_y;       // highest centre, m
  // coordination number: 2 x particle-particle contacts + wall contacts, per particle
  r["contacts_per_particle"] = (2.0 * static_cast<double>(dem.contacts()) + static_cast<double>(dem.wall_contacts())) / n;
  r["kinetic_energy"] = dem.kinetic_energy();
  r["cpu_seconds"] = cpu;
  r["wall_seconds"] = wall;
  r["particle_steps_per_second"] = cpu > 0.0 ? particle_steps / cpu : 0.0;  // per CPU second
  return r;
}

void add_settle(CLI::App& app) {
  auto* sub = app.add_subcommand("settle", "Settle particles under gravity with the bed's DEM alone (no gas)");
  auto o = std::make_shared<SettleOptions>();
  sub->add_option("--positions", o->positions, "CSV of initial centres (columns x_m, y_m)")->required();
  sub->add_option("--kn", o->kn, "Normal spring stiffness, N/m (particles and walls)")->capture_default_str();
  sub->add_option("--restitution", o->restitution, "Restitution, particles and walls")->capture_default_str();
  sub->add_option("--friction", o->friction, "Coulomb friction coefficient")->capture_default_str();
  sub->add_option("--tangential-stiffness-factor", o->kt_factor, "k_t / k_n")->capture_default_str();
  sub->add_option("--tangential-damping-factor", o->eta_t_factor, "eta_t / eta_n")->capture_default_str();
  sub->add_option("--dt", o->dt, "DEM time step, s (default: t_coll / 50 as MFIX)");
  sub->add_option("--time", o->time, "Simulated time, s")->capture_default_str();
  sub->add_flag("--json", o->json, "Print JSON");
  sub->callback([o] { wp::cli::print_result(settle(*o), o->json); });
}

const wp::cli::CommandRegistrar reg("settle", add_settle);

}  // namespace

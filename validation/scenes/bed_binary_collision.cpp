// bed-binary-collision: two particles in the bed's DEM (no gravity, no gas) collide head-on; the
// measured restitution against the contact law's dry e and the Chapter 2 wet e'(u0) (5.2.3).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "bed/dem_binary.hpp"
#include "collision/energy_model.hpp"
#include "core/constants.hpp"
#include "framework/scene.hpp"

namespace wp::validation {
namespace {

// Coating C3 of Table 5-3 (h = 0.1 mm) on the dry 2 mm, 2700 kg/m^3 particle with 1000 kg/m^3
// liquid (Table 5-4): wet radius r_w = r_d + h (5-14), density (m_s + m_l) / V_w (5-11..5-15).
constexpr double dry_radius = 2e-3, solid_density = 2700.0, liquid_density = 1000.0, coating = 1e-4;
constexpr double viscosity = 0.01;  // Pa s, the thesis's quoted C3 case (10 mPa s)

double wet_density() {
  const double rw = dry_radius + coating;
  const double vs = 4.0 / 3.0 * core::pi * std::pow(dry_radius, 3), vw = 4.0 / 3.0 * core::pi * std::pow(rw, 3);
  return (solid_density * vs + liquid_density * (vw - vs)) / vw;
}

collision::Collision c3_model() {
  collision::CollisionParams c;
  c.radius = dry_radius + coating;
  c.density = wet_density();
  c.viscosity = viscosity;
  c.surface_tension = 0.072;
  c.contact_angle = 0.0;
  c.roughness = 5e-6;
  c.film = coating;
  c.restitution = 0.95;
  c.final_separation = collision::FinalSeparation::film;  // h1 = h (5.2.3)
  return collision::Collision(c);
}

std::vector<double> geometric(double lo, double hi, int n) {
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) v[static_cast<std::size_t>(k)] = lo * std::pow(hi / lo, k / (n - 1.0));
  return v;
}

struct Sweep {
  std::vector<double> v_rel, measured, expected;
};

Sweep sweep(const bed::DemParams& p, const std::vector<double>& v_rel, double dt, double floor) {
  Sweep s;
  s.v_rel = v_rel;
  const double r = dry_radius + coating, rho = wet_density();
  for (const double v : v_rel) {
    const auto c = bed::binary_collision(p, r, rho, v, dt);
    s.measured.push_back(c.restitution);
    s.expected.push_back(p.contact.wet ? std::max(floor, collision::wet_restitution(*p.contact.wet, 0.5 * v))
                                       : p.contact.restitution);
  }
  return s;
}

double max_abs_error(const Sweep& s) {
  double m = 0.0;
  for (std::size_t k = 0; k < s.v_rel.size(); ++k) m = std::max(m, std::abs(s.measured[k] - s.expected[k]));
  return m;
}

// Over the velocities whose e' is at least e_min.
double max_rel_error(const Sweep& s, double e_min = 0.0) {
  double m = 0.0;
  for (std::size_t k = 0; k < s.v_rel.size(); ++k)
    if (s.expected[k] >= e_min) m = std::max(m, core::relative_difference(s.measured[k], s.expected[k]));
  return m;
}

void run(SceneContext& ctx) {
  const collision::Collision wet = c3_model();
  bed::DemParams dry_p;
  dry_p.gravity = 0.0;
  bed::DemParams wet_p = dry_p;
  wet_p.contact.wet = wet;
  const double floor = wet_p.contact.wet_floor;
  const double r = dry_radius + coating, rho = wet_density();
  // The bed's DEM step (t_coll / 50 of the dry contact, as MFIX) and ten times finer.
  const double dt = bed::Dem(dry_p, bed::make_spheres({0.05, 0.1}, {0.45, 0.45}, r, rho)).stable_time_step();
  const double u_star = collision::critical_velocity(wet);  // u0 at which e' = 0
  const int n = ctx.full() ? 96 : 24;
  std::vector<double> v = geometric(2.0 * u_star * 1.02, 5.0, n);
  v.insert(v.begin(), u_star);  // below the critical velocity: e' = 0, floored at 0.001
  const Sweep dry = sweep(dry_p, v, dt, floor), wet50 = sweep(wet_p, v, dt, floor),
              wet500 = sweep(wet_p, v, 0.1 * dt, floor);
  const std::vector<double> fine = geometric(v.front(), v.back(), 400);
  std::vector<double> model(fine.size());
  for (std::size_t k = 0; k < fine.size(); ++k) model[k] = std::max(floor, collision::wet_restitution(wet, 0.5 * fine[k]));
  ctx.write_csv("model.csv", {{"v_rel (m/s)", fine}, {"e_wet_model (-)", model}});
  ctx.write_csv("dem.csv", {{"v_rel (m/s)", v},
                            {"e_dry_dem (-)", dry.measured},
                            {"e_dry (-)", dry.expected},
                            {"e_wet_dem_dt (-)", wet50.measured},
                            {"e_wet_dem_dt_over_10 (-)", wet500.measured},
                            {"e_wet_model (-)", wet50.expected}});
  ctx.figure({"bed-binary-collision.png", "Head-on collision in the DEM: measured restitution vs the contact law",
              "relative velocity v_rel (m/s)", "restitution (-)", true, false,
              {{"wet e'(u0 = v_rel/2), Chapter 2", "model.csv", "v_rel (m/s)", "e_wet_model (-)", "line"},
               {"DEM wet, dt = t_coll/50", "dem.csv", "v_rel (m/s)", "e_wet_dem_dt (-)", "points"},
               {"DEM wet, dt = t_coll/500", "dem.csv", "v_rel (m/s)", "e_wet_dem_dt_over_10 (-)", "points"},
               {"dry e", "dem.csv", "v_rel (m/s)", "e_dry (-)", "dashed"},
               {"DEM dry, dt = t_coll/50", "dem.csv", "v_rel (m/s)", "e_dry_dem (-)", "points"}}});

  ctx.thesis_states("each particle-particle collision in MFIX-DEM uses the Chapter 2 wet restitution e' (Table 5-1) "
                    "turned into the normal dashpot by 5-10; dry e = 0.95, e' floored at 0.001 (5.2.3). The issue "
                    "asks the DEM to give e'(u0) within 1 % over the velocity range, dry and wet.");
  const double e_abs50 = max_abs_error(wet50), e_abs500 = max_abs_error(wet500);
  ctx.we_got(fmt::format(
      "C3 coating (h = 0.1 mm, r_w = {:.3g} mm, rho_w = {:.4g} kg/m3), 10 mPa s, k_n = 1000 N/m; critical u0 = "
      "{:.4g} m/s. Collision velocity = normal relative velocity at first touch, u0 = v_rel/2. Dry: largest relative "
      "error {:.2g} %. Wet at the bed's step dt = t_coll/50 = {:.3g} s: largest absolute error {:.3g}, largest relative "
      "error {:.3g} % ({:.3g} % where e' >= 0.05); at dt/10: {:.3g} and {:.3g} % ({:.3g} % where e' >= 0.05). The error is the DEM's time discretisation of the contact (it "
      "begins and ends between steps), first order in dt; it matters where e' is small: near the critical velocity "
      "the dashpot is close to critical damping and the last step's damping force is a large part of the rebound. MFIX-DEM (same integrator, same step) "
      "shares this error, so the thesis's bed ran with it too.",
      r * 1e3, rho, u_star, 100.0 * max_rel_error(dry), dt, e_abs50, 100.0 * max_rel_error(wet50),
      100.0 * max_rel_error(wet50, 0.05), e_abs500, 100.0 * max_rel_error(wet500), 100.0 * max_rel_error(wet500, 0.05)));
  const core::Tolerance one_percent{0.0, 0.01};
  ctx.check_close("dry: largest relative error of e over the velocity range, dt = t_coll/50", 0.0, max_rel_error(dry),
                  {0.01, 0.0}, "the issue's 1 %");
  ctx.check_close("wet: largest relative error of e' over the velocity range, dt = t_coll/50", 0.0,
                  max_rel_error(wet50), {0.01, 0.0},
                  "the issue's 1 %, relative, at every velocity including those next to the critical one");
  ctx.check_close("wet: largest absolute error of e' over the velocity range, dt = t_coll/50", 0.0, e_abs50,
                  {0.01, 0.0}, "1 % of the restitution's range [0, 1]");
  ctx.check_close("wet: largest relative error of e' over the velocity range, dt = t_coll/500", 0.0,
                  max_rel_error(wet500), {0.01, 0.0}, "the issue's 1 %, at a step ten times finer than the bed's");
  ctx.check_close("wet: largest absolute error of e' over the velocity range, dt = t_coll/500", 0.0, e_abs500,
                  {0.01, 0.0}, "1 % of the restitution's range [0, 1], at a step ten times finer than the bed's");
  ctx.check_true("wet: the error is the time step's (first order: dt/10 cuts it by more than 5x)",
                 "max |error| at dt/10 < max |error| at dt / 5", fmt::format("{:.3g} vs {:.3g}", e_abs500, e_abs50),
                 e_abs500 < e_abs50 / 5.0, "first-order convergence would give 10x; 5x leaves room for the phase of "
                                           "the contact's start within a step");
  const auto c = bed::binary_collision(wet_p, r, rho, 0.2, dt);
  ctx.check_close("wet: the contact's e' is the Chapter 2 e'(u0 = v_rel/2) at first touch", 
                  std::max(floor, collision::wet_restitution(wet, 0.1)), c.contact_restitution, one_percent,
                  "the same function at the same u0 (no gas, no gravity: v_rel at first touch = initial v_rel); "
                  "1 % only for the rounding of the positions");
  ctx.check_close("momentum conserved in the collision", c.momentum_before, c.momentum_after, {1e-18, 1e-12},
                  "equal and opposite forces: rounding only");
}

WP_REGISTER_SCENE(SceneInfo({"bed-binary-collision", "Binary collision in the bed DEM: dry e and wet e'(u0)",
                             "section 5.2.3, Table 5-1, eq. 5-10"}),
                  run);

}  // namespace
}  // namespace wp::validation

// Fig. 2-3: analytic and numerical critical velocity against the capillary number (2.3.1).
#include <fmt/format.h>

#include "collision_sweep.hpp"
#include "framework/scene.hpp"

namespace wp::validation {
namespace {

void run(SceneContext& ctx) {
  const auto base = collision::thesis::table_2_1();
  const auto s = ch2::viscosity_sweep(base, ctx.full() ? 201 : 61, true);
  ctx.write_csv("critical_velocity.csv", ch2::sweep_columns(s, true));
  ctx.figure({"fig2-3.png", "Fig. 2-3: critical velocity, analytic vs numerical (Table 2-1)", "Ca (-)", "u* (m/s)",
              true, true,
              {{"analytic (2-8)", "critical_velocity.csv", "Ca (-)", "u_general (m/s)", "line"},
               {"numerical (2-1)", "critical_velocity.csv", "Ca (-)", "u_numerical (m/s)", "points"}}});
  auto all = [](const ch2::SweepPoint&) { return true; };
  const double worst = ch2::max_rel_diff(s, [](auto& p) { return p.numerical; }, [](auto& p) { return p.general; }, all);
  auto at_worst = s.front();
  for (const auto& p : s)
    if (std::abs(p.numerical / p.general - 1.0) == worst) at_worst = p;
  ctx.thesis_states("\"a very good agreement for the range of capillary numbers explored\" between the analytic and "
                    "numerical critical velocity (2.3.1), Ca from the 0.1..1e4 mPa s sweep of Table 2-1.");
  ctx.we_got(fmt::format("Max relative difference {:.2f} % at Ca = {:.3g} (mu = {:.3g} Pa s); analytic {:.4g} m/s, "
                         "numerical {:.4g} m/s. Bridge volume: {} rule.",
                         100 * worst, at_worst.capillary_number, at_worst.viscosity, at_worst.general,
                         at_worst.numerical, collision::to_string(base.volume_rule)));
  ctx.we_got("Why they differ: the analytic model drops the capillary force during approach (2.2.4), so it misses "
             "the speed the bridge adds before contact; the numerical contact speed obeys u_c^2 = u0^2 + "
             "2 W_cap(h0->ha)/m, and only e^2 of that work survives contact. In the capillary limit this gives "
             "u*_num/u*_an = sqrt((W(ha->h1) - e^2 W(ha->h0)) / (W(ha->h1) - W(ha->h0))), which the sweep "
             "reproduces at small Ca (see bridge-volume-sensitivity for the film-cap volume, where it is 6 %).");
  // The other final separation (Ennis' h1 = h0): no capillary work in the analytic model at all.
  auto film = base;
  film.final_separation = collision::FinalSeparation::film;
  const auto sf = ch2::viscosity_sweep(film, ctx.full() ? 201 : 61, true);
  ctx.write_csv("critical_velocity_h1_film.csv", ch2::sweep_columns(sf, true));
  ctx.figure({"fig2-3_h1_film.png", "Critical velocity with h1 = h0 (Ennis' final separation)", "Ca (-)", "u* (m/s)",
              true, true,
              {{"analytic (2-8)", "critical_velocity_h1_film.csv", "Ca (-)", "u_general (m/s)", "line"},
               {"numerical (2-1)", "critical_velocity_h1_film.csv", "Ca (-)", "u_numerical (m/s)", "points"}}});
  const double worst_film =
      ch2::max_rel_diff(sf, [](auto& p) { return p.numerical; }, [](auto& p) { return p.general; }, all);
  ctx.we_got(fmt::format("With h1 = h0 instead of h_rup/2 the numerical critical velocity is up to {:.3g} x the "
                         "analytic one (at the smallest Ca): the analytic capillary work is then zero, while in the "
                         "ODE the rebound keeps only e^2 of the capillary energy gained on approach and must pay "
                         "all of it back, so a capillary critical velocity remains.",
                         1.0 + worst_film));
  ctx.check_close("max |numerical/analytic - 1| over the sweep", 0.0, worst, {0.05, 0.0},
                  "'very good agreement' on the thesis's log-log figure spanning three decades: a gap of 5 % "
                  "is about the smallest visible at that scale");
}

WP_REGISTER_SCENE(SceneInfo({"fig2-3", "Critical velocity: analytic vs numerical", "Fig. 2-3, section 2.3.1"}), run);

}  // namespace
}  // namespace wp::validation

// bridge-volume-sensitivity: Chapter 2 never says how the bridge volume V_b was set. This scene
// moves V_b from below the film-cap volume 2 pi R h0^2 (the thesis's 3-8) to above the whole
// coating 4 pi R^2 h0 and shows how each Chapter 2 statement fares; the default rule is the one
// that satisfies more of them.
#include <fmt/format.h>

#include <cmath>

#include "collision/energy_model.hpp"
#include "collision_sweep.hpp"
#include "core/constants.hpp"
#include "framework/grid.hpp"
#include "framework/scene.hpp"

namespace wp::validation {
namespace {

struct Metrics {
  double numerical_gap;  // fig2-3: max |u*_num/u*_an - 1|
  double viscous_gap;    // fig2-4: max |viscous limit/general - 1| over Ca >= 100
  double capillary_gap;  // fig2-4: max |capillary limit/general - 1| over Ca <= 0.01
  double rupture_ratio;  // fig2-6: W_rup / (2 W_cap,t)
  double u_star_mid;     // u* at mu = 0.1 Pa s
  int statements() const {  // the thesis statements of figs 2-3, 2-4 (two), 2-6 that hold
    return (numerical_gap <= 0.05) + (viscous_gap <= 0.05) + (capillary_gap <= 0.05) +
           (rupture_ratio > 1.0 && rupture_ratio <= 1.2);
  }
};

Metrics evaluate(collision::CollisionParams p, bool full) {
  Metrics m{};
  const auto coarse = ch2::viscosity_sweep(p, full ? 41 : 13, true);
  m.numerical_gap = ch2::max_rel_diff(coarse, [](auto& s) { return s.numerical; }, [](auto& s) { return s.general; },
                                      [](auto&) { return true; });
  const auto fine = ch2::viscosity_sweep(p, full ? 401 : 121, false);
  m.viscous_gap = ch2::max_rel_diff(fine, [](auto& s) { return s.viscous_limit; }, [](auto& s) { return s.general; },
                                    [](auto& s) { return s.capillary_number >= 100.0; });
  m.capillary_gap = ch2::max_rel_diff(fine, [](auto& s) { return s.capillary_limit; },
                                      [](auto& s) { return s.general; },
                                      [](auto& s) { return s.capillary_number <= 0.01; });
  p.viscosity = 0.1;
  const collision::Collision c(p);
  m.rupture_ratio = collision::rupture_energy(c) / (2.0 * c.capillary_work());
  m.u_star_mid = collision::critical_velocity(c);
  return m;
}

void run(SceneContext& ctx) {
  const auto base = collision::thesis::table_2_1();
  const double v_cap = 2.0 * core::pi * base.radius * base.film * base.film;
  const double v_coat = 4.0 * core::pi * base.radius * base.radius * base.film;
  Column v{"V_b (m^3)", {}}, g1{"fig2-3 gap (-)", {}}, g2{"fig2-4 viscous gap (-)", {}},
      g3{"fig2-4 capillary gap (-)", {}}, g4{"fig2-6 W_rup/W_cap - 1 (-)", {}}, u{"u* at 0.1 Pa s (m/s)", {}};
  for (double vb : log_space(0.5 * v_cap, 2.0 * v_coat, ctx.full() ? 25 : 9)) {
    auto p = base;
    p.bridge_volume = vb;
    const Metrics m = evaluate(p, ctx.full());
    v.values.push_back(vb);
    g1.values.push_back(m.numerical_gap);
    g2.values.push_back(m.viscous_gap);
    g3.values.push_back(m.capillary_gap);
    g4.values.push_back(m.rupture_ratio - 1.0);
    u.values.push_back(m.u_star_mid);
  }
  ctx.write_csv("sensitivity.csv", {v, g1, g2, g3, g4, u});
  ctx.figure({"bridge-volume-sensitivity.png", "Chapter 2 statements vs bridge volume (Table 2-1)", "V_b (m^3)",
              "relative gap (-)", true, true,
              {{"fig2-3: numerical vs analytic", "sensitivity.csv", "V_b (m^3)", "fig2-3 gap (-)", "line"},
               {"fig2-4: viscous limit, Ca >= 100", "sensitivity.csv", "V_b (m^3)", "fig2-4 viscous gap (-)", "dashed"},
               {"fig2-4: capillary limit, Ca <= 0.01", "sensitivity.csv", "V_b (m^3)", "fig2-4 capillary gap (-)",
                "dotted"},
               {"fig2-6: W_rup/W_cap - 1", "sensitivity.csv", "V_b (m^3)", "fig2-6 W_rup/W_cap - 1 (-)", "points"}}});
  auto with_rule = [&](collision::BridgeVolumeRule r) {
    auto p = base;
    p.volume_rule = r;
    return evaluate(p, ctx.full());
  };
  const Metrics cap = with_rule(collision::BridgeVolumeRule::film_cap);
  const Metrics coat = with_rule(collision::BridgeVolumeRule::whole_coating);
  for (const auto& [name, m] : {std::pair{"film-cap 2 pi R h0^2", cap}, {"whole-coating 4 pi R^2 h0", coat}})
    ctx.we_got(fmt::format("{}: fig2-3 gap {:.2f} %, viscous-limit gap {:.2f} %, capillary-limit gap {:.2f} %, "
                           "W_rup/W_cap {:.3f}, u*(0.1 Pa s) = {:.4g} m/s; {} of 4 statements hold",
                           name, 100 * m.numerical_gap, 100 * m.viscous_gap, 100 * m.capillary_gap, m.rupture_ratio,
                           m.u_star_mid, m.statements()));
  ctx.we_got("Also outside these four: with the film-cap volume a = h0 and 2-29 falls to about half of Ennis' 2-24, "
             "while Barnocky & Davis found Ennis' form (with a film reduced to 2/3) to agree with their data; with "
             "the whole-coating volume 2-29 sits just below 2-24, which is what the thesis describes for Fig. 2-7.");
  ctx.thesis_states("Chapter 2 gives the bridge volume only through a^2 = V_b / (2 pi R) (2-2) and the cylinder "
                    "volume 2-4; Chapter 3 sets it to 2 pi R h^2 (3-8)");
  const bool coat_default = base.volume_rule == collision::BridgeVolumeRule::whole_coating;
  const Metrics& chosen = coat_default ? coat : cap;
  const Metrics& other = coat_default ? cap : coat;
  ctx.check_true("the default rule satisfies at least as many Chapter 2 statements as the alternative",
                 fmt::format(">= {}", other.statements()), chosen.statements(),
                 chosen.statements() >= other.statements(),
                 "the decision rule for the default: counts of the statements of figs 2-3, 2-4 and 2-6 that hold");
}

WP_REGISTER_SCENE(SceneInfo({"bridge-volume-sensitivity", "How the Chapter 2 results move with the bridge volume",
                             "Eqs 2-2, 2-4, 3-8; sections 2.3.1-2.3.3"}),
                  run);

}  // namespace
}  // namespace wp::validation

// Verification scenes of the coupled bed: the fluidization curve (the pressure drop of a
// fluidized bed carries its weight) and the dry MFIX tutorial case (e = 0.9).
#include <fmt/format.h>

#include <cmath>

#include "bed_scenes.hpp"
#include "core/constants.hpp"
#include "framework/scene.hpp"

namespace wp::validation {
namespace {

// Gas through the whole bottom at superficial U (dry 4 mm particles). Below minimum
// fluidization the floor carries part of the bed; above it the gas carries all of it, so the
// time-averaged pressure at the bottom row equals the bed weight per area plus the gas head.
void settled_pressure(SceneContext& ctx) {
  const BedSceneMode mode = bed_scene_mode(ctx.full());
  // Above ~4.5 m/s the bed is blown up against the lid as a plug (seen at 5 m/s: particles at
  // y = 0.898 m from 0.6 s on), and the lid's contact force enters the balance; so 3.5 and 4 m/s.
  const std::vector<double> u{1.5, 3.5, 4.0};
  std::vector<bed::BedInputs> cases;
  for (double v : u) {
    bed::BedInputs in;
    in.dry = true;
    in.uniform_inlet = true;
    in.jet_velocity = v;
    cases.push_back(in);
  }
  const auto r = run_bed_cases(cases, ctx);
  const double m = 4.0 / 3.0 * core::pi * std::pow(2e-3, 3) * 2700.0;
  const double weight = 2400 * m * 9.81 / (0.15 * 0.004);       // Pa
  const double head = 1.205 * 9.81 * (0.9 - 0.01);                // gas above the bottom-row centre, Pa
  // The time-averaged gas force also accelerates the bed: over a short window of a slugging bed
  // d(sum m v_y)/dt / A is hundreds of Pa, so the check takes it out (the momentum balance:
  // <dP> A = weight + gas weight + d(sum m v_y)/dt + the wall and floor contact forces).
  const double area = 0.15 * 0.004;
  Column uc{"U (m/s)", u}, dp{"dP (Pa)", {}}, dpc{"dP - momentum rate/A (Pa)", {}}, w{"weight/area + gas head (Pa)", {}};
  for (const auto& x : r) {
    dp.values.push_back(json_number(x.at("mean_pressure_drop")));
    dpc.values.push_back(dp.values.back() - json_number(x.at("momentum_rate")) / area);
    w.values.push_back(weight + head);
  }
  ctx.write_csv("fluidization.csv", {uc, dp, dpc, w});
  ctx.figure({"bed-settled-pressure.png", "Pressure drop vs superficial velocity (uniform inlet, dry bed)", "U (m/s)",
              "time-averaged pressure at the bottom row (Pa)", false, false,
              {{"coupled bed", "fluidization.csv", "U (m/s)", "dP (Pa)", "points"},
               {"minus bed acceleration", "fluidization.csv", "U (m/s)", "dP - momentum rate/A (Pa)", "points"},
               {"bed weight / area + gas head", "fluidization.csv", "U (m/s)", "weight/area + gas head (Pa)", "dashed"}}});
  ctx.thesis_states("(verification, not a thesis figure) a fluidized bed's pressure drop equals its weight per unit "
                    "area; below minimum fluidization it is smaller (the distributor/floor carries the rest)");
  const std::string why = ctx.full() ? "time average of a bubbling bed over 15 s" : "fast mode: time average over 0.6 s of a bubbling bed";
  for (std::size_t k = 1; k < u.size(); ++k) {
    double top = 0.0;
    for (const auto& s : r[k].at("snapshots"))
      for (double y : s.at("y").get<std::vector<double>>()) top = std::max(top, y);
    ctx.check_true(fmt::format("premise at U = {} m/s: the bed stays clear of the lid", u[k]), "max y < 0.89 m", top,
                   top < 0.89, "the balance below has no lid force; max y over the snapshots");
    ctx.check_close(fmt::format("fluidized at U = {} m/s: dP - d(sum m v_y)/dt / A = weight/area + gas head (Pa)", u[k]),
                    weight + head, dpc.values[k], {0.0, 0.05},
                    "5 %: the rest of the momentum balance is what the walls and the floor carry by contact, in a " + why);
  }
  ctx.check_true("packed at U = 1.5 m/s: dP below the weight", "< weight/area", dp.values[0], dp.values[0] < weight,
                 "Ergun/Gidaspow minimum fluidization of this slab (eps_g 0.4, d 4 mm) is about 2.7 m/s superficial");
  ctx.we_got(fmt::format("{}. Time-averaged dP = {:.0f} / {:.0f} / {:.0f} Pa at U = 1.5 / 3.5 / 4 m/s, {:.0f} / {:.0f} / "
                         "{:.0f} Pa without the bed's acceleration; weight per area {:.0f} Pa plus gas head {:.1f} Pa. "
                         "The gas solver's momentum balance with the drag reaction is also tested exactly "
                         "(tests/bed_gas_solver_test.cpp, fixed bed).",
                         mode.text, dp.values[0], dp.values[1], dp.values[2], dpc.values[0], dpc.values[1], dpc.values[2],
                         weight, head));
}

void mfix_tutorial(SceneContext& ctx) {
  const BedSceneMode mode = bed_scene_mode(ctx.full());
  const auto r = run_bed_cases({bed::thesis::mfix_tutorial()}, ctx).front();
  const auto& s = r.at("series");
  ctx.write_csv("series.csv", {{"t (s)", s.at("t").get<std::vector<double>>()},
                               {"H (m)", s.at("mean_height").get<std::vector<double>>()},
                               {"dP (Pa)", s.at("pressure_drop").get<std::vector<double>>()}});
  ctx.figure({"bed-mfix-tutorial.png", "MFIX tutorial bed (dry, e = 0.9, jet 42 m/s): mean particle height", "t (s)",
              "H (m)", false, false, {{"H(t) (5-16)", "series.csv", "t (s)", "H (m)", "line"}}});
  const auto& last = r.at("snapshots").back();
  ctx.write_csv("final.csv", {{"x (m)", last.at("x").get<std::vector<double>>()}, {"y (m)", last.at("y").get<std::vector<double>>()}});
  ctx.figure({"bed-mfix-tutorial-final.png", fmt::format("MFIX tutorial bed at t = {:.2f} s", last.at("time").get<double>()),
              "x (m)", "y (m)", false, false, {{"", "final.csv", "x (m)", "y (m)", "points"}}});
  const double e = json_number(r.at("mean_wet_restitution"));
  ctx.thesis_states("(verification) MFIX-DEM's tutorial fluid_bed_dem_2d: the thesis's bed with dry particles, "
                    "restitution 0.9 between particles, 1.0 at the walls");
  ctx.check_close("mean restitution over impacts = e", 0.9, e, {0.0, 1e-9},
                  "dry: every particle-particle contact has e; rtol 1e-9 covers the round-off of summing ~1e5..1e7 values");
  ctx.no_data("MFIX's time-averaged bed height and collision statistics for this case", "MFIX 21.3.2 run of the same case",
              "no MFIX output is stored in data/; the case files are (data/bed-mfix-tutorial/mfix-fluid-bed-2d.md), so "
              "the comparison can be made by running MFIX");
  ctx.we_got(fmt::format("{}. Mean particle height {:.1f} mm, mean collision velocity {:.3f} m/s over {} impacts, "
                         "time-averaged dP {:.0f} Pa (the jet bed rests partly on the floor, so below the weight per "
                         "area), {:.2g} particle-steps/s in this run.",
                         mode.text, 1e3 * json_number(r.at("mean_bed_height")), json_number(r.at("mean_collision_velocity")),
                         r.at("impacts").get<long>(), json_number(r.at("mean_pressure_drop")),
                         json_number(r.at("particle_steps_per_second"))));
}

WP_REGISTER_SCENE(SceneInfo({"bed-settled-pressure", "Fluidization curve: pressure drop vs superficial velocity",
                             "verification, 5.2.1"}),
                  settled_pressure);
WP_REGISTER_SCENE(SceneInfo({"bed-mfix-tutorial", "The dry MFIX-DEM tutorial bed (e = 0.9)", "verification, Table 5-2"}),
                  mfix_tutorial);

}  // namespace
}  // namespace wp::validation

// bed-thesis-run: the one Chapter 5 run whose numbers the thesis states (5.2.4): coating C3,
// 10 mPa s, jet 42 m/s (2.8 m/s superficial), 20 s with averages over 5..20 s. Run in both modes
// (it takes a few minutes), so the report always carries the whole-run timing of the thesis case.
#include <fmt/format.h>

#include "bed/bed_case.hpp"
#include "bed_jobs.hpp"
#include "bed_scenes.hpp"
#include "framework/scene.hpp"
#include "jobs.hpp"

namespace wp::validation {
namespace {

void run(SceneContext& ctx) {
  bed::BedInputs in = bed_matrix_case("C3", 0.01, 42.0);
  in.time = 20.0;
  in.average_from = 5.0;
  nlohmann::json j = to_json(in);
  j["snapshots"] = bed_scene_mode(true).snapshots;  // the same job as the full matrix's, so it is shared
  const auto data = ctx.data_root();
  const nlohmann::json r =
      run_jobs({j}, [data](const nlohmann::json& x) { return run_bed_job(x, data); }, JobOptions{}).front();
  const double e = json_number(r.at("mean_wet_restitution")), v = json_number(r.at("mean_collision_velocity"));
  ctx.thesis_states("C3 at 10 mPa s and 2.8 m/s after 20 s: time-averaged wet restitution about 0.39 and normal "
                    "relative collision velocity about 0.101 m/s (0.37 and 0.100 after 60 s) (5.2.4)");
  ctx.we_got(fmt::format("mean e' = {:.4g}, mean collision velocity = {:.4g} m/s, mean bed height = {:.4g} m over "
                         "{} impacts (particle-particle impacts that begin in 5..20 s; collision velocity = normal "
                         "relative velocity at first touch)",
                         e, v, json_number(r.at("mean_bed_height")), r.at("impacts").dump()));
  ctx.we_got(fmt::format("whole run: {:.1f} s wall, {:.3g} particle-steps, {:.3g} particle-steps per second, single "
                         "thread (serial MFIX-DEM: about 3e6 on this case here)",
                         json_number(r.at("wall_seconds")), json_number(r.at("particle_steps")),
                         json_number(r.at("particle_steps_per_second"))));
  const std::string why = "10 %: twice the thesis's own change between its 20 s and 60 s runs (0.39 -> 0.37)";
  ctx.check_close("C3, 10 mPa s, 20 s: mean e'", 0.39, e, {0.0, 0.10}, why);
  ctx.check_close("C3, 10 mPa s, 20 s: mean collision velocity (m/s)", 0.101, v, {0.0, 0.10},
                  "10 %, as for e': the thesis's value moved 1 % from 20 s to 60 s, and ours is a reimplementation "
                  "of the MFIX case (MFIX 21 settings, gas velocity at the cell centre), not the thesis's 2010 code");
}

WP_REGISTER_SCENE({"bed-thesis-run", "The thesis's C3 bed run: 20 s, 10 mPa s, 2.8 m/s", "Section 5.2.4, Table 5-2"},
                  run);

}  // namespace
}  // namespace wp::validation

#include "bed_jobs.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>

#include "framework/csv.hpp"

namespace wp::validation {

nlohmann::json to_json(const bed::BedInputs& in) {
  nlohmann::json j{{"coating", in.coating},         {"viscosity", in.viscosity},
                   {"jet_velocity", in.jet_velocity}, {"time", in.time},
                   {"average_from", in.average_from}, {"dry", in.dry},
                   {"restitution", in.restitution},   {"uniform_inlet", in.uniform_inlet},
                   {"seed", in.seed}};
  if (in.film) j["film"] = *in.film;
  return j;
}

bed::BedInputs bed_inputs_from_json(const nlohmann::json& j) {
  bed::BedInputs in;
  in.coating = j.value("coating", in.coating);
  if (j.contains("film")) in.film = j.at("film").get<double>();
  in.viscosity = j.value("viscosity", in.viscosity);
  in.jet_velocity = j.value("jet_velocity", in.jet_velocity);
  in.time = j.value("time", in.time);
  in.average_from = j.value("average_from", in.average_from);
  in.dry = j.value("dry", in.dry);
  in.restitution = j.value("restitution", in.restitution);
  in.uniform_inlet = j.value("uniform_inlet", in.uniform_inlet);
  in.seed = j.value("seed", in.seed);
  return in;
}

bed::Positions start_positions(std::uint64_t seed, const std::filesystem::path& data_root) {
  if (seed != 0) return bed::seeded_positions(seed);
  const Table t = read_csv(data_root / "bed-mfix-tutorial" / "mfix-fluid-bed-2d-positions.csv");
  return {t.column("x_m").values, t.column("y_m").values};
}

nlohmann::json bed_result_json(const bed::BedRun& run, double wall_seconds) {
  const bed::BedResult r = run.result();
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  return {{"mean_bed_height", num(r.mean_bed_height)},
          {"mean_wet_restitution", num(r.mean_wet_restitution)},
          {"mean_collision_velocity", num(r.mean_collision_velocity)},
          {"impacts", r.impacts},
          {"particle_steps", r.particle_steps},
          {"wall_seconds", wall_seconds},
          {"particle_steps_per_second", wall_seconds > 0 ? r.particle_steps / wall_seconds : 0.0},
          {"fluid_steps", r.fluid_steps},
          {"dem_steps", r.dem_steps},
          {"dem_substeps_per_fluid_step", run.substeps()},
          {"mean_gas_iterations", r.mean_gas_iterations},
          {"unconverged_gas_steps", r.unconverged_gas_steps},
          {"mean_pressure_drop", num(r.mean_pressure_drop)},
          {"momentum_rate", num(r.momentum_rate)}};
}

nlohmann::json run_bed_job(const nlohmann::json& inputs, const std::filesystem::path& data_root) {
  const bed::BedInputs in = bed_inputs_from_json(inputs);
  bed::BedCase c = bed::make_bed_case(in, start_positions(in.seed, data_root));
  const auto t0 = std::chrono::steady_clock::now();
  bed::BedRun run(c.dem, std::move(c.particles), c.gas, c.run);
  // Optional "snapshots": [t, ...]: particle positions at those times go into the result.
  std::vector<double> snaps = inputs.value("snapshots", std::vector<double>{});
  std::sort(snaps.begin(), snaps.end());
  nlohmann::json shots = nlohmann::json::array();
  std::size_t next = 0;
  const double half = 0.5 * c.gas.dt;
  while (true) {
    for (; next < snaps.size() && run.time() >= snaps[next] - half; ++next)
      shots.push_back({{"time", run.time()}, {"x", run.dem().particles().x}, {"y", run.dem().particles().y}});
    if (run.done()) break;
    run.advance();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json r = bed_result_json(run, wall);
  if (!snaps.empty()) {
    r["snapshots"] = shots;
    std::vector<double> t, h, dp;
    for (const auto& s : run.series()) {
      t.push_back(s.time);
      h.push_back(s.mean_height);
      dp.push_back(s.pressure_drop);
    }
    r["series"] = {{"t", t}, {"mean_height", h}, {"pressure_drop", dp}};
  }
  return r;
}

}  // namespace wp::validation

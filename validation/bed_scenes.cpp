#include "bed_scenes.hpp"

#include <cmath>
#include <thread>

#include "bed_jobs.hpp"
#include "jobs.hpp"

namespace wp::validation {

BedSceneMode bed_scene_mode(bool full) {
  if (full)
    return {20.0, 5.0, {5.0, 10.0, 15.0, 20.0}, {0.0, 0.001, 0.01, 0.1}, {42.0, 46.2, 50.4}, {0.001, 0.01, 0.1},
            "full mode: the thesis's 20 s runs, averages over 5..20 s (5.2.4)"};
  return {1.0, 0.4, {0.4, 0.7, 1.0}, {0.0, 0.01, 0.1}, {42.0, 50.4}, {0.001, 0.01, 0.1},
          "fast mode: 1 s simulated after the gas is switched on, averages over 0.4..1 s (the thesis: 20 s, averages "
          "over 5..20 s; run `reproduce --full` for those), viscosities 0 / 10 / 100 mPa.s and jets 42 / 50.4 m/s "
          "only; the start-up transient is inside the window, so the averages are noisy and biased"};
}

bed::BedInputs bed_matrix_case(const std::string& coating, double viscosity, double jet) {
  bed::BedInputs in;
  in.coating = coating;
  in.viscosity = viscosity;
  in.jet_velocity = jet;
  return in;
}

std::vector<nlohmann::json> run_bed_cases(const std::vector<bed::BedInputs>& cases, const SceneContext& ctx) {
  const BedSceneMode mode = bed_scene_mode(ctx.full());
  std::vector<nlohmann::json> inputs;
  for (bed::BedInputs in : cases) {
    in.time = mode.time;
    in.average_from = mode.average_from;
    nlohmann::json j = to_json(in);
    j["snapshots"] = mode.snapshots;
    inputs.push_back(j);
  }
  JobOptions opt;
  opt.workers = static_cast<int>(std::max(1u, std::min(2u, std::thread::hardware_concurrency())));
  const auto data = ctx.data_root();
  return run_jobs(inputs, [data](const nlohmann::json& in) { return run_bed_job(in, data); }, opt);
}

double json_number(const nlohmann::json& v) { return v.is_number() ? v.get<double>() : std::nan(""); }

}  // namespace wp::validation

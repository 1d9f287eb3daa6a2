#pragma once
// Shared by the Chapter 5 scenes: the fast and full run settings, and the runs themselves as
// jobs (two workers, memoized for the process, so scenes that need the same run share it).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bed/bed_case.hpp"
#include "framework/scene.hpp"

namespace wp::validation {

struct BedSceneMode {
  double time, average_from;
  std::vector<double> snapshots;   // times of the recorded particle positions
  std::vector<double> viscosities; // Pa s, fig5-4..5-6
  std::vector<double> jets;        // m/s
  std::vector<double> coating_viscosities;  // Pa s, fig5-7, 5-8
  std::string text;                // "fast mode: ..." for the report
};
BedSceneMode bed_scene_mode(bool full);

// Each case with the mode's time, window and snapshots; results in input order.
std::vector<nlohmann::json> run_bed_cases(const std::vector<bed::BedInputs>& cases, const SceneContext& ctx);

// A case of the thesis matrix: coating, viscosity (Pa s), jet velocity (m/s).
bed::BedInputs bed_matrix_case(const std::string& coating, double viscosity, double jet);

// JSON number or NaN (a run without impacts reports null).
double json_number(const nlohmann::json& v);

}  // namespace wp::validation

#pragma once
// The Chapter 5 bed as a job of jobs.hpp: BedInputs <-> JSON, the start positions (MFIX's file
// in data/bed-mfix-tutorial/, or the seeded lattice), and a run's result as JSON.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "bed/bed_case.hpp"

namespace wp::validation {

nlohmann::json to_json(const bed::BedInputs& in);
bed::BedInputs bed_inputs_from_json(const nlohmann::json& j);  // missing keys keep their defaults

// MFIX's 2400 start positions (data/bed-mfix-tutorial/mfix-fluid-bed-2d-positions.csv) when
// seed == 0, else the jittered lattice of that seed.
bed::Positions start_positions(std::uint64_t seed, const std::filesystem::path& data_root);

// The JSON keys of `wetparticles bed --json` for a finished run taking wall_seconds.
nlohmann::json bed_result_json(const bed::BedRun& run, double wall_seconds);

// The job: build the case, run it to the end, return bed_result_json.
nlohmann::json run_bed_job(const nlohmann::json& inputs, const std::filesystem::path& data_root);

}  // namespace wp::validation

#pragma once
// One way to run many independent cases (the bed matrix, sweeps): a job is inputs (JSON) ->
// result (JSON), cached by a hash of its inputs, so an interrupted batch resumes where it
// stopped; run here by N worker threads, or written out as a job list for GNU Parallel or a
// Slurm array and merged afterwards. Results come back in input order whatever the schedule.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wp::validation {

// 16 hex digits: FNV-1a 64 of the canonical (sorted-key, compact) dump of the inputs.
std::string job_hash(const nlohmann::json& inputs);

using JobFn = std::function<nlohmann::json(const nlohmann::json& inputs)>;

struct JobOptions {
  int workers = 1;
  // If set, each result is stored as <cache_dir>/<hash>.json ({"inputs", "result"}, written
  // atomically) and a job whose file exists is not run again.
  std::optional<std::filesystem::path> cache_dir;
  std::function<void(std::size_t done, std::size_t total)> progress;  // called under a lock
};

// Runs every job (each distinct input once; also cached in memory for the life of the process,
// so scenes sharing runs compute them once). The first failure (by input order) is rethrown
// after the others have finished.
std::vector<nlohmann::json> run_jobs(const std::vector<nlohmann::json>& inputs, const JobFn& fn,
                                     const JobOptions& opt);

// The cached result of these inputs in cache_dir, if present.
std::optional<nlohmann::json> cached_result(const std::filesystem::path& cache_dir, const nlohmann::json& inputs);

}  // namespace wp::validation

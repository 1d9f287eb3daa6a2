#pragma once
// The reproduce pipeline: run scenes, write each scene's verdict.json, draw every figure in one
// plotting call, and rebuild REPORT.md and summary.json from all verdicts in the output folder.
#include <filesystem>
#include <string>
#include <vector>

#include "framework/scene.hpp"

namespace wp::validation {

struct ReproduceOptions {
  std::vector<std::string> scene_ids;  // empty: every registered scene
  std::filesystem::path out_dir = "report";
  std::filesystem::path data_dir;      // default: the source tree's data/
  bool full = false;
  std::filesystem::path benchmark_exe; // if set and present: its JSON output feeds the speed table
  bool verbose = true;                 // one progress line per scene on stderr
  bool resume = false;                 // skip scenes already written by this commit in this mode
  int jobs = 1;                        // scenes run at once, each in its own process (single-threaded) if > 1
  std::filesystem::path self_exe;      // the wetparticles binary, which runs the scenes' processes if jobs > 1
  bool write_report = true;            // false in a scene's own process: the parent writes the report
  int run_jobs = 1;                    // the --jobs of the run a scene is part of (recorded in its verdict)
};

// Returns the number of scenes whose status is "fail". Throws core::InputError (after writing the
// report) if a scene's data file was malformed, and std::runtime_error (after writing it too) if a
// scene's own process under jobs > 1 did not exit cleanly.
int reproduce(const ReproduceOptions& options);

// Scene status from its checks: "fail" if any fails, else "no-data" if any lacks data, else "pass".
std::string scene_status(const std::vector<Check>& checks);

}  // namespace wp::validation

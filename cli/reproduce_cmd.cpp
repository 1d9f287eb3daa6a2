// wetparticles reproduce: run the registered scenes and write the report.
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "core/error.hpp"
#include "framework/report.hpp"
#include "framework/scene.hpp"

namespace {

std::filesystem::path self_exe() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path{} : exe;
}

void add_reproduce(CLI::App& app) {
  auto* sub = app.add_subcommand("reproduce", "Reproduce thesis scenes and write REPORT.md, summary.json and figures");
  auto opt = std::make_shared<wp::validation::ReproduceOptions>();
  auto no_bench = std::make_shared<bool>(false);
  auto list = std::make_shared<bool>(false);
  auto child_of = std::make_shared<int>(0);
  sub->add_option("--scene", opt->scene_ids, "Scene ID to run (repeatable; default: all)");
  sub->add_option("--out", opt->out_dir, "Output folder")->capture_default_str();
  sub->add_option("--data", opt->data_dir, "Reference data folder (default: the source tree's data/)");
  sub->add_flag("--full", opt->full, "Thesis resolution and run lengths instead of the fast defaults");
  sub->add_flag("--no-benchmarks", *no_bench, "Skip the speed-against-error benchmarks");
  sub->add_flag("--list", *list, "List the registered scenes and exit");
  sub->add_flag("--resume", opt->resume,
                "Skip scenes whose verdict this commit already wrote in this mode (an interrupted run goes on)");
  sub->add_option("--jobs", opt->jobs,
                  "Scenes run at once, each in its own single-threaded process (1: one after another in this one)")
      ->capture_default_str()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // scripts/wp.sh passes one before the user's
  // A scene's own process under --jobs N (N given): no report, no progress line; its verdict records N.
  sub->add_option("--child", *child_of)->group("");
  sub->callback([opt, no_bench, list, child_of] {
    if (*list) {
      for (const auto& s : wp::validation::registered_scenes())
        std::cout << s.info.id << "\t" << s.info.title << " (" << s.info.thesis_ref << ")\n";
      return;
    }
    if (opt->jobs < 1 || opt->jobs > 1024)
      throw wp::core::ParameterError("--jobs", std::to_string(opt->jobs), "[1, 1024]");
    if (*child_of > 0) opt->run_jobs = *child_of, opt->write_report = false, opt->verbose = false;
    opt->self_exe = self_exe();
    if (!*no_bench) opt->benchmark_exe = opt->self_exe.parent_path() / "wp_bench";
    const int failed = wp::validation::reproduce(*opt);
    if (*child_of > 0) return;
    std::cerr << "report written to " << (opt->out_dir / "REPORT.md").string() << " (" << failed
              << " scene(s) failed)\n";
  });
}

const wp::cli::CommandRegistrar reg("reproduce", add_reproduce);

}  // namespace

// wetparticles reproduce: run the registered scenes and write the report.
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "framework/report.hpp"
#include "framework/scene.hpp"

namespace {

std::filesystem::path self_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path{} : exe.parent_path();
}

void add_reproduce(CLI::App& app) {
  auto* sub = app.add_subcommand("reproduce", "Reproduce thesis scenes and write REPORT.md, summary.json and figures");
  auto opt = std::make_shared<wp::validation::ReproduceOptions>();
  auto no_bench = std::make_shared<bool>(false);
  auto list = std::make_shared<bool>(false);
  sub->add_option("--scene", opt->scene_ids, "Scene ID to run (repeatable; default: all)");
  sub->add_option("--out", opt->out_dir, "Output folder")->capture_default_str();
  sub->add_option("--data", opt->data_dir, "Reference data folder (default: the source tree's data/)");
  sub->add_flag("--full", opt->full, "Thesis resolution and run lengths instead of the fast defaults");
  sub->add_flag("--no-benchmarks", *no_bench, "Skip the speed-against-error benchmarks");
  sub->add_flag("--list", *list, "List the registered scenes and exit");
  sub->add_flag("--resume", opt->resume,
                "Skip scenes whose verdict this commit already wrote in this mode (an interrupted run goes on)");
  sub->callback([opt, no_bench, list] {
    if (*list) {
      for (const auto& s : wp::validation::registered_scenes())
        std::cout << s.info.id << "\t" << s.info.title << " (" << s.info.thesis_ref << ")\n";
      return;
    }
    if (!*no_bench) opt->benchmark_exe = self_dir() / "wp_bench";
    const int failed = wp::validation::reproduce(*opt);
    std::cerr << "report written to " << (opt->out_dir / "REPORT.md").string() << " (" << failed
              << " scene(s) failed)\n";
  });
}

const wp::cli::CommandRegistrar reg("reproduce", add_reproduce);

}  // namespace

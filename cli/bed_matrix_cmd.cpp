// wetparticles bed-matrix: the Chapter 5 matrix (coatings x viscosities x jets) as independent
// jobs (validation/jobs.hpp): run here by --jobs N workers, or written out as a job list for GNU
// Parallel / a Slurm array script; results are cached by a hash of their inputs (an interrupted
// matrix resumes) and merged in matrix order.
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "bed_jobs.hpp"
#include "command.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"
#include "framework/csv.hpp"
#include "jobs.hpp"

namespace {

struct MatrixOptions {
  std::vector<std::string> coatings{"C1", "C2", "C3", "C4", "C5"};
  std::vector<double> viscosities{0.0, 0.001, 0.01, 0.1};
  std::vector<double> jets{42.0, 46.2, 50.4};
  double time = 20.0, average_from = 5.0;
  int jobs = 1;
  std::string cache = "bed-matrix-cache", parallel_list, slurm_script, out = "bed_matrix.csv";
  bool merge_only = false, json = false;
};

std::vector<nlohmann::json> matrix_inputs(const MatrixOptions& o) {
  std::vector<nlohmann::json> v;
  for (const auto& c : o.coatings)
    for (double mu : o.viscosities)
      for (double jet : o.jets) {
        wp::bed::BedInputs in;
        in.coating = c;
        in.viscosity = mu;
        in.jet_velocity = jet;
        in.time = o.time;
        in.average_from = o.average_from;
        (void)wp::bed::thesis::coating(c, mu);  // unknown coating or negative viscosity: fail before any run
        v.push_back(wp::validation::to_json(in));
      }
  return v;
}

std::string self_exe() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("wetparticles") : p.string();
}

std::string job_command(const nlohmann::json& in, const std::filesystem::path& cache) {
  const auto h = wp::validation::job_hash(in);
  return fmt::format("'{}' bed --coating {} --viscosity {} --jet-velocity {} --time {} --average-from {} --out '{}' "
                     "--result-file '{}' --json > /dev/null",
                     self_exe(), in.at("coating").get<std::string>(), wp::core::format_value(in.at("viscosity")),
                     wp::core::format_value(in.at("jet_velocity")), wp::core::format_value(in.at("time")),
                     wp::core::format_value(in.at("average_from")), (cache / h).string(),
                     (cache / (h + ".json")).string());
}

void write_job_lists(const MatrixOptions& o, const std::vector<nlohmann::json>& inputs) {
  const auto cache = std::filesystem::absolute(o.cache);
  std::string list;
  for (const auto& in : inputs) list += job_command(in, cache) + "\n";
  if (!o.parallel_list.empty()) {
    wp::core::write_file_atomic(o.parallel_list, list);
    std::cerr << "job list: " << o.parallel_list << " (" << inputs.size() << " jobs); run with\n  parallel --jobs N < "
              << o.parallel_list << "   (add --sshloginfile FILE for other machines), then\n  wetparticles bed-matrix "
              << "--merge --cache " << cache.string() << " (same matrix options)\n";
  }
  if (!o.slurm_script.empty()) {
    const std::string list_file = o.slurm_script + ".jobs";
    wp::core::write_file_atomic(list_file, list);
    const std::string script = fmt::format(
        "#!/bin/bash\n#SBATCH --job-name=wp-bed-matrix\n#SBATCH --array=0-{}\n#SBATCH --cpus-per-task=1\n"
        "#SBATCH --time=01:00:00\n# one bed run per array task; merge afterwards with\n"
        "#   wetparticles bed-matrix --merge --cache {} (same matrix options)\nmkdir -p '{}'\n"
        "mapfile -t JOBS < '{}'\neval \"${{JOBS[$SLURM_ARRAY_TASK_ID]}}\"\n",
        inputs.size() - 1, cache.string(), cache.string(), std::filesystem::absolute(list_file).string());
    wp::core::write_file_atomic(o.slurm_script, script);
    std::cerr << "Slurm array script: " << o.slurm_script << " (sbatch it; job lines in " << list_file << ")\n";
  }
}

void merge(const MatrixOptions& o, const std::vector<nlohmann::json>& inputs, const std::vector<nlohmann::json>& results) {
  std::vector<wp::validation::Column> cols{{"coating (C#)", {}},          {"viscosity (Pa s)", {}},
                                           {"jet_velocity (m/s)", {}},    {"mean_bed_height (m)", {}},
                                           {"mean_wet_restitution (-)", {}}, {"mean_collision_velocity (m/s)", {}},
                                           {"impacts (-)", {}}};
  nlohmann::json rows = nlohmann::json::array();
  auto num = [](const nlohmann::json& v) { return v.is_number() ? v.get<double>() : std::nan(""); };
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const auto& in = inputs[k];
    const auto& r = results[k];
    cols[0].values.push_back(std::stod(in.at("coating").get<std::string>().substr(1)));
    cols[1].values.push_back(in.at("viscosity"));
    cols[2].values.push_back(in.at("jet_velocity"));
    cols[3].values.push_back(num(r.at("mean_bed_height")));
    cols[4].values.push_back(num(r.at("mean_wet_restitution")));
    cols[5].values.push_back(num(r.at("mean_collision_velocity")));
    cols[6].values.push_back(num(r.at("impacts")));
    nlohmann::json row = in;
    for (const char* key : {"mean_bed_height", "mean_wet_restitution", "mean_collision_velocity", "impacts",
                            "particle_steps", "wall_seconds"})
      row[key] = r.at(key);
    rows.push_back(row);
  }
  wp::validation::write_csv(o.out, cols);
  if (o.json) std::cout << rows.dump(2) << "\n";
  else std::cout << "merged " << inputs.size() << " runs into " << o.out << "\n";
}

void run_matrix(const MatrixOptions& o) {
  wp::core::require_range("jobs", o.jobs, 1, 1024);
  wp::core::require_positive("time", o.time);
  const auto inputs = matrix_inputs(o);
  if (!o.parallel_list.empty() || !o.slurm_script.empty()) return write_job_lists(o, inputs);
  std::vector<nlohmann::json> results;
  if (o.merge_only) {
    std::vector<std::string> missing;
    for (const auto& in : inputs) {
      auto r = wp::validation::cached_result(o.cache, in);
      if (!r) missing.push_back(in.dump());
      else results.push_back(*r);
    }
    if (!missing.empty())
      throw wp::core::InputError(fmt::format("{} of {} runs are not in {} yet, e.g. {}", missing.size(), inputs.size(),
                                             o.cache, missing.front()));
  } else {
    wp::validation::JobOptions jo;
    jo.workers = o.jobs;
    jo.cache_dir = o.cache;
    if (isatty(STDERR_FILENO))
      jo.progress = [](std::size_t done, std::size_t total) {
        std::cerr << fmt::format("\rbed-matrix: {}/{} runs done", done, total) << (done == total ? "\n" : "") << std::flush;
      };
    const std::filesystem::path data = WP_DATA_DIR;
    results = wp::validation::run_jobs(inputs, [data](const nlohmann::json& in) { return wp::validation::run_bed_job(in, data); }, jo);
  }
  merge(o, inputs, results);
}

void add_bed_matrix(CLI::App& app) {
  auto* sub = app.add_subcommand("bed-matrix", "The Chapter 5 matrix of bed runs (coatings x viscosities x jets)");
  auto o = std::make_shared<MatrixOptions>();
  sub->add_option("--coatings", o->coatings, "Coatings, comma separated")->delimiter(',')->capture_default_str();
  sub->add_option("--viscosities", o->viscosities, "Coating viscosities (Pa s), comma separated")->delimiter(',')->capture_default_str();
  sub->add_option("--jets", o->jets, "Jet velocities (m/s), comma separated")->delimiter(',')->capture_default_str();
  sub->add_option("--time", o->time, "Simulated time of each run (s)")->capture_default_str();
  sub->add_option("--average-from", o->average_from, "Start of the averaging window (s)")->capture_default_str();
  sub->add_option("--jobs", o->jobs, "Worker threads here")->capture_default_str();
  sub->add_option("--cache", o->cache, "Folder of the per-run result files (hash of the inputs)")->capture_default_str();
  sub->add_option("--write-parallel", o->parallel_list, "Write a GNU Parallel job list to this file instead of running");
  sub->add_option("--write-slurm", o->slurm_script, "Write a Slurm array script (and FILE.jobs) instead of running");
  sub->add_flag("--merge", o->merge_only, "Only merge the cached results (after a cluster run)");
  sub->add_option("--out", o->out, "Merged CSV")->capture_default_str();
  sub->add_flag("--json", o->json, "Print the merged rows as JSON");
  sub->callback([o] { run_matrix(*o); });
}

const wp::cli::CommandRegistrar reg("bed-matrix", add_bed_matrix);

}  // namespace

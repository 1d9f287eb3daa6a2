// wetparticles bed: one run of the Chapter 5 wet fluidized bed (reference/bed/bed_run.hpp).
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "bed_jobs.hpp"
#include "bed_output.hpp"
#include "command.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"
#include "framework/csv.hpp"

namespace {

volatile std::sig_atomic_t stop_requested = 0;
extern "C" void on_signal(int) { stop_requested = 1; }  // only sets the flag; the loop acts on it

struct BedOptions {
  std::string coating = "C3";
  double film = 0.0, gas_tolerance = 1e-3, viscosity = 0.0, jet = 42.0, time = 20.0, average_from = 5.0, checkpoint_every = 1.0;
  bool dry = false, json = false, uniform = false;
  std::uint64_t seed = 0;
  std::vector<double> snapshots;
  std::string vtk, checkpoint, resume, out = ".", result_file;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw wp::core::InputError("cannot read the checkpoint file " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string eta_text(double seconds) {
  const auto s = static_cast<long>(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}h{:02}m", s / 3600, (s / 60) % 60) : fmt::format("{}m{:02}s", s / 60, s % 60);
}

void progress_bar(const wp::bed::BedRun& run, double elapsed, long first_step) {
  const double f = static_cast<double>(run.fluid_step()) / static_cast<double>(run.total_fluid_steps());
  const double done_here = static_cast<double>(run.fluid_step() - first_step);
  const double left = static_cast<double>(run.total_fluid_steps() - run.fluid_step());
  const double eta = done_here > 0 ? elapsed / done_here * left : 0.0;
  const int width = 30, filled = static_cast<int>(f * width);
  std::cerr << fmt::format("\r[{}{}] {:5.1f}%  t = {:.3f} / {:.3f} s  ETA {}   ", std::string(static_cast<std::size_t>(filled), '#'),
                           std::string(static_cast<std::size_t>(width - filled), ' '), 100.0 * f, run.time(), run.end_time(),
                           eta_text(eta))
            << std::flush;
}

void write_series(const wp::bed::BedRun& run, const std::filesystem::path& file) {
  std::vector<double> t, h, ke, dp, it;
  for (const auto& s : run.series()) {
    t.push_back(s.time);
    h.push_back(s.mean_height);
    ke.push_back(s.kinetic_energy);
    dp.push_back(s.pressure_drop);
    it.push_back(s.gas_iterations);
  }
  wp::validation::write_csv(file, {{"t (s)", t}, {"mean_height (m)", h}, {"kinetic_energy (J)", ke},
                                   {"pressure_drop (Pa)", dp}, {"gas_iterations (-)", it}});
}

void run_bed(const BedOptions& o, const std::vector<std::string>& given) {
  // First thing: a signal during the setup is acted on at the first fluid step.
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  auto has = [&](const char* name) { return std::find(given.begin(), given.end(), name) != given.end(); };
  wp::bed::BedInputs in;
  in.coating = o.coating;
  if (has("--film")) in.film = o.film;
  in.viscosity = o.viscosity;
  in.jet_velocity = o.jet;
  in.time = o.time;
  in.average_from = o.average_from;
  in.dry = o.dry;
  in.uniform_inlet = o.uniform;
  in.seed = o.seed;
  wp::core::require_positive("checkpoint_every", o.checkpoint_every);
  for (double t : o.snapshots) wp::core::require_range("snapshots", t, 0.0, o.time);
  wp::bed::BedCase c = wp::bed::make_bed_case(in, wp::validation::start_positions(in.seed, WP_DATA_DIR));
  c.gas.tolerance = o.gas_tolerance;
  wp::bed::BedRun run(c.dem, std::move(c.particles), c.gas, c.run);
  if (!o.resume.empty()) run.restore(read_file(o.resume));

  const bool bar = isatty(STDERR_FILENO) != 0;
  const std::filesystem::path out(o.out);
  std::filesystem::create_directories(out);
  auto snaps = o.snapshots;
  std::sort(snaps.begin(), snaps.end());
  std::size_t next_snap = 0;
  while (next_snap < snaps.size() && snaps[next_snap] < run.time() - 1e-12) ++next_snap;  // resumed past them
  const double dtf = c.gas.dt;
  const long ck_every = std::max(1L, std::lround(o.checkpoint_every / dtf));
  const long first_step = run.fluid_step();
  const double first_particle_steps = run.result().particle_steps;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  double last_bar = -1.0;
  auto save_checkpoint = [&] {
    if (!o.checkpoint.empty()) wp::core::write_file_atomic(o.checkpoint, run.checkpoint());
  };
  auto snapshot_due = [&] { return next_snap < snaps.size() && run.time() >= snaps[next_snap] - 0.5 * dtf; };
  while (true) {
    while (snapshot_due()) {
      const std::string tag = fmt::format("{:.4f}", snaps[next_snap]);
      wp::cli::write_bed_snapshot(run, out, tag);
      if (!o.vtk.empty()) wp::cli::write_bed_vtk(run, o.vtk, tag);
      ++next_snap;
    }
    if (run.done()) break;
    run.advance();
    if (run.fluid_step() % ck_every == 0) save_checkpoint();
    if (stop_requested) {
      save_checkpoint();
      if (bar) std::cerr << "\n";
      std::cerr << "interrupted at t = " << run.time() << " s"
                << (o.checkpoint.empty() ? " (no --checkpoint file given: state not saved)\n"
                                         : "; checkpoint written to " + o.checkpoint + " (continue with --resume)\n");
      std::exit(130);
    }
    if (bar && elapsed() - last_bar > 0.25) {
      last_bar = elapsed();
      progress_bar(run, last_bar, first_step);
    }
  }
  if (bar) std::cerr << "\n";
  const double wall = elapsed();
  if (!o.vtk.empty() && snaps.empty()) wp::cli::write_bed_vtk(run, o.vtk, "final");
  save_checkpoint();
  write_series(run, out / "bed_series.csv");
  nlohmann::json r = wp::validation::bed_result_json(run, wall);
  // This process's speed (a resumed run counts only the steps it did itself).
  r["particle_steps_per_second"] = wall > 0 ? (r["particle_steps"].get<double>() - first_particle_steps) / wall : 0.0;
  r["series_csv"] = (out / "bed_series.csv").string();
  r["inputs"] = wp::validation::to_json(in);
  if (has("--gas-tolerance")) r["inputs"]["gas_tolerance"] = o.gas_tolerance;
  // The job-cache record of validation/jobs.hpp, so bed-matrix --merge finds cluster runs.
  if (!o.result_file.empty())
    wp::core::write_file_atomic(o.result_file, nlohmann::json{{"inputs", r["inputs"]}, {"result", r}}.dump(1) + "\n");
  wp::cli::print_result(r, o.json);
}

void add_bed(CLI::App& app) {
  auto* sub = app.add_subcommand("bed", "The Chapter 5 wet fluidized bed: 2D CFD-DEM with the wet restitution");
  auto o = std::make_shared<BedOptions>();
  auto* coating = sub->add_option("--coating", o->coating, "Table 5-3 coating C1..C5")->capture_default_str();
  sub->add_option("--film", o->film, "Coating thickness h (m), instead of --coating")->excludes(coating);
  sub->add_option("--viscosity", o->viscosity, "Coating viscosity (Pa s)")->capture_default_str();
  sub->add_option("--jet-velocity", o->jet, "Jet inlet velocity (m/s)")->capture_default_str();
  sub->add_option("--time", o->time, "Simulated time with gas (s)")->capture_default_str();
  sub->add_option("--average-from", o->average_from, "Start of the averaging window (s)")->capture_default_str();
  sub->add_option("--gas-tolerance", o->gas_tolerance, "SIMPLE continuity residual per fluid step (MFIX: 1e-3)")
      ->capture_default_str();
  sub->add_flag("--uniform-inlet", o->uniform, "Gas through the whole bottom at --jet-velocity (fluidization tests)");
  sub->add_flag("--dry", o->dry, "Dry particles (r 2 mm, rho 2700, e 0.95), no coating");
  sub->add_option("--seed", o->seed, "0: MFIX's start positions; N: the jittered lattice of seed N")->capture_default_str();
  sub->add_option("--snapshots", o->snapshots, "Times (s) of snapshots, comma separated")->delimiter(',');
  sub->add_option("--vtk", o->vtk, "Folder for VTK files (at the snapshot times, else at the end)");
  sub->add_option("--checkpoint", o->checkpoint, "Restart file, written atomically at intervals and on SIGINT/SIGTERM");
  sub->add_option("--checkpoint-every", o->checkpoint_every, "Simulated seconds between checkpoints")->capture_default_str();
  sub->add_option("--resume", o->resume, "Continue from this restart file (same options as the run that wrote it)");
  sub->add_option("--out", o->out, "Folder for the time series and snapshots")->capture_default_str();
  sub->add_option("--result-file", o->result_file, "Also write {inputs, result} to this file (atomically; the bed-matrix cache format)");
  sub->add_flag("--json", o->json, "Print JSON");
  sub->callback([o, sub] {
    std::vector<std::string> given;
    for (const auto* opt : sub->get_options())
      if (opt->count() > 0) given.push_back(opt->get_name());
    run_bed(*o, given);
  });
}

const wp::cli::CommandRegistrar reg("bed", add_bed);

}  // namespace

#include "framework/report.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "framework/scene.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

extern char** environ;  // POSIX: the children get the parent's environment

namespace wp::validation {
namespace {

std::string run_command(const std::string& cmd) {
  std::array<char, 256> buf{};
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) return out;
  while (fgets(buf.data(), static_cast<int>(buf.size()), pipe.get())) out += buf.data();
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// The commit the report comes from, and whether the tree differed from it (report/ excluded).
std::string source_commit() {
  const std::string dir = WP_SOURCE_DIR;
  std::string commit = run_command("git -C '" + dir + "' rev-parse --short=12 HEAD 2>/dev/null");
  if (commit.empty()) return "unknown (not a git checkout)";
  const std::string dirty =
      run_command("git -C '" + dir + "' status --porcelain --untracked-files=no -- . ':!report' 2>/dev/null");
  return dirty.empty() ? commit : commit + " (with uncommitted changes)";
}

json check_to_json(const Check& c) {
  return {{"name", c.name}, {"expected", c.expected}, {"actual", c.actual}, {"tolerance", c.tolerance},
          {"reason", c.reason}, {"pass", c.pass ? json(*c.pass) : json(nullptr)}};
}

json figure_to_json(const Figure& f, const fs::path& dir) {
  json series = json::array();
  for (const auto& s : f.series)
    series.push_back({{"label", s.label}, {"csv", (dir / s.csv).string()}, {"x", s.x}, {"y", s.y}, {"style", s.style}});
  return {{"png", (dir / f.file).string()}, {"title", f.title}, {"xlabel", f.xlabel}, {"ylabel", f.ylabel},
          {"logx", f.logx}, {"logy", f.logy}, {"series", series}};
}

json run_one(const RegisteredScene& scene, const ReproduceOptions& opt, const std::string& commit, json& figures,
             std::vector<std::string>& input_errors) {
  const fs::path dir = opt.out_dir / "scenes" / scene.info.id;
  fs::remove_all(dir);  // the folder holds what this run writes, nothing left from an earlier one
  fs::create_directories(dir);
  SceneContext ctx(scene.info, dir, opt.data_dir, opt.full);
  const auto t0 = std::chrono::steady_clock::now();
  std::string error;
  try {
    scene.run(ctx);
  } catch (const core::InputError& e) {  // a broken data file: the user can fix it, exit 2 at the end
    error = e.what();
    input_errors.push_back(scene.info.id + ": " + error);
  } catch (const std::exception& e) {
    error = e.what();
  }
  const double runtime = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<Check> checks = ctx.checks();
  if (!error.empty()) checks.push_back({"scene ran to completion", "no error", error, "statement", "", false});
  if (checks.empty()) checks.push_back({"scene has checks", "at least one check", "none", "statement", "", false});
  json v = {{"scene", scene.info.id},
            {"title", scene.info.title},
            {"thesis_ref", scene.info.thesis_ref},
            {"status", scene_status(checks)},
            {"checks", json::array()},
            {"runtime_s", runtime},
            {"full", opt.full},
            {"jobs", opt.run_jobs},
            {"commit", commit},
            {"thesis_states", ctx.thesis_text()},
            {"we_got", ctx.got_text()},
            {"figures", json::array()}};
  for (const auto& c : checks) v["checks"].push_back(check_to_json(c));
  v["timings"] = json::array();
  for (const auto& t : ctx.timings())
    v["timings"].push_back({{"run", t.run},
                            {"seconds", t.seconds},
                            {"rel_error", t.rel_error ? json(*t.rel_error) : json(nullptr)},
                            {"reference", t.reference}});
  for (const auto& f : ctx.figures()) {
    v["figures"].push_back(f.file);
    figures.push_back(figure_to_json(f, dir));
  }
  core::write_file_atomic(dir / "verdict.json", v.dump(2) + "\n");
  return v;
}

// A scene's verdict in the output folder, if there is one that parses.
std::optional<json> read_verdict(const ReproduceOptions& opt, const std::string& id) {
  std::ifstream in(opt.out_dir / "scenes" / id / "verdict.json");
  if (!in) return std::nullopt;
  try {
    json v;
    in >> v;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// With --resume: a scene whose verdict was written by this commit in this mode is not run again.
bool already_done(const ReproduceOptions& opt, const std::string& id, const std::string& commit) {
  const auto v = read_verdict(opt, id);
  return v && v->value("commit", "") == commit && v->value("full", !opt.full) == opt.full &&
         commit.find("uncommitted") == std::string::npos;
}

// One child: this binary's `reproduce --child N` for one scene, into the same folder.
pid_t spawn_scene(const ReproduceOptions& opt, const std::string& id) {
  std::vector<std::string> args{opt.self_exe.string(),
                                "reproduce",
                                "--child",
                                std::to_string(opt.jobs),
                                "--no-benchmarks",
                                "--scene",
                                id,
                                "--out",
                                opt.out_dir.string(),
                                "--data",
                                opt.data_dir.string()};
  if (opt.full) args.push_back("--full");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (const int rc = posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ); rc != 0)
    throw std::runtime_error(fmt::format("reproduce --jobs: cannot start {}: error {}", args[0], rc));
  return pid;
}

// The scenes `ids` in child processes, opt.jobs at a time, the longest (by the folder's last verdicts) first, those
// without a verdict before them. Each scene runs alone in its process as it would one after another, so its outputs
// are the same. Adds the scenes that failed to `failed` and returns those whose child did not exit cleanly.
std::vector<std::string> run_children(const ReproduceOptions& opt, std::vector<std::string> ids, int& failed) {
  std::map<std::string, double> last_runtime;  // read once; a scene never run comes first: it may be long
  for (const auto& id : ids) {
    const auto v = read_verdict(opt, id);
    last_runtime[id] = v ? v->value("runtime_s", 0.0) : std::numeric_limits<double>::infinity();
  }
  std::stable_sort(ids.begin(), ids.end(),
                   [&](const auto& a, const auto& b) { return last_runtime.at(a) > last_runtime.at(b); });
  std::map<pid_t, std::string> running;
  std::vector<std::string> broken;
  std::size_t next = 0;
  while (next < ids.size() || !running.empty()) {
    for (; next < ids.size() && running.size() < static_cast<std::size_t>(opt.jobs); ++next) {
      running[spawn_scene(opt, ids[next])] = ids[next];
      if (opt.verbose) std::cerr << "scene " << ids[next] << " ... started\n";
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0 && errno == EINTR) continue;
    if (pid < 0) throw std::runtime_error("reproduce --jobs: waitpid failed");
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::string id = it->second;
    running.erase(it);
    const auto v = read_verdict(opt, id);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !v) {
      broken.push_back(id);
      if (opt.verbose) std::cerr << "scene " << id << " ... did not finish\n";
      continue;
    }
    failed += (*v)["status"] == "fail";
    if (opt.verbose)
      std::cerr << "scene " << id << " ... " << (*v)["status"].get<std::string>()
                << fmt::format(" ({:.2f} s)\n", v->value("runtime_s", 0.0));
  }
  return broken;
}

void draw_figures(const json& figures, const fs::path& out_dir) {
  if (figures.empty()) return;
  const fs::path spec = out_dir / fmt::format("figures.{}.tmp.json", getpid());  // a name of its own per process
  core::write_file_atomic(spec, figures.dump());
  const std::string cmd = std::string(WP_PYTHON) + " '" + std::string(WP_PLOT_SCRIPT) + "' '" + spec.string() + "'";
  if (std::system(cmd.c_str()) != 0) std::cerr << "warning: plotting failed (" << cmd << ")\n";
  fs::remove(spec);
}

// Markdown table cells: a '|' would end the cell.
std::string escape(std::string s) {
  for (std::size_t i = s.find('|'); i != std::string::npos; i = s.find('|', i + 2)) s.replace(i, 1, "\\|");
  return s;
}

std::string cell(const json& j) {
  if (j.is_null()) return "-";
  if (j.is_string()) return escape(j.get<std::string>());
  if (j.is_number_float()) return fmt::format("{:.6g}", j.get<double>());
  if (j.is_object() && j.contains("atol"))
    return fmt::format("atol {:.3g}, rtol {:.3g}", j["atol"].get<double>(), j["rtol"].get<double>());
  return j.dump();
}

std::string status_badge(const std::string& s) {
  return s == "pass" ? "**pass**" : s == "fail" ? "**FAIL**" : "**no-data**";
}

// The benchmarks' table (those whose names start with `prefix`), under its heading; empty without benchmarks.json.
std::string speed_section(const fs::path& bench_json, const std::string& prefix = "") {
  std::ifstream in(bench_json);
  if (!in) return "";
  json b;
  try {
    in >> b;
  } catch (const std::exception&) {
    return "";
  }
  std::string md = "## Speed against error\n\nGoogle Benchmark (`benchmarks/`), Release build, single thread; " +
                   fmt::format("machine: {} x {} MHz CPU, {}.\n", b["context"].value("num_cpus", 0),
                               b["context"].value("mhz_per_cpu", 0), b["context"].value("host_name", "")) +
                   "Error is measured against the tightest reference of each model (the benchmark's `rel_error` "
                   "counter; `-` where the row is a reference itself). Debian's libbenchmark says it was built as "
                   "DEBUG: that is the benchmark library itself, not the code under test.\n\n"
                   "| benchmark | what | CPU time per evaluation | relative error | other counters |\n|---|---|---|---|---|\n";
  static const std::set<std::string> standard = {
      "name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions", "repetition_index",
      "threads", "iterations", "real_time", "cpu_time", "time_unit", "label", "rel_error", "aggregate_name",
      "aggregate_unit", "error_occurred", "error_message"};
  for (const auto& r : b["benchmarks"]) {
    if (r.value("name", "").rfind(prefix, 0) != 0) continue;
    const double t = r.value("cpu_time", 0.0);  // CPU time: the machine may be shared
    const std::string unit = r.value("time_unit", "ns");
    const std::string err = r.contains("rel_error") ? fmt::format("{:.2e}", r["rel_error"].get<double>()) : "-";
    std::string other;
    for (auto it = r.begin(); it != r.end(); ++it)
      if (!standard.count(it.key()) && it->is_number())
        other += fmt::format("{}{} = {:.4g}", other.empty() ? "" : ", ", it.key(), it->get<double>());
    md += fmt::format("| `{}` | {} | {:.4g} {} | {} | {} |\n", r.value("name", ""), escape(r.value("label", "")), t, unit,
                      err, other);
  }
  return md + "\n";
}

// The scenes' whole runs (Timing), after the benchmarks: cost and error side by side, as each scene measured them.
// `page`: where the scenes' sections are ("" for this page).
std::string whole_run_section(const std::vector<json>& verdicts, const std::string& page = "") {
  std::string rows;
  for (const auto& v : verdicts) {
    const int jobs = v.value("jobs", 1);  // the --jobs of the run that wrote the verdict
    const std::string shared = jobs > 1 ? fmt::format(" (reproduce --jobs {})", jobs) : "";
    for (const auto& t : v.value("timings", json::array()))
      rows += fmt::format("| [{0}]({6}#{0}) | {1}{2} | {3:.3g} | {4} | {5} |\n", v["scene"].get<std::string>(),
                          escape(t["run"]), shared, t["seconds"].get<double>(),
                          t["rel_error"].is_null() ? "-" : fmt::format("{:.2e}", t["rel_error"].get<double>()),
                          escape(t["reference"]), page);
  }
  if (rows.empty()) return "";
  return "Whole runs in the scenes (wall time, single-threaded, on the machine and in the run that wrote the "
         "scene's verdict; the error against the reference named, `-` where there is none):\n\n"
         "| scene | run | wall time (s) | relative error | against |\n|---|---|---|---|---|\n" +
         rows + "\n";
}

// Checks passed / checks, of a verdict.
std::string passed(const json& v) {
  int ok = 0;
  for (const auto& c : v["checks"]) ok += c["pass"].is_boolean() && c["pass"].get<bool>();
  return fmt::format("{} / {}", ok, v["checks"].size());
}

// SOLVER.md: the dynamic bridge solver's page (issue 6), its verification ladder in rung order with each rung's
// status, the solver's time-step benchmarks, the ladder's whole runs and its figures; the texts stay in REPORT.md.
void write_solver_page(const ReproduceOptions& opt, const std::vector<RegisteredScene>& all,
                       const std::map<std::string, json>& verdicts, const std::string& commit) {
  std::vector<RegisteredScene> ladder;
  for (const auto& s : all)
    if (!s.info.rung.empty() && verdicts.count(s.info.id)) ladder.push_back(s);
  if (ladder.empty()) return;
  std::stable_sort(ladder.begin(), ladder.end(),
                   [](const auto& a, const auto& b) { return a.info.rung < b.info.rung; });
  std::string md =
      "# The dynamic bridge solver: verification ladder\n\n"
      "Written by `wetparticles reproduce`; produced by commit `" +
      commit +
      "`. The axisymmetric Cahn-Hilliard-Navier-Stokes solver of a liquid bridge between separating "
      "spheres (`reference/rupture/dynamic/`, `wetparticles bridge-dynamic`), checked rung by rung on "
      "problems with known answers. Each scene's text, checks and reasons are in "
      "[REPORT.md](REPORT.md).\n\n"
      "| rung | scene | what it checks | status | checks passed | runtime (s) | mode |\n"
      "|---|---|---|---|---|---|---|\n";
  std::vector<json> ladder_verdicts;
  for (const auto& s : ladder) {
    const json& v = verdicts.at(s.info.id);
    ladder_verdicts.push_back(v);
    md += fmt::format("| {} | [{}](REPORT.md#{}) | {} | {} | {} | {:.3g} | {} |\n", s.info.rung, s.info.id, s.info.id,
                      escape(s.info.title), status_badge(v["status"]), passed(v), v["runtime_s"].get<double>(),
                      v["full"].get<bool>() ? "full" : "fast");
  }
  md += "\n" + speed_section(opt.out_dir / "benchmarks.json", "BM_DynamicBridge") +
        whole_run_section(ladder_verdicts, "REPORT.md");
  md += "## Figures\n\n";
  for (const auto& s : ladder) {
    md += fmt::format("### Rung {} ({})\n\n", s.info.rung, s.info.id);
    for (const auto& f : verdicts.at(s.info.id)["figures"])
      md += fmt::format("![{0}](scenes/{0}/{1})\n\n", s.info.id, f.get<std::string>());
  }
  core::write_file_atomic(opt.out_dir / "SOLVER.md", md);
}

void write_report(const ReproduceOptions& opt, const std::vector<RegisteredScene>& all) {
  std::vector<json> verdicts;
  for (const auto& s : all) {
    std::ifstream in(opt.out_dir / "scenes" / s.info.id / "verdict.json");
    if (!in) continue;
    json v;
    in >> v;
    verdicts.push_back(std::move(v));
  }
  std::map<std::string, json> by_id;
  for (const auto& v : verdicts) by_id[v["scene"].get<std::string>()] = v;
  std::map<std::string, int> counts;
  json summary = {{"commit", source_commit()}, {"scenes", json::array()}};
  for (const auto& v : verdicts) {
    counts[v["status"].get<std::string>()]++;
    summary["scenes"].push_back({{"scene", v["scene"]}, {"status", v["status"]}, {"runtime_s", v["runtime_s"]},
                                 {"full", v["full"]}});
  }
  summary["counts"] = counts;
  core::write_file_atomic(opt.out_dir / "summary.json", summary.dump(2) + "\n");

  std::string md = "# wetparticles: reproduction report\n\n";
  md += "Written by `wetparticles reproduce`; produced by commit `" + summary["commit"].get<std::string>() + "`. ";
  md += fmt::format(
      "{} scenes: {} pass, {} fail, {} no-data. The dynamic bridge solver's verification ladder has a "
      "page of its own: [SOLVER.md](SOLVER.md).\n\n",
      verdicts.size(), counts["pass"], counts["fail"], counts["no-data"]);
  md += "| scene | title | status | runtime (s) | mode |\n|---|---|---|---|---|\n";
  for (const auto& v : verdicts)
    md += fmt::format("| [{0}](#{0}) | {1} | {2} | {3:.3g} | {4} |\n", v["scene"].get<std::string>(),
                      v["title"].get<std::string>(), status_badge(v["status"]), v["runtime_s"].get<double>(),
                      v["full"].get<bool>() ? "full" : "fast");
  const std::string bench = speed_section(opt.out_dir / "benchmarks.json"), runs = whole_run_section(verdicts);
  md += "\n" + (bench.empty() && !runs.empty() ? std::string("## Speed against error\n\n") : bench) + runs;
  for (const auto& v : verdicts) {
    const std::string id = v["scene"];
    md += fmt::format("## {}\n\n**{}** ({}). Status: {}; runtime {:.3g} s.\n\n", id, v["title"].get<std::string>(),
                      v["thesis_ref"].get<std::string>(), status_badge(v["status"]), v["runtime_s"].get<double>());
    for (const auto& f : v["figures"]) md += fmt::format("![{0}](scenes/{0}/{1})\n\n", id, f.get<std::string>());
    if (!v["thesis_states"].empty()) {
      md += "*The thesis states:*\n\n";
      for (const auto& t : v["thesis_states"]) md += "- " + t.get<std::string>() + "\n";
      md += "\n";
    }
    if (!v["we_got"].empty()) {
      md += "*We got:*\n\n";
      for (const auto& t : v["we_got"]) md += "- " + t.get<std::string>() + "\n";
      md += "\n";
    }
    md += "| check | expected | actual | tolerance | pass | reason |\n|---|---|---|---|---|---|\n";
    for (const auto& c : v["checks"])
      md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", escape(c["name"]), cell(c["expected"]),
                        cell(c["actual"]), cell(c["tolerance"]),
                        c["pass"].is_null() ? "no-data" : (c["pass"].get<bool>() ? "yes" : "**no**"),
                        escape(c["reason"]));
    md += "\n";
  }
  core::write_file_atomic(opt.out_dir / "REPORT.md", md);
  write_solver_page(opt, all, by_id, summary["commit"].get<std::string>());
}

// The speed-against-error benchmarks (wp_bench next to the binary) into benchmarks.json, written whole or not at all.
void run_benchmarks(const ReproduceOptions& opt) {
  if (!fs::exists(opt.benchmark_exe)) {
    std::cerr << "benchmarks ... skipped: " << opt.benchmark_exe << " not found (build the wp_bench target)\n";
    return;
  }
  if (opt.verbose) std::cerr << "benchmarks ... " << std::flush;
  const fs::path tmp = opt.out_dir / "benchmarks.json.tmp";
  const std::string cmd = "'" + opt.benchmark_exe.string() +
                          "' --benchmark_min_time=0.05 --benchmark_out_format=json"
                          " --benchmark_out='" +
                          tmp.string() + "' > /dev/null 2>&1";
  if (const int rc = std::system(cmd.c_str()); rc != 0) {
    fs::remove(tmp);
    std::cerr << "\nbenchmarks failed: " << opt.benchmark_exe << " returned " << rc
              << "; benchmarks.json not written\n";
    return;
  }
  fs::rename(tmp, opt.out_dir / "benchmarks.json");
  if (opt.verbose) std::cerr << "done\n";
}

}  // namespace

std::string scene_status(const std::vector<Check>& checks) {
  bool missing = false;
  for (const auto& c : checks) {
    if (c.pass && !*c.pass) return "fail";
    if (!c.pass) missing = true;
  }
  return missing ? "no-data" : "pass";
}

int reproduce(const ReproduceOptions& options) {
  ReproduceOptions opt = options;
  if (opt.data_dir.empty()) opt.data_dir = WP_DATA_DIR;
  const auto all = registered_scenes();
  std::vector<RegisteredScene> chosen;
  for (const auto& id : opt.scene_ids) {
    auto it = std::find_if(all.begin(), all.end(), [&](const auto& s) { return s.info.id == id; });
    if (it == all.end()) {
      std::string known;
      for (const auto& s : all) known += (known.empty() ? "" : ", ") + s.info.id;
      throw core::ParameterError("--scene", id, "{" + known + "}");
    }
    chosen.push_back(*it);
  }
  if (opt.scene_ids.empty()) chosen = all;
  fs::create_directories(opt.out_dir);
  const std::string commit = source_commit();
  json figures = json::array();
  std::vector<std::string> input_errors;
  std::vector<RegisteredScene> pending;
  for (const auto& s : chosen) {
    if (opt.resume && already_done(opt, s.info.id, commit)) {
      if (opt.verbose) std::cerr << "scene " << s.info.id << " ... done before (--resume)\n";
      continue;
    }
    pending.push_back(s);
  }
  int failed = 0;
  std::vector<std::string> broken;  // scenes whose process did not exit cleanly
  if (opt.jobs > 1 && pending.size() > 1) {
    std::vector<std::string> ids;
    for (const auto& s : pending) ids.push_back(s.info.id);
    broken = run_children(opt, ids, failed);  // each child draws its scene's figures
  } else {
    for (const auto& s : pending) {
      if (opt.verbose) std::cerr << "scene " << s.info.id << " ... " << std::flush;
      const json v = run_one(s, opt, commit, figures, input_errors);
      failed += v["status"] == "fail";
      if (opt.verbose)
        std::cerr << v["status"].get<std::string>() << fmt::format(" ({:.2f} s)\n", v["runtime_s"].get<double>());
    }
    draw_figures(figures, opt.out_dir);
  }
  if (!opt.benchmark_exe.empty()) run_benchmarks(opt);
  if (opt.write_report) write_report(opt, all);  // with what finished, before any error below
  if (!broken.empty()) {
    std::string list;
    for (const auto& id : broken) list += (list.empty() ? "" : ", ") + id;
    throw std::runtime_error("reproduce --jobs: scene(s) " + list + " did not finish (their errors are above)");
  }
  if (!input_errors.empty()) {
    std::string msg = "bad input data:";
    for (const auto& e : input_errors) msg += "\n  " + e;
    throw core::InputError(msg);
  }
  return failed;
}

}  // namespace wp::validation

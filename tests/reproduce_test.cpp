// The reproduce pipeline: verdict schema, summary, bad data files, unknown scenes and scenes run at once.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "framework/report.hpp"
#include "framework/scene.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using wp::test::run_cli;

namespace {
fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("wp_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A data folder whose fig2-8 digitization has a short third line (a row of 1 cell under a header of 2).
fs::path broken_digitization(const std::string& name) {
  const fs::path data = fresh_dir(name);
  fs::create_directories(data / "fig2-8");
  std::ofstream(data / "fig2-8" / "pitois2000_rupture_energy.csv") << "V,W\n0.01,0.45\n0.1\n";
  return data;
}
}  // namespace

TEST(Reproduce, WritesVerdictSummaryAndReport) {
  const fs::path out = fresh_dir("out");
  const auto r = run_cli("reproduce --scene fig2-8 --no-benchmarks --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(out / "scenes" / "fig2-8" / "verdict.json");
  const auto v = nlohmann::json::parse(in);
  for (const char* k : {"scene", "status", "checks", "runtime_s"}) EXPECT_TRUE(v.contains(k)) << k;
  for (const auto& c : v["checks"])
    for (const char* k : {"name", "expected", "actual", "tolerance", "reason", "pass"}) EXPECT_TRUE(c.contains(k)) << k;
  EXPECT_EQ(v["status"], "no-data");  // the Pitois rupture energies are not shipped: never a silent pass
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "REPORT.md"));
  EXPECT_TRUE(fs::exists(out / "scenes" / "fig2-8" / "rupture_energy.csv"));
  fs::remove_all(out);
}

TEST(Reproduce, SuppliedDigitizationIsCompared) {
  const fs::path data = fresh_dir("data"), out = fresh_dir("out2");
  fs::create_directories(data / "fig2-8");
  std::ofstream(data / "fig2-8" / "pitois2000_rupture_energy.csv") << "# test digitization\nV,W\n0.01,0.45\n0.1,1.2\n";
  const auto r = run_cli("reproduce --scene fig2-8 --no-benchmarks --data " + data.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(out / "scenes" / "fig2-8" / "verdict.json");
  const auto v = nlohmann::json::parse(in);
  EXPECT_NE(v["status"], "no-data");
  fs::remove_all(data);
  fs::remove_all(out);
}

TEST(Reproduce, BrokenDataFileExitsTwoNamingFileAndLine) {
  const fs::path data = broken_digitization("bad"), out = fresh_dir("out3");
  const auto r = run_cli("reproduce --scene fig2-8 --no-benchmarks --data " + data.string() + " --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("pitois2000_rupture_energy.csv:3: row has 1 cells, header has 2"), std::string::npos) << r.out;
  fs::remove_all(data);
  fs::remove_all(out);
}

TEST(Reproduce, UnknownSceneIsBadInput) {
  const auto r = run_cli("reproduce --scene no-such-scene --no-benchmarks --out /tmp/wp_unused");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("--scene = no-such-scene is outside the allowed range {"), std::string::npos) << r.out;
}

TEST(Reproduce, StatusRule) {
  using wp::validation::Check;
  EXPECT_EQ(wp::validation::scene_status({Check{"a", 1, 1, 0, "", true}}), "pass");
  EXPECT_EQ(wp::validation::scene_status({Check{"a", 1, 1, 0, "", true}, Check{"b", 1, nullptr, nullptr, "", {}}}),
            "no-data");
  EXPECT_EQ(wp::validation::scene_status({Check{"a", 1, 2, 0, "", false}, Check{"b", 1, nullptr, nullptr, "", {}}}),
            "fail");
}

namespace {
// A scene of this test only: two whole runs, one with an error and one without.
void whole_runs(wp::validation::SceneContext& ctx) {
  ctx.timing({"a run", 1.5, 2.5e-3, "a reference"});
  ctx.timing({"the reference run", 12.0, std::nullopt, "none: it is the reference"});
  ctx.check_true("ran", "yes", "yes", true, "");
}
WP_REGISTER_SCENE(wp::validation::SceneInfo{"test-whole-runs", "whole runs", "none"}, whole_runs);
}  // namespace

TEST(Reproduce, WholeRunsReachTheSpeedTable) {
  const fs::path out = fresh_dir("runs");
  wp::validation::ReproduceOptions opt;
  opt.scene_ids = {"test-whole-runs"};
  opt.out_dir = out;
  opt.verbose = false;
  ASSERT_EQ(wp::validation::reproduce(opt), 0);
  std::ifstream in(out / "scenes" / "test-whole-runs" / "verdict.json");
  const auto v = nlohmann::json::parse(in);
  ASSERT_EQ(v["timings"].size(), 2u);
  EXPECT_EQ(v["timings"][1]["rel_error"], nullptr);
  const std::string md = read_text(out / "REPORT.md");
  EXPECT_NE(md.find("## Speed against error"), std::string::npos);  // no benchmarks: the section still opens
  EXPECT_NE(md.find("| [test-whole-runs](#test-whole-runs) | a run | 1.5 | 2.50e-03 | a reference |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| the reference run | 12 | - | none: it is the reference |"), std::string::npos) << md;
  fs::remove_all(out);
}

namespace {
// Every file of a scene folder, by name, with the verdict less what depends on the run (its wall time and --jobs).
std::map<std::string, std::string> scene_files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::string text = read_text(e.path());
    if (e.path().filename() == "verdict.json") {
      auto v = nlohmann::json::parse(text);
      v.erase("runtime_s"), v.erase("jobs");
      text = v.dump();
    }
    files[e.path().filename().string()] = text;
  }
  return files;
}
}  // namespace

TEST(Reproduce, JobsGiveTheSameOutputs) {
  const fs::path one = fresh_dir("jobs1"), two = fresh_dir("jobs2");
  const std::string scenes = " --no-benchmarks --scene fig2-3 --scene fig4-6 --scene fig2-8 --out ";
  ASSERT_EQ(run_cli("reproduce" + scenes + one.string()).status, 0);
  const auto r = run_cli("reproduce --jobs 2" + scenes + two.string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* id : {"fig2-3", "fig4-6", "fig2-8"}) {
    const auto a = scene_files(one / "scenes" / id), b = scene_files(two / "scenes" / id);
    EXPECT_GT(a.size(), 1u) << id;
    for (const auto& [name, text] : a) {  // bitwise: CSVs, figures and the verdicts' checks and texts
      const auto it = b.find(name);
      EXPECT_TRUE(it != b.end() && it->second == text) << id << "/" << name << " differs or is missing";
    }
    EXPECT_EQ(a.size(), b.size()) << id;
  }
  std::ifstream in(two / "scenes" / "fig2-3" / "verdict.json");
  EXPECT_EQ(nlohmann::json::parse(in)["jobs"], 2);
  EXPECT_TRUE(fs::exists(two / "REPORT.md"));
  fs::remove_all(one);
  fs::remove_all(two);
}

TEST(Reproduce, JobsPassOnAChildsError) {
  const fs::path data = broken_digitization("badj"), out = fresh_dir("outj");
  const auto r = run_cli("reproduce --jobs 2 --scene fig2-8 --scene fig4-6 --no-benchmarks --data " + data.string() +
                         " --out " + out.string());
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("pitois2000_rupture_energy.csv:3: row has 1 cells"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("scene(s) fig2-8 did not finish"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out / "REPORT.md"));  // written with what finished, before the error
  EXPECT_TRUE(fs::exists(out / "scenes" / "fig4-6" / "verdict.json"));
  fs::remove_all(data);
  fs::remove_all(out);
}

TEST(Reproduce, JobsOutOfRangeIsBadInput) {
  const auto r = run_cli("reproduce --jobs 0 --no-benchmarks --out /tmp/wp_unused");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("--jobs = 0 is outside the allowed range [1, 1024]"), std::string::npos) << r.out;
}

namespace {
void ladder_rung(wp::validation::SceneContext& ctx) { ctx.check_true("ran", "yes", "yes", true, ""); }
WP_REGISTER_SCENE(wp::validation::SceneInfo{"test-ladder-rung", "a rung", "none", "9z"}, ladder_rung);
}  // namespace

TEST(Reproduce, LadderScenesGetTheSolverPage) {
  const fs::path out = fresh_dir("ladder");
  wp::validation::ReproduceOptions opt;
  opt.scene_ids = {"test-ladder-rung", "test-whole-runs"};
  opt.out_dir = out;
  opt.verbose = false;
  ASSERT_EQ(wp::validation::reproduce(opt), 0);
  const std::string md = read_text(out / "SOLVER.md");
  EXPECT_NE(md.find("| 9z | [test-ladder-rung](REPORT.md#test-ladder-rung) | a rung | **pass** | 1 / 1 |"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("test-whole-runs"), std::string::npos) << md;  // no rung: not on the page
  fs::remove_all(out);
}

// The reproduce pipeline: verdict schema, summary, bad data files and unknown scenes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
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
  const fs::path data = fresh_dir("bad"), out = fresh_dir("out3");
  fs::create_directories(data / "fig2-8");
  std::ofstream(data / "fig2-8" / "pitois2000_rupture_energy.csv") << "V,W\n0.01,0.45\n0.1\n";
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
  std::ifstream md_in(out / "REPORT.md");
  const std::string md((std::istreambuf_iterator<char>(md_in)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("## Speed against error"), std::string::npos);  // no benchmarks: the section still opens
  EXPECT_NE(md.find("| [test-whole-runs](#test-whole-runs) | a run | 1.5 | 2.50e-03 | a reference |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| the reference run | 12 | - | none: it is the reference |"), std::string::npos) << md;
  fs::remove_all(out);
}

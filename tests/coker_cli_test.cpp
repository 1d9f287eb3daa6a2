// wetparticles coker: JSON keys and values, dry results, bad input (exit 2 and the exact message).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support.hpp"

using wp::test::run_cli;

namespace {
nlohmann::json json_of(const std::string& args) {
  const auto r = run_cli("coker " + args + " --json");
  EXPECT_EQ(r.status, 0) << r.out;
  return nlohmann::json::parse(r.out);
}
}  // namespace

TEST(CokerCli, ThesisNodeWithPrintedRoughness) {
  const auto j = json_of("--temperature-c 503 --film-um 30 --roughness-um 8.3 --collision-velocity 0.5");
  EXPECT_EQ(j["model"], "thesis correlation (3-4)");
  EXPECT_NEAR(j["peak_critical_velocity"].get<double>(), 2.5073, 1e-4);
  EXPECT_NEAR(j["grid_peak_normalized_time"].get<double>(), 0.07, 1e-12);
  EXPECT_NEAR(j["peak_normalized_time"].get<double>(), 0.0702, 1e-4);
  EXPECT_NEAR(j["grid_last_sticky_normalized_time"].get<double>(), 0.22, 1e-12);
  EXPECT_GT(j["last_sticky_normalized_time"].get<double>(), 0.22);
  EXPECT_NEAR(j["viscosity_at_peak"].get<double>(), 2.117, 1e-3);
  EXPECT_GT(j["film_at_peak"].get<double>(), 8.3e-6);
  EXPECT_EQ(j["outcome"], "coalesce");
  EXPECT_NEAR(j["max_agglomerate_radius"].get<double>(), 75e-6 * 2.5073 / 0.5, 1e-8);
  EXPECT_NEAR(j["particles_per_agglomerate"].get<double>(), 63.0, 0.2);
}

TEST(CokerCli, BetweenNodesUsesArrheniusAndReboundIsOnePrimary) {
  const auto j = json_of("--temperature-c 450 --film-um 20 --collision-velocity 2 --time 0.03");
  EXPECT_EQ(j["model"], "fitted Arrhenius");
  EXPECT_EQ(j["outcome"], "rebound");
  EXPECT_EQ(j["outcome_basis"], "critical velocity at --time");
  EXPECT_EQ(j["particles_per_agglomerate"].get<double>(), 1.0);
  EXPECT_EQ(j["at_time"]["state"], "wet");
}

TEST(CokerCli, ThinFilmIsDryNotNaN) {
  const auto j = json_of("--temperature-c 530 --film-um 5 --time 1.5");
  EXPECT_FALSE(j["sticky"].get<bool>());
  EXPECT_EQ(j["peak_critical_velocity"].get<double>(), 0.0);
  EXPECT_EQ(j["at_time"]["state"], "dry: past the dry-out time");
}

TEST(CokerCli, TemperatureOutsideRange) {
  const auto r = run_cli("coker --temperature-c 600 --film-um 30");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out,
            "error: --temperature-c = 600 is outside the allowed range [400, 530] (the thesis's data; pass "
            "--extrapolate to go beyond)\n");
  const auto j = json_of("--temperature-c 600 --film-um 30 --extrapolate");
  EXPECT_EQ(j["model"], "extrapolated Arrhenius");
}

TEST(CokerCli, BadValuesExitTwoWithTheParameter) {
  auto r = run_cli("coker --temperature-c 503 --film-um 0");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "error: --film-um = 0 is outside the allowed range (0, 75)\n");
  r = run_cli("coker --temperature-c 503 --film-um 30 --collision-velocity -1");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "error: --collision-velocity = -1 is outside the allowed range (0, inf)\n");
  r = run_cli("coker --temperature-c 503 --film-um 30 --time -0.5");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "error: --time = -0.5 is outside the allowed range [0, inf)\n");
  r = run_cli("coker --film-um 30");
  EXPECT_EQ(r.status, 2);
}

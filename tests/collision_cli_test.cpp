// The collision command: JSON keys, and exit status 2 with a clear message on bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support.hpp"

using wp::test::run_cli;

TEST(CollisionCli, JsonHasTheDocumentedKeys) {
  const auto r = run_cli("collision --velocity 0.5 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"critical_velocity", "critical_velocity_numerical", "critical_velocity_viscous_limit",
                          "critical_velocity_capillary_limit", "critical_stokes_2_24", "critical_stokes_2_29",
                          "critical_stokes_2_30", "capillary_number", "rupture_distance", "stokes_number",
                          "wet_restitution", "wet_restitution_numerical", "viscous_work", "capillary_work",
                          "contact_loss"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j["wet_restitution"].get<double>(), 0.0);
}

TEST(CollisionCli, BadInputExitsTwoWithMessage) {
  const std::pair<const char*, const char*> cases[] = {
      {"collision --radius -1e-3", "radius = -0.001 is outside the allowed range (0, inf)"},
      {"collision --restitution 1.5", "restitution = 1.5 is outside the allowed range (0, 1]"},
      {"collision --film 4e-6", "film = 4e-06 is outside the allowed range (roughness = 5e-06, inf)"},
      {"collision --contact-angle-deg 90", "--contact-angle-deg = 90 is outside the allowed range [0, 90)"},
      {"collision --viscosity nan", "viscosity = nan is outside the allowed range [0, inf)"},
      {"collision --velocity 0", "velocity = 0 is outside the allowed range (0, inf)"},
      {"collision --radius 1e-3x", "--radius"},
      {"collision --no-such-option", "no-such-option"},
      {"collision --final-separation sideways", "--final-separation"},
  };
  for (const auto& [args, msg] : cases) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(msg), std::string::npos) << args << "\n" << r.out;
  }
}

TEST(Cli, HelpDocumentsUnitsAndDefaults) {
  const auto r = run_cli("collision --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("Particle radius R (m)"), std::string::npos);
  EXPECT_NE(r.out.find("0.001"), std::string::npos);  // the default radius
  EXPECT_EQ(run_cli("--help").status, 0);
}

// The bed DEM's failure modes, determinism, save/load and bad input (library and `settle` CLI).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "bed/dem.hpp"
#include "bed/positions.hpp"
#include "core/error.hpp"
#include "support.hpp"

using namespace wp;

namespace {

// Centres 4.2 mm apart (0.2 mm gaps): contacts form within a few hundred steps.
bed::Particles lattice(int columns, int rows) {
  bed::Lattice l;
  l.columns = columns;
  l.rows = rows;
  l.spacing = 4.2e-3;
  l.origin = 2.5e-3;
  l.jitter = 0.1e-3;
  const auto pos = bed::lattice_positions(l);
  return bed::make_spheres(pos.x, pos.y, 2e-3, 2700.0);
}

bool same_state(const bed::Dem& a, const bed::Dem& b) {
  const auto &p = a.particles(), &q = b.particles();
  return p.x == q.x && p.y == q.y && p.vx == q.vx && p.vy == q.vy && p.omega == q.omega && a.time() == b.time() &&
         a.steps() == b.steps() && a.impact_stats().impacts == b.impact_stats().impacts &&
         a.impact_stats().sum_normal_velocity == b.impact_stats().sum_normal_velocity;
}

std::string solver_message(bed::Dem& d, int steps, double dt) {
  try {
    for (int k = 0; k < steps; ++k) d.step(dt);
  } catch (const core::SolverError& e) {
    return e.what();
  }
  return "no SolverError";
}

std::string parameter_message(const bed::DemParams& p) {
  try {
    bed::Dem d(p, lattice(2, 2));
  } catch (const core::ParameterError& e) {
    return e.what();
  }
  return "no ParameterError";
}

}  // namespace

TEST(BedDemErrors, NanStopsTheRunNamingStepTimeAndParticle) {
  bed::Dem d(bed::DemParams{}, lattice(4, 4));
  for (int k = 0; k < 10; ++k) d.step(1e-5);
  d.particles().vx[5] = std::numeric_limits<double>::quiet_NaN();
  const std::string m = solver_message(d, 1, 1e-5);
  EXPECT_NE(m.find("DEM step 11 "), std::string::npos) << m;
  EXPECT_NE(m.find("t = 0.0001"), std::string::npos) << m;
  EXPECT_NE(m.find("non-finite state at particle 5 "), std::string::npos) << m;
}

TEST(BedDemErrors, OverlapBeyondTheRadiusStopsTheRun) {
  bed::Particles q = bed::make_spheres({0.05, 0.0515}, {0.3, 0.3}, 2e-3, 2700.0);  // 2.5 mm overlap > r
  bed::Dem d(bed::DemParams{}, q);
  const std::string m = solver_message(d, 1, 1e-5);
  EXPECT_NE(m.find("DEM step 1 (t = 0 s): overlap beyond a radius with a neighbour at particle 0"), std::string::npos)
      << m;
  // a particle thrown through the floor: its overlap with the wall passes its radius
  bed::Particles f = bed::make_spheres({0.05}, {0.0021}, 2e-3, 2700.0);
  f.vy[0] = -500.0;
  bed::Dem w(bed::DemParams{}, f);
  const std::string mw = solver_message(w, 3, 1e-5);
  EXPECT_NE(mw.find("overlap beyond its radius with a wall at particle 0"), std::string::npos) << mw;
}

TEST(BedDem, TwoRunsAreBitwiseEqual) {
  bed::Dem a(bed::DemParams{}, lattice(10, 12)), b(bed::DemParams{}, lattice(10, 12));
  for (int k = 0; k < 4000; ++k) {
    a.step(1.3e-5);
    b.step(1.3e-5);
  }
  EXPECT_GT(a.impact_stats().impacts, 50);
  EXPECT_TRUE(same_state(a, b));
}

TEST(BedDem, SaveLoadContinuesBitwiseIdentically) {
  bed::DemParams p;
  p.contact.friction = 0.3;
  bed::Dem a(p, lattice(10, 12));
  for (int k = 0; k < 5000; ++k) a.step(1.3e-5);
  ASSERT_GT(a.contacts(), 20);  // contact history is live at the save
  std::stringstream saved;
  a.save(saved);
  bed::Dem b(p, lattice(10, 12));
  b.load(saved);
  EXPECT_TRUE(same_state(a, b));
  for (int k = 0; k < 3000; ++k) {
    a.step(1.3e-5);
    b.step(1.3e-5);
  }
  EXPECT_TRUE(same_state(a, b));
  EXPECT_EQ(a.spring_energy(), b.spring_energy());
}

TEST(BedDemErrors, LoadRefusesAForeignOrBrokenState) {
  bed::Dem a(bed::DemParams{}, lattice(3, 3));
  std::stringstream s;
  a.save(s);
  bed::DemParams other;
  other.contact.kn = 800.0;
  bed::Dem b(other, lattice(3, 3));
  EXPECT_THROW(b.load(s), core::InputError);
  std::stringstream garbage("not a state");
  EXPECT_THROW(a.load(garbage), core::InputError);
  std::string truncated = [&] {
    std::stringstream t;
    a.save(t);
    return t.str().substr(0, 200);
  }();
  std::stringstream tr(truncated);
  EXPECT_THROW(a.load(tr), core::InputError);
  for (int k = 0; k < 3; ++k) a.step(1e-5);  // a failed load left a usable state
  EXPECT_EQ(a.steps(), 3);
}

TEST(BedDemErrors, BadParametersAreNamed) {
  bed::DemParams p;
  p.contact.kn = -1.0;
  EXPECT_EQ(parameter_message(p), "kn = -1 is outside the allowed range (0, inf)");
  p = {};
  p.contact.restitution = 1.5;
  EXPECT_EQ(parameter_message(p), "restitution = 1.5 is outside the allowed range (0, 1]");
  p.contact.restitution = 0.0;
  EXPECT_EQ(parameter_message(p), "restitution = 0 is outside the allowed range (0, 1]");
  p = {};
  p.contact.friction = -0.1;
  EXPECT_EQ(parameter_message(p), "friction = -0.1 is outside the allowed range [0, inf)");
  bed::Particles q = lattice(2, 2);
  q.x[3] = 0.001;  // closer to the wall than its radius
  EXPECT_THROW(bed::Dem(bed::DemParams{}, q), core::ParameterError);
}

TEST(BedDemErrors, TimeStepAboveTheStabilityLimitIsRefused) {
  bed::Dem d(bed::DemParams{}, lattice(2, 2));
  try {
    d.step(1e-3);
    FAIL() << "no throw";
  } catch (const core::ParameterError& e) {
    EXPECT_EQ(e.parameter(), "dt");
    EXPECT_EQ(e.value(), "0.001");
    EXPECT_NE(std::string(e.what()).find("(the stability limit)"), std::string::npos);
  }
  EXPECT_THROW(d.step(0.0), core::ParameterError);
  EXPECT_THROW(d.step(-1e-6), core::ParameterError);
  EXPECT_EQ(d.steps(), 0);
}

TEST(BedDemCli, SettleReportsTheBedAndRefusesBadInput) {
  const auto dir = std::filesystem::temp_directory_path() / "wp_bed_dem_cli_test";
  std::filesystem::create_directories(dir);
  const auto csv = (dir / "p.csv").string();
  {
    std::ofstream f(csv);
    f << "# test positions\nx_m,y_m\n0.05,0.01\n0.0545,0.012\n0.1,0.05\n";
  }
  const auto ok = test::run_cli("settle --positions " + csv + " --time 0.05 --json");
  EXPECT_EQ(ok.status, 0) << ok.out;
  for (const char* key : {"mean_height", "max_height", "contacts_per_particle", "kinetic_energy",
                          "particle_steps_per_second"})
    EXPECT_NE(ok.out.find(std::string("\"") + key + "\""), std::string::npos) << key;

  auto bad = test::run_cli("settle --positions " + csv + " --kn -5");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("error: kn = -5 is outside the allowed range (0, inf)"), std::string::npos) << bad.out;
  bad = test::run_cli("settle --positions " + csv + " --restitution 1.2");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("error: restitution = 1.2 is outside the allowed range (0, 1]"), std::string::npos) << bad.out;
  bad = test::run_cli("settle --positions " + csv + " --dt 0.01");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("error: --dt = 0.01 is outside the allowed range (0, "), std::string::npos) << bad.out;
  bad = test::run_cli("settle --positions " + (dir / "missing.csv").string());
  EXPECT_EQ(bad.status, 2) << bad.out;
  std::filesystem::remove_all(dir);
}

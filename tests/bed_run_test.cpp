// The coupled driver: terminal velocity of one particle in quiescent gas, determinism, and
// checkpoint/resume giving the same bits as an uninterrupted run; the matrix runner and VTK.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "bed/bed_case.hpp"
#include "bed/bed_run.hpp"
#include "bed/coupling.hpp"
#include "bed_jobs.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "support.hpp"

namespace {
using namespace wp::bed;

BedRun small_run(double time) {
  BedInputs in = thesis::table_5_2();
  in.viscosity = 0.01;
  in.time = time;
  in.average_from = 0.0;
  BedCase c = make_bed_case(in, wp::validation::start_positions(0, WP_DATA_DIR_FOR_TESTS));
  c.run.settle_steps = 50;
  return BedRun(c.dem, std::move(c.particles), c.gas, c.run);
}

// One sphere released in still gas (mu = 0.2 Pa s keeps Re < 1 and the relaxation time at
// ~10 ms; the gas is hydrostatic and held still, one-way coupling) must reach the speed at which
// Gidaspow's drag balances weight minus buoyancy: K(w) w = (m - rho_g V) g, K = beta V / eps_s
// at its cell's voidage. (In the two-way coupled bed the particle's own drag reaction also sets
// the gas of its cell moving, so the fall speed differs by a few per cent from this.)
TEST(BedRun, SingleParticleReachesGidaspowTerminalVelocity) {
  const double r = 2e-3, rho = 2700.0;
  GasParams gp;
  gp.viscosity = 0.2;
  gp.jet_velocity = 0.0;
  gp.initial_velocity = 0.0;
  gp.tolerance = 1e-12;
  gp.max_iterations = 200;
  Gas gas(gp);
  const std::vector<double> still(static_cast<std::size_t>(gas.cells()), 1.0);
  GasSources none{std::vector<double>(still.size(), 0.0), std::vector<double>(still.size(), 0.0),
                  std::vector<double>(still.size(), 0.0)};
  for (int n = 0; n < 3; ++n) gas.step(still, none);  // hydrostatic
  Dem dem(DemParams{}, make_spheres({0.075}, {0.75}, r, rho));
  Coupling coupling(gp, dem.particles().radius);
  const double dt = dem.stable_time_step();
  for (double t = 0.0; t < 0.15; t += dt) {
    coupling.update(gas, dem.particles());
    dem.step(dt);
  }
  const auto& q = dem.particles();
  const auto c = static_cast<std::size_t>(coupling.cell_of()[0]);
  const double V = 4.0 / 3.0 * wp::core::pi * r * r * r, m = rho * V;
  const double eps = coupling.voidage()[c];
  EXPECT_GT(eps, 0.8);  // Wen-Yu branch
  // Solve K(w) w = (m - rho_g V) g by bisection (K w grows with w).
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double f = gidaspow_beta_over_eps_s(eps, mid, 2 * r, gp.density, gp.viscosity) * V * mid - (m - gp.density * V) * 9.81;
    (f > 0 ? hi : lo) = mid;
  }
  const double wt = 0.5 * (lo + hi);
  EXPECT_NEAR(-q.vy[0], wt, 1e-6 * wt);  // 15 relaxation times: the transient is below e^-15
  EXPECT_NEAR(q.vx[0], 0.0, 1e-12);      // symmetric: no sideways drift
}

TEST(BedRun, SameInputsSameBits) {
  BedRun a = small_run(0.01), b = small_run(0.01);
  a.run_to_end();
  b.run_to_end();
  EXPECT_TRUE(a.checkpoint() == b.checkpoint());
  EXPECT_EQ(a.result().mean_bed_height, b.result().mean_bed_height);
  EXPECT_GT(a.result().impacts, 0);
}

TEST(BedRun, ResumeGivesTheUninterruptedBits) {
  BedRun whole = small_run(0.015);
  whole.run_to_end();
  BedRun first = small_run(0.015);
  for (int n = 0; n < 13; ++n) first.advance();
  const std::string ck = first.checkpoint();
  BedRun second = small_run(0.015);  // a fresh process would build the same case, then restore
  second.restore(ck);
  EXPECT_EQ(second.fluid_step(), 13);
  second.run_to_end();
  EXPECT_TRUE(second.checkpoint() == whole.checkpoint());
  const BedResult a = whole.result(), b = second.result();
  EXPECT_EQ(a.mean_bed_height, b.mean_bed_height);
  EXPECT_EQ(a.mean_wet_restitution, b.mean_wet_restitution);
  EXPECT_EQ(a.mean_collision_velocity, b.mean_collision_velocity);
  EXPECT_EQ(a.impacts, b.impacts);
  EXPECT_EQ(whole.series().size(), second.series().size());
}

TEST(BedRun, RestoreRejectsAnotherRun) {
  BedRun a = small_run(0.01), b = small_run(0.02);
  EXPECT_THROW(b.restore(a.checkpoint()), wp::core::InputError);
  EXPECT_THROW(b.restore("not a checkpoint"), wp::core::InputError);
}

// SIGINT part-way (the handler sets a flag, the loop writes the checkpoint), then --resume: the
// result equals the uninterrupted run's (if the run finished before the signal, the resume
// starts from its final checkpoint and the comparison still holds).
TEST(BedRun, CliInterruptAndResumeMatchUninterrupted) {
  const auto dir = std::filesystem::temp_directory_path() / "wp_bed_run_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string common = " --time 0.04 --average-from 0.01 --viscosity 0.01 --json --out " + dir.string();
  auto r = wp::test::run_cli("bed" + common);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto whole = nlohmann::json::parse(r.out);
  const std::string ck = (dir / "ck.bin").string();
  const bool sanitized = wp::test::sanitized();  // 3-10x slower start-up
  const std::string cmd = std::string(sanitized ? "timeout -s INT 2 " : "timeout -s INT 0.4 ") + std::string(WP_CLI) + " bed" + common + " --checkpoint " + ck +
                          " --checkpoint-every 10 > /dev/null 2>&1";
  const int st = std::system(cmd.c_str());
  ASSERT_TRUE(std::filesystem::exists(ck)) << "status " << st;
  r = wp::test::run_cli("bed" + common + " --resume " + ck);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto resumed = nlohmann::json::parse(r.out);
  for (const char* key : {"mean_bed_height", "mean_wet_restitution", "mean_collision_velocity", "impacts", "particle_steps"})
    EXPECT_EQ(whole[key], resumed[key]) << key;
}

TEST(BedRun, MatrixRunsCachesAndWritesJobLists) {
  const auto dir = std::filesystem::temp_directory_path() / "wp_bed_matrix_test";
  std::filesystem::remove_all(dir);
  const std::string m = " --coatings C1,C3 --viscosities 0.01 --jets 42 --time 0.004 --average-from 0 --cache " +
                        (dir / "cache").string() + " --out " + (dir / "m.csv").string();
  auto r = wp::test::run_cli("bed-matrix --jobs 2 --json" + m);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto rows = nlohmann::json::parse(r.out);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]["coating"], "C1");
  EXPECT_EQ(rows[1]["coating"], "C3");
  // merge-only now finds every run in the cache, with the same numbers
  r = wp::test::run_cli("bed-matrix --merge --json" + m);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto merged = nlohmann::json::parse(r.out);
  EXPECT_EQ(merged[1]["mean_bed_height"], rows[1]["mean_bed_height"]);
  r = wp::test::run_cli("bed-matrix --write-parallel " + (dir / "jobs.txt").string() + " --write-slurm " +
                        (dir / "array.sh").string() + m);
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream jobs(dir / "jobs.txt");
  int lines = 0;
  for (std::string line; std::getline(jobs, line);) {
    ++lines;
    EXPECT_NE(line.find(" bed --coating C"), std::string::npos);
  }
  EXPECT_EQ(lines, 2);
  EXPECT_TRUE(std::filesystem::exists(dir / "array.sh"));
}

// The VTK files read back by VTK itself (Debian python3-vtk9), when it is installed.
TEST(BedRun, VtkFilesReadBackWithVtk) {
  if (std::system((std::string(WP_PYTHON) + " -c 'import vtk' > /dev/null 2>&1").c_str()) != 0) GTEST_SKIP() << "python3-vtk9 not installed";
  const auto dir = std::filesystem::temp_directory_path() / "wp_bed_vtk_test";
  std::filesystem::remove_all(dir);
  auto r = wp::test::run_cli("bed --time 0.002 --average-from 0 --vtk " + (dir / "vtk").string() + " --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string py =
      "import vtk\n"
      "p = vtk.vtkPolyDataReader(); p.SetFileName('" + (dir / "vtk" / "particles_final.vtk").string() + "'); p.Update()\n"
      "d = p.GetOutput(); assert d.GetNumberOfPoints() == 2400, d.GetNumberOfPoints()\n"
      "assert abs(d.GetPointData().GetArray('radius').GetValue(0) - 2.1e-3) < 1e-12\n"
      "g = vtk.vtkRectilinearGridReader(); g.SetFileName('" + (dir / "vtk" / "gas_final.vtk").string() + "'); g.Update()\n"
      "o = g.GetOutput(); assert o.GetNumberOfCells() == 675, o.GetNumberOfCells()\n"
      "e = o.GetCellData().GetArray('voidage'); assert 0 < e.GetRange()[0] <= e.GetRange()[1] <= 1\n"
      "print('vtk ok')\n";
  std::ofstream(dir / "check.py") << py;
  EXPECT_EQ(std::system((std::string(WP_PYTHON) + " " + (dir / "check.py").string()).c_str()), 0);
}

}  // namespace

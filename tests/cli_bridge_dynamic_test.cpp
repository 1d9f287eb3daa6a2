// `wetparticles bridge-dynamic`: bad input (exit status 2, the message naming the parameter, its
// value and range), one cheap real run to rupture (JSON keys, physical sanity) and its VTK files
// read back by VTK itself.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "rupture/dynamic/dynamic_bridge.hpp"
#include "support.hpp"

namespace {

void expect_bad(const std::string& args, const std::string& message) {
  const auto r = wp::test::run_cli("bridge-dynamic " + args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
  EXPECT_EQ(r.out, "error: " + message + "\n") << args;
}

void expect_bad_prefix(const std::string& args, const std::string& prefix) {
  const auto r = wp::test::run_cli("bridge-dynamic " + args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
  EXPECT_EQ(r.out.rfind("error: " + prefix, 0), 0u) << args << "\n" << r.out;
}

TEST(BridgeDynamicCli, BadInputNamesParameterValueAndRange) {
  expect_bad("--volume 0 --ca 0.1", "volume = 0 is outside the allowed range (0, 1]");
  expect_bad("--volume 1.5 --ca 0.1", "volume = 1.5 is outside the allowed range (0, 1]");
  expect_bad("--contact-angles-deg 0 --ca 0.1", "contact_angle_i_deg = 0 is outside the allowed range (0, 90]");
  expect_bad("--contact-angles-deg 30,95 --ca 0.1", "contact_angle_j_deg = 95 is outside the allowed range (0, 90]");
  expect_bad("--contact-angles-deg 30,abc --ca 0.1", "contact_angle_j_deg: 'abc' is not a number");
  expect_bad("--ca 0", "ca = 0 is outside the allowed range (0, 1000]");
  expect_bad("--ca -1e-3", "ca = -0.001 is outside the allowed range (0, 1000]");
  // Ca = 2 of water at R = 1 mm is We = 2^2 / Oh^2 = 2.9e5, beyond the solver's range.
  expect_bad_prefix("--ca 2", "we (Ca^2 / Oh^2 of water at R = 1 mm; give --we) = 289516.6");
  expect_bad("--ca 0.1 --grid huge", "grid: 'huge' is not coarse, medium, fine or a cell count N (nr = N, nz = round(2N/3))");
  expect_bad("--ca 0.1 --grid 16.5", "grid: '16.5' is not coarse, medium, fine or a cell count N (nr = N, nz = round(2N/3))");
  expect_bad("--ca 0.1 --grid 11", "grid = 11 is outside the allowed range [12, 2048]");
  expect_bad("--ca 0.1 --grid 4096", "grid = 4096 is outside the allowed range [12, 2048]");
  // The quasi-static S* of V 0.1, theta 30 deg is 0.61178 (the `bridge` command's value).
  expect_bad_prefix("--ca 0.1 --initial-separation 0.7",
                    "initial_separation = 0.7 is outside the allowed range (0, quasi_static_rupture_distance = 0.61177");
  expect_bad_prefix("--ca 0.1 --initial-separation 0", "initial_separation = 0 is outside the allowed range (0, quasi_static_rupture_distance");
  expect_bad("--ca 0.1 --initial-separation 0.5 --snapshots 0.6,0.4",
             "snapshot separation = 0.4 is outside the allowed range (initial_separation = 0.5, 3]");
  expect_bad("--ca 0.1 --initial-separation 0.5 --snapshots 3.5",
             "snapshot separation = 3.5 is outside the allowed range (initial_separation = 0.5, 3]");
  expect_bad("--ca 0.1 --snapshots 0.6,x", "snapshots: 'x' is not a number");
  expect_bad("--ca 0.1 --interface-cells 9", "interface_cells = 9 is outside the allowed range [0.5, 8]");
  expect_bad("--ca 0.1 --diffusion-length 0", "diffusion_length = 0 is outside the allowed range (0, 1]");
  expect_bad("--ca 0.1 --mobility-weight cubic", "mobility_weight: 'cubic' is not constant, w or w2");
  expect_bad("--ca 0.1 --mobility-scaling linear", "mobility_scaling: 'linear' is not sharp-limit or fixed");
  expect_bad("--ca 0.1 --viscous crank-nicolson", "viscous: 'crank-nicolson' is not explicit or implicit");
  expect_bad("--ca 0.1 --phase-advection weno", "phase_advection: 'weno' is not van-leer or central");
  expect_bad("--ca 0.1 --volume-constraint lagrange", "volume_constraint: 'lagrange' is not none or shift");
  expect_bad_prefix("--ca 0.1 --grid 16 --slip-length 2", "slip_length = 2 is outside the allowed range [0, 1]");
  // The solver's own parameters are validated by its constructors (same exit status).
  expect_bad_prefix("--ca 0.1 --grid 16 --density-ratio 2", "density_ratio = 2 is outside the allowed range");
  expect_bad_prefix("--ca 0.1 --grid 16 --viscosity-ratio 0", "viscosity_ratio = 0 is outside the allowed range");
  expect_bad_prefix("--ca 0.1 --bond 7", "bond = 7 is outside the allowed range");
  expect_bad_prefix("--ca 0.1 --grid 16 --progress-every 0", "progress_every = 0 is outside the allowed range");
  const auto r = wp::test::run_cli("bridge-dynamic --volume 0.1");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--ca is required"), std::string::npos) << r.out;
}

// The interface, mobility, volume-constraint, phase-advection and viscous options reach the solver:
// echoed in the JSON, and all but the last move S*. The implicit viscous term at the water Weber number
// (capillary-limited steps, as the explicit one) gives nearly the same S* (measured: 1e-4 apart on 32 x 21 cells).
TEST(BridgeDynamicCli, InterfaceAndMobilityOptionsReachTheSolver) {
  auto run = [](const std::string& extra, const std::string& ca = "--ca 0.1") {
    const auto r = wp::test::run_cli("bridge-dynamic " + ca + " --grid 24 --progress-every 1000 --json " + extra);
    EXPECT_EQ(r.status, 0) << r.out;
    return nlohmann::json::parse(r.out.substr(r.out.find("{\n")));
  };
  const auto base = run("");
  const auto other = run("--interface-cells 2 --diffusion-length 0.2 --mobility-weight constant");
  EXPECT_DOUBLE_EQ(base["interface_width"].get<double>(), wp::rupture::dynamic::GridParams{}.cahn * 0.8 / 24);
  EXPECT_DOUBLE_EQ(other["interface_width"].get<double>(), 2 * 0.8 / 24);
  EXPECT_EQ(other["diffusion_length"].get<double>(), 0.2);
  EXPECT_EQ(other["mobility_weight"].get<std::string>(), "constant");
  EXPECT_NE(base["rupture_distance"].get<double>(), other["rupture_distance"].get<double>());
  // eps = 0.05 R on 24 columns, twice the reference width: w holds M eps, so M is half of l_d^2 / Ca
  const double m_ref = 0.1 * 0.1 / 0.1;
  EXPECT_DOUBLE_EQ(base["mobility"].get<double>(), 0.5 * m_ref);
  const auto fixed = run("--mobility-scaling fixed");
  EXPECT_EQ(fixed["mobility_scaling"].get<std::string>(), "fixed");
  EXPECT_DOUBLE_EQ(fixed["mobility"].get<double>(), m_ref);
  EXPECT_NE(fixed["rupture_distance"].get<double>(), base["rupture_distance"].get<double>());
  const auto slip = run("--slip-length 0.3");
  EXPECT_EQ(slip["slip_length"].get<double>(), 0.3);
  EXPECT_NE(slip["rupture_distance"].get<double>(), base["rupture_distance"].get<double>());
  const auto unheld = run("--volume-constraint none");
  EXPECT_EQ(unheld["volume_constraint"].get<std::string>(), "none");
  EXPECT_LT(unheld["integral_drift"].get<double>(), 1e-8);  // Cahn-Hilliard alone: the integral of phi is kept
  EXPECT_NE(unheld["rupture_distance"].get<double>(), base["rupture_distance"].get<double>());
  // the central face value at Ca 0.01, We 1 (at Ca 0.1, We 724 it blows up: see PhaseAdvection)
  const auto limited = run("", "--ca 0.01 --we 1"), central = run("--phase-advection central", "--ca 0.01 --we 1");
  EXPECT_EQ(limited["phase_advection"].get<std::string>(), "van-leer");
  EXPECT_EQ(central["phase_advection"].get<std::string>(), "central");
  EXPECT_NE(central["rupture_distance"].get<double>(), limited["rupture_distance"].get<double>());
  const auto implicit = run("--viscous implicit");
  EXPECT_EQ(implicit["viscous"].get<std::string>(), "implicit");
  EXPECT_NEAR(implicit["rupture_distance"].get<double>(), base["rupture_distance"].get<double>(),
              0.01 * base["rupture_distance"].get<double>());
}

// A real run on a 24 x 16 grid at Ca 0.1 (under 0.1 s in Release, so it runs under the
// sanitizers too): it ruptures past its start, holds the sharp (phi > 0) volume, and its VTK
// files are read by VTK.

TEST(BridgeDynamicCli, TinyRunRupturesAndWritesVtk) {
  const auto dir = std::filesystem::temp_directory_path() / "wp_bridge_dynamic_test";
  std::filesystem::remove_all(dir);
  const auto r = wp::test::run_cli(
      "bridge-dynamic --volume 0.1 --contact-angles-deg 30 --ca 0.1 --grid 24 --snapshots 0.55 --progress-every 10 "
      "--vtk " +
      (dir / "vtk").string() + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto brace = r.out.find("{\n");  // progress lines on stderr come first
  ASSERT_NE(brace, std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(r.out.substr(brace));
  for (const char* key : {"rupture_distance", "transfer_fraction", "volume_drift", "integral_drift", "volume_constraint", "cells", "steps", "wall_seconds", "we",
                          "ca", "bond", "density_ratio", "viscosity_ratio", "initial_separation", "quasi_static_rupture_distance", "vtk_files"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["cells"].get<int>(), 24 * 16);
  EXPECT_EQ(j["ca"].get<double>(), 0.1);
  // We = Ca^2 / Oh^2, Oh = 1.002e-3 / sqrt(998.2 * 0.0728 * 1e-3) = 3.7171e-3: We = 723.8.
  EXPECT_NEAR(j["we"].get<double>(), 723.8, 0.1);
  EXPECT_NEAR(j["initial_separation"].get<double>(), 0.8 * j["quasi_static_rupture_distance"].get<double>(), 1e-12);
  EXPECT_GT(j["rupture_distance"].get<double>(), j["initial_separation"].get<double>());
  EXPECT_LT(j["volume_drift"].get<double>(), 1e-4);  // held by the default volume constraint (see its unit test)
  EXPECT_EQ(j["volume_constraint"].get<std::string>(), "shift");
  const double f = j["transfer_fraction"].get<double>();
  EXPECT_TRUE(f > 0.0 && f < 1.0) << f;
  EXPECT_GT(j["steps"].get<long>(), 0);
  EXPECT_NE(r.out.find("step "), std::string::npos) << "no progress line on stderr";

  // The requested snapshot (if the bridge lived that long) and the last state before rupture.
  const auto& files = j["vtk_files"];
  ASSERT_GE(files.size(), 1u);
  for (const auto& f_name : files) EXPECT_TRUE(std::filesystem::exists(f_name.get<std::string>())) << f_name;
  if (std::system((std::string(WP_PYTHON) + " -c 'import vtk' > /dev/null 2>&1").c_str()) != 0) GTEST_SKIP() << "python3-vtk9 not installed";
  const std::string py =
      "import sys, vtk\n"
      "for name in sys.argv[1:]:\n"
      "    g = vtk.vtkStructuredGridReader(); g.SetFileName(name); g.Update()\n"
      "    o = g.GetOutput()\n"
      "    assert o.GetDimensions() == (25, 17, 1), o.GetDimensions()\n"
      "    assert o.GetNumberOfPoints() == 25 * 17 and o.GetNumberOfCells() == 24 * 16\n"
      "    b = o.GetBounds(); assert b[0] == 0 and 0.79 < b[1] < 0.81 and b[4] == b[5] == 0, b\n"
      "    cd = o.GetCellData()\n"
      "    for a in ('phi', 'pressure', 'chemical_potential', 'velocity'):\n"
      "        assert cd.GetArray(a) is not None and cd.GetArray(a).GetNumberOfTuples() == 24 * 16, a\n"
      "    assert cd.GetArray('velocity').GetNumberOfComponents() == 3\n"
      "    lo, hi = cd.GetArray('phi').GetRange(); assert -1.2 < lo < 0 < hi < 1.2, (lo, hi)\n"
      "    assert o.GetFieldData().GetArray('TIME').GetValue(0) > 0\n"
      "print('vtk ok')\n";
  std::ofstream(dir / "check.py") << py;
  std::string cmd = std::string(WP_PYTHON) + " " + (dir / "check.py").string();
  for (const auto& f_name : files) cmd += " '" + f_name.get<std::string>() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

}  // namespace

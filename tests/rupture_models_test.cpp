// Quasi-static rupture of liquid bridges (Chapter 4): correlations, the parabolic model and the
// exact Young-Laplace model: identities, limits, symmetry, convergence, hard cases, bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "rupture/correlations.hpp"
#include "rupture/parabolic_bridge.hpp"
#include "rupture/young_laplace_bridge.hpp"
#include "support.hpp"

using namespace wp::rupture;
using wp::core::deg_to_rad;
using wp::core::pi;

namespace {
BridgeParams unequal(double V, double ti_deg, double tj_deg, double bond = 0.0) {
  BridgeParams p = symmetric_bridge(V, deg_to_rad(ti_deg));
  p.contact_angle_j = deg_to_rad(tj_deg);
  p.bond = bond;
  return p;
}
}  // namespace

TEST(RuptureCorrelations, FormulasAndReadingForUnequalSpheres) {
  EXPECT_DOUBLE_EQ(lian_rupture_distance(0.1, 0.0), std::cbrt(0.1));
  EXPECT_DOUBLE_EQ(lian_rupture_distance(0.1, 1.0), 1.5 * std::cbrt(0.1));
  EXPECT_DOUBLE_EQ(mikami_rupture_distance(0.1, 1.0), 1.61 * std::pow(0.1, 0.34));
  EXPECT_DOUBLE_EQ(willett_rupture_distance(0.1, 1.0), 1.5 * (std::cbrt(0.1) + 0.1 * std::cbrt(0.01)));
  // Spheres of radius 2 R: S scales with the radius at fixed V / R_eff^3.
  BridgeParams p = symmetric_bridge(0.8, 0.3);
  p.radius_i = p.radius_j = 2.0;
  EXPECT_NEAR(correlation_rupture_distance(Correlation::willett, p), 2.0 * willett_rupture_distance(0.1, 0.3), 1e-14);
  EXPECT_THROW(lian_rupture_distance(0.0, 0.1), wp::core::ParameterError);
  EXPECT_THROW(mikami_rupture_distance(0.1, 2.0), wp::core::ParameterError);
}

TEST(RuptureParabolic, JacobianMatchesFiniteDifferences) {
  const ParabolicBridge m(unequal(0.1, 30, 45));
  const auto u0 = m.start_values(0.5);
  const auto J = m.jacobian(u0);
  const auto x0 = u0.as_array();
  for (std::size_t k = 0; k < 7; ++k) {
    auto xp = x0, xm = x0;
    const double h = 1e-6 * std::max(1.0, std::abs(x0[k]));
    xp[k] += h;
    xm[k] -= h;
    const auto fp = m.residuals(ParabolicUnknowns::from_array(xp));
    const auto fm = m.residuals(ParabolicUnknowns::from_array(xm));
    for (std::size_t i = 0; i < 7; ++i)
      EXPECT_NEAR(J[i][k], (fp[i] - fm[i]) / (2 * h), 1e-6 * (1 + std::abs(J[i][k]))) << "row " << i << " col " << k;
  }
}

TEST(RuptureParabolic, RootSatisfiesEveryEquation) {
  const ParabolicBridge m(unequal(0.2, 20, 35));
  const auto s = m.solve();
  for (double r : m.residuals(s.unknowns)) EXPECT_LT(std::abs(r), 1e-11);
  EXPECT_NEAR(s.unknowns.d, s.rupture_distance + s.unknowns.h_i + s.unknowns.h_j, 1e-12);  // (4-6)
}

TEST(RuptureParabolic, SymmetricAndSwapped) {
  const auto s = ParabolicBridge(symmetric_bridge(0.1, deg_to_rad(30))).solve();
  EXPECT_NEAR(s.transfer_fraction, 0.5, 1e-12);  // round-off only
  const auto p = unequal(0.05, 30, 40);
  const auto a = ParabolicBridge(p).solve(), b = ParabolicBridge(mirrored(p)).solve();
  EXPECT_NEAR(a.rupture_distance, b.rupture_distance, 1e-10);
  EXPECT_NEAR(a.transfer_fraction, 1.0 - b.transfer_fraction, 1e-10);
  EXPECT_GT(a.transfer_fraction, 0.5);  // more liquid on the smaller contact angle
}

TEST(RuptureParabolic, StartValuesFarFromTheRoot) {
  const ParabolicBridge m(symmetric_bridge(0.2, deg_to_rad(20)));
  const double ref = m.solve().rupture_distance;
  for (double start : {0.05, 0.2, 2.0, 5.0}) {
    ParabolicOptions o;
    o.start_rupture_distance = start;
    EXPECT_NEAR(m.solve(o).rupture_distance, ref, 1e-10) << "start " << start;
  }
}

TEST(RuptureParabolic, HardCasesAndNoPhysicalRoot) {
  for (const auto& p : {symmetric_bridge(1e-4, 0.0), symmetric_bridge(0.5, 0.0), symmetric_bridge(0.1, deg_to_rad(80)),
                        unequal(0.03, 5, 60)}) {
    const auto s = ParabolicBridge(p).solve();
    EXPECT_GT(s.rupture_distance, 0.0);
    EXPECT_GE(s.transfer_fraction, 0.0);
    EXPECT_LE(s.transfer_fraction, 1.0);
  }
  BridgeParams big = symmetric_bridge(0.1, 0.5);
  big.radius_j = 0.05;  // the bridge would be far larger than sphere j
  EXPECT_THROW(ParabolicBridge(big).solve(), wp::core::SolverError);
  BridgeParams g = symmetric_bridge(0.1, 0.5);
  g.bond = 1.0;
  EXPECT_THROW(ParabolicBridge{g}, wp::core::ParameterError);
}

TEST(RuptureYoungLaplace, SymmetryIdentities) {
  const auto sym = YoungLaplaceBridge(symmetric_bridge(0.1, deg_to_rad(30))).rupture();
  EXPECT_EQ(sym.transfer_fraction, 0.5);
  const auto p = unequal(0.1, 30, 50);
  const auto a = YoungLaplaceBridge(p).rupture(), b = YoungLaplaceBridge(mirrored(p)).rupture();
  EXPECT_NEAR(a.rupture_distance, b.rupture_distance, 1e-8);  // solver tolerance
  EXPECT_NEAR(a.transfer_fraction, 1.0 - b.transfer_fraction, 1e-7);
  EXPECT_GT(a.transfer_fraction, 0.5);
  EXPECT_EQ(a.kind, "fold");
}

TEST(RuptureYoungLaplace, ReversedGravityMirrorsTransfer) {
  auto p = symmetric_bridge(0.1, deg_to_rad(30));
  p.bond = 1.0;
  const auto down = YoungLaplaceBridge(p).rupture();
  p.bond = -1.0;
  const auto up = YoungLaplaceBridge(p).rupture();
  EXPECT_NEAR(down.transfer_fraction, 1.0 - up.transfer_fraction, 1e-7);
  EXPECT_NEAR(down.rupture_distance, up.rupture_distance, 1e-8);
  EXPECT_LT(down.transfer_fraction, 0.5);  // gravity toward j carries liquid to j
}

TEST(RuptureYoungLaplace, ConvergesInTheOdeTolerance) {
  const YoungLaplaceBridge m(unequal(0.1, 30, 40));
  auto at = [&](double tol) {
    YoungLaplaceOptions o;
    o.ode_tolerance = tol;
    return m.rupture(o);
  };
  const auto ref = at(1e-12);
  double prev = INFINITY;
  for (double tol : {1e-5, 1e-7, 1e-9}) {
    const auto r = at(tol);
    const double err = std::abs(r.rupture_distance - ref.rupture_distance) + std::abs(r.transfer_fraction - ref.transfer_fraction);
    EXPECT_LT(err, prev) << "tol " << tol;
    prev = err;
  }
  EXPECT_LT(prev, 1e-7);
}

TEST(RuptureYoungLaplace, CylinderBetweenNearlyFlatSpheres) {
  // theta = 90 deg, bridge small against the spheres: a cylinder between plates, unstable at
  // length pi r (Rayleigh-Plateau with free contact lines), V = pi^2 r^3 -> S* = (pi V)^(1/3).
  double prev = INFINITY;
  for (double V : {1e-5, 1e-6}) {
    const auto r = YoungLaplaceBridge(symmetric_bridge(V, pi / 2)).rupture();
    const double err = std::abs(r.rupture_distance / std::cbrt(pi * V) - 1.0);
    EXPECT_LT(err, prev);  // the sphere curvature correction shrinks with the bridge size
    prev = err;
  }
  EXPECT_LT(prev, 0.005);
}

TEST(RuptureYoungLaplace, SmallVolumeFollowsLianScaling) {
  // As V -> 0, S* -> (1 + theta / 2) V^(1/3) (Lian et al.). Tolerances: at theta = 0, 1 % is twice
  // Willett's next-order term 0.1 V^(1/3) at V = 1e-4; at 30 deg, 3 % is the spread of the three
  // published correlations (Lian, Mikami, Willett) there.
  for (double deg : {0.0, 30.0}) {
    const double th = deg_to_rad(deg);
    const auto r = YoungLaplaceBridge(symmetric_bridge(1e-4, th)).rupture();
    EXPECT_NEAR(r.rupture_distance / lian_rupture_distance(1e-4, th), 1.0, deg == 0.0 ? 0.01 : 0.03);
  }
}

TEST(RuptureYoungLaplace, ForceAtContactMatchesChapter2) {
  // Small separation, small volume: F -> 2 pi R sigma cos(theta) (1 - S / sqrt(S^2 + 2 V / (pi R))),
  // the Pitois form of Chapter 2, itself a small-filling-angle approximation (5 %).
  const auto r = YoungLaplaceBridge(symmetric_bridge(1e-4, 0.0)).rupture();
  const auto& s = r.branch.front();
  const double pitois = 2 * pi * (1 - s.separation / std::sqrt(s.separation * s.separation + 2e-4 / pi));
  EXPECT_NEAR(s.force / pitois, 1.0, 0.05);
  for (std::size_t k = 1; k < r.branch.size(); ++k) EXPECT_LT(r.branch[k].force, r.branch[k - 1].force + 1e-9);
}

TEST(RuptureYoungLaplace, ForceIsTheSameAtContactLineAndNeck) {
  // Without gravity 2 pi r cos(psi) - pi r^2 P is a first integral of the meridian equation:
  // the force at sphere i's contact line equals the one at the neck (psi = 0).
  const auto r = YoungLaplaceBridge(unequal(0.05, 20, 45)).rupture();
  const double neck = 2 * pi * r.neck_radius - pi * r.neck_radius * r.neck_radius * r.at_rupture.pressure;
  EXPECT_NEAR(r.at_rupture.force, neck, 1e-6);  // ODE tolerance 1e-9 accumulated over the meridian
}

TEST(RuptureYoungLaplace, RuptureIsTheLargestStableSeparation) {
  // V = 0.01, theta = 30 deg: the fold and a symmetry-breaking zero of the stability
  // determinant fall within one continuation step (det touches zero without changing sign).
  for (const auto& p : {symmetric_bridge(0.01, deg_to_rad(30)), unequal(0.1, 30, 40), symmetric_bridge(0.2, deg_to_rad(20))}) {
    const auto r = YoungLaplaceBridge(p).rupture();
    for (const auto& s : r.branch) EXPECT_LE(s.separation, r.rupture_distance + 1e-9);
    // Sanity (the physical branch, not a spurious one): Lian is within 20 % of exact bridges here.
    EXPECT_NEAR(r.rupture_distance / lian_rupture_distance(p.volume, 0.5 * (p.contact_angle_i + p.contact_angle_j)), 1.0, 0.2);
  }
}

TEST(RuptureYoungLaplace, HardCases) {
  for (const auto& p : {symmetric_bridge(1e-4, 0.0), symmetric_bridge(0.5, 0.0), symmetric_bridge(0.5, deg_to_rad(30)),
                        symmetric_bridge(0.1, deg_to_rad(80)), unequal(0.03, 5, 60), unequal(0.1, 30, 30, 2.0)}) {
    const auto r = YoungLaplaceBridge(p).rupture();
    EXPECT_GT(r.rupture_distance, 0.0);
    EXPECT_GE(r.transfer_fraction, 0.0);
    EXPECT_LE(r.transfer_fraction, 1.0);
    EXPECT_GT(r.neck_radius, 0.0);
  }
  BridgeParams big = symmetric_bridge(0.1, 0.5);
  big.radius_j = 0.05;
  EXPECT_THROW(YoungLaplaceBridge(big).rupture(), wp::core::SolverError);
}

TEST(RuptureBadInput, ParameterErrorsNameTheField) {
  try {
    YoungLaplaceBridge m(symmetric_bridge(1.5, 0.2));
    FAIL();
  } catch (const wp::core::ParameterError& e) {
    EXPECT_STREQ(e.what(), "volume = 1.5 is outside the allowed range (0, 1]");
  }
  BridgeParams p = symmetric_bridge(0.1, 0.2);
  p.bond = 7;
  EXPECT_THROW(YoungLaplaceBridge{p}, wp::core::ParameterError);
  p = symmetric_bridge(0.1, 2.0);
  EXPECT_THROW(ParabolicBridge{p}, wp::core::ParameterError);
}

TEST(RuptureCli, JsonKeysAndBadInput) {
  auto r = wp::test::run_cli("bridge --volume 0.1 --contact-angles-deg 30,40 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* key : {"\"rupture_distance\"", "\"transfer_fraction\"", "\"model\"", "\"capillary_force_at_rupture\""})
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  r = wp::test::run_cli("bridge --volume 0.1 --model mikami --json");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("\"transfer_fraction\": 0.5"), std::string::npos);
  r = wp::test::run_cli("bridge --volume 0");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "error: volume = 0 is outside the allowed range (0, 1]\n");
  r = wp::test::run_cli("bridge --volume 0.1 --contact-angles-deg 30,95");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "error: contact_angle_j_deg = 95 is outside the allowed range [0, 90]\n");
  r = wp::test::run_cli("bridge --volume 0.1 --model parabolic --bond 1");
  EXPECT_EQ(r.status, 2);
  r = wp::test::run_cli("bridge --volume 0.1 --radii 1,abc");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "error: radius_j: 'abc' is not a number\n");
}

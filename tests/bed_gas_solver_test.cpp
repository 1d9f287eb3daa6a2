// The gas solver alone: mass conservation, hydrostatics, the momentum balance of a fixed
// particle bed (pressure drop = drag + gas weight), and Gidaspow's drag law.
#include <gtest/gtest.h>

#include <cmath>

#include "bed/coupling.hpp"
#include "bed/gas.hpp"
#include "core/error.hpp"

namespace {
using namespace wp::bed;

GasSources no_sources(const Gas& g) {
  const auto n = static_cast<std::size_t>(g.cells());
  return {std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

TEST(BedGas, JetMassFluxInEqualsOut) {
  Gas g(GasParams{});
  const auto src = no_sources(g);
  // A fixed, non-uniform voidage (a dense band), constant in time.
  std::vector<double> eps(static_cast<std::size_t>(g.cells()), 1.0);
  for (int j = 2; j < 10; ++j)
    for (int i = 0; i < 15; ++i) eps[static_cast<std::size_t>(i + 15 * j)] = 0.45 + 0.03 * ((i * 7 + j * 3) % 5);
  for (int n = 0; n < 40; ++n) g.step(eps, src);
  EXPECT_NEAR(g.inflow(), 1.205 * 42.0 * 0.01, 1e-12);
  EXPECT_NEAR(g.outflow(), g.inflow(), 1e-9 * g.inflow());
  EXPECT_LT(max_abs(g.continuity_residual()), 1e-9 * g.inflow());
}

TEST(BedGas, ContinuityHoldsWhileTheVoidageChanges) {
  Gas g(GasParams{});
  const auto src = no_sources(g);
  std::vector<double> eps(static_cast<std::size_t>(g.cells()), 1.0);
  for (int n = 0; n < 20; ++n) {
    for (std::size_t c = 0; c < eps.size(); ++c) eps[c] = 0.7 + 0.2 * std::sin(0.3 * static_cast<double>(c) + 0.5 * n);
    const auto info = g.step(eps, src);
    // Not round-off: where the correction reverses a face velocity, the upwind voidage of that
    // face switches after the correction; measured <= 6e-6 of the jet's mass flow.
    EXPECT_LT(max_abs(g.continuity_residual()), 2e-5 * g.inflow()) << "step " << n << " iterations " << info.iterations;
  }
}

TEST(BedGas, HydrostaticAtRest) {
  GasParams p;
  p.jet_velocity = 0.0;
  p.initial_velocity = 0.0;
  p.tolerance = 1e-12;
  p.max_iterations = 200;
  Gas g(p);
  const std::vector<double> eps(static_cast<std::size_t>(g.cells()), 1.0);
  for (int n = 0; n < 5; ++n) g.step(eps, no_sources(g));
  const double dy = p.grid.dy();
  for (int j = 0; j < p.grid.ny; ++j) {
    // P = rho g (y_ghost - y_j), the ghost above the top row holding P = 0
    EXPECT_NEAR(g.pressure(7, j), p.density * p.gravity * (p.grid.ny - j) * dy, 1e-9);
  }
  for (double gy : g.grad_py()) EXPECT_NEAR(gy, -p.density * p.gravity, 1e-8);
  EXPECT_LT(std::abs(g.v(7, 20)), 1e-10);
}

// A fixed bed (v_p = 0) in the bottom rows with uniform upflow: in the steady state the pressure
// at the floor carries the drag on the bed and the gas weight (the wall shear of mu = 1.8e-5 Pa s
// is below 1e-3 of it).
TEST(BedGas, FixedBedPressureDropEqualsDragPlusGasWeight) {
  GasParams p;
  p.jet_x0 = 0.0;
  p.jet_x1 = p.grid.width;
  p.jet_velocity = 1.0;
  p.initial_velocity = 1.0;
  p.tolerance = 1e-9;
  p.max_iterations = 200;
  Gas g(p);
  auto src = no_sources(g);
  std::vector<double> eps(static_cast<std::size_t>(g.cells()), 1.0);
  const double k = 2.0e4;  // drag coefficient per volume, kg/m^3/s (a dense bed at a few m/s)
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 15; ++i) {
      eps[static_cast<std::size_t>(i + 15 * j)] = 0.45;
      src.k[static_cast<std::size_t>(i + 15 * j)] = k;
    }
  for (int n = 0; n < 400; ++n) g.step(eps, src);
  // The discrete steady v-momentum balance summed over each column's faces j = 1..ny:
  //   sum eps_f (P_{j-1} - P_j) dx = sum k_f v_j dx dy + sum eps_f rho g dx dy (+ wall shear, convection ~ 0)
  const double dx = p.grid.dx(), dy = p.grid.dy();
  auto E = [&](int i, int j) { return eps[static_cast<std::size_t>(i + 15 * j)]; };
  auto Kc = [&](int i, int j) { return j < 45 ? src.k[static_cast<std::size_t>(i + 15 * j)] : 0.0; };
  auto P = [&](int i, int j) { return j < 45 ? g.pressure(i, j) : 0.0; };
  double lhs = 0.0, drag = 0.0, weight = 0.0;
  for (int i = 0; i < 15; ++i)
    for (int j = 1; j <= 45; ++j) {
      const double ef = j < 45 ? 0.5 * (E(i, j - 1) + E(i, j)) : E(i, 44);
      lhs += ef * (P(i, j - 1) - P(i, j)) * dx;
      drag += 0.5 * (Kc(i, j - 1) + Kc(i, j)) * g.v(i, j) * dx * dy;
      weight += ef * p.density * p.gravity * dx * dy;
    }
  EXPECT_GT(drag, 50.0 * weight);  // the bed dominates
  EXPECT_NEAR(lhs, drag + weight, 1e-3 * (drag + weight));
  // and the superficial velocity through the bed is the inlet's: eps_g v = 1 m/s
  EXPECT_NEAR(0.45 * g.v(7, 4), 1.0, 1e-5);  // steady to ~1e-6 after 400 steps
}

TEST(BedGas, GidaspowBranchesAndLimits) {
  const double rho = 1.205, mu = 1.8e-5, d = 4e-3;
  // Ergun branch at eps_g = 0.5, slip 1 m/s
  EXPECT_NEAR(gidaspow_beta_over_eps_s(0.5, 1.0, d, rho, mu), 150 * 0.5 * mu / (0.5 * d * d) + 1.75 * rho / d, 1e-9);
  // Wen-Yu branch at eps_g = 0.9, slip 2 m/s
  const double re = 0.9 * rho * d * 2.0 / mu, cd = 24 / re * (1 + 0.15 * std::pow(re, 0.687));
  EXPECT_NEAR(gidaspow_beta_over_eps_s(0.9, 2.0, d, rho, mu), 0.75 * cd * 0.9 * rho * 2.0 * std::pow(0.9, -2.65) / d, 1e-9);
  // Above Re = 1000: C_d = 0.44
  const double fast = 1500 * mu / (0.95 * rho * d);
  EXPECT_NEAR(gidaspow_beta_over_eps_s(0.95, fast, d, rho, mu), 0.75 * 0.44 * 0.95 * rho * fast * std::pow(0.95, -2.65) / d,
              1e-9);
  // Stokes limit at zero slip: 18 mu eps_g^-2.65 / d^2
  EXPECT_NEAR(gidaspow_beta_over_eps_s(0.99, 0.0, d, rho, mu), 18 * mu * std::pow(0.99, -2.65) / (d * d), 1e-12);
  // The hard switch: a jump at eps_g = 0.8 (MFIX keeps it; we do too)
  EXPECT_NE(gidaspow_beta_over_eps_s(0.8, 1.0, d, rho, mu), gidaspow_beta_over_eps_s(0.8000001, 1.0, d, rho, mu));
}

TEST(BedGas, BadInput) {
  GasParams p;
  p.viscosity = -1.0;
  EXPECT_THROW(Gas{p}, wp::core::ParameterError);
  Gas g(GasParams{});
  std::vector<double> eps(static_cast<std::size_t>(g.cells()), 1.0);
  eps[3] = 0.0;
  EXPECT_THROW(g.step(eps, no_sources(g)), wp::core::SolverError);
}

}  // namespace

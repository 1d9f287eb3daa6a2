// The dynamic (Navier-Stokes, Cahn-Hilliard) bridge on coarse grids: the cheap rungs of its
// verification ladder (Laplace pressure of a static drop, a drop's oscillation frequency, a
// thread's pinch-off, a static bridge against the exact
// Young-Laplace equilibrium), exact conservation on the stretching grid, determinism, a short
// stretch to rupture, grid convergence at a fixed interface width, the Laplacian on the sheared grid
// over a sphere, the mobility weights, the implicit viscous term, and the messages for bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "rupture/dynamic/capillary_references.hpp"
#include "rupture/dynamic/dynamic_bridge.hpp"
#include "rupture/young_laplace_bridge.hpp"
#include "support.hpp"

using namespace wp::rupture;
using namespace wp::rupture::dynamic;
using wp::core::pi;

namespace {

FlowCase static_drop(int n) {
  FlowCase c;
  c.lower = {WallKind::symmetry, pi / 2};
  c.upper = {WallKind::symmetry, pi / 2};
  c.gap = 1.0;
  c.flow.ca = 1.0;
  c.flow.we = 100.0;
  c.flow.speed = 0.0;
  c.grid.nr = c.grid.nz = n;
  c.grid.r_out = 1.0;
  c.liquid = sphere_drop(0.35, -0.5);  // a half drop on the mirror plane z = -1/2
  return c;
}

FlowCase sphere_bridge(int nr, double speed, double ca) {
  FlowParams f;
  f.ca = ca;
  f.we = wp::rupture::dynamic::thesis::water_weber(ca);
  f.speed = speed;
  GridParams g;
  g.nr = nr;
  g.nz = 2 * nr / 3;
  return sphere_bridge_case(0.1, pi / 6, pi / 6, 0.4, f, g);
}

}  // namespace

// Rung 1 (coarse): the mean liquid pressure of a drop of radius a = 0.35 is the Laplace jump 2/a,
// and the spurious currents fall under refinement. The mode-2 oscillation left by the initial
// profile averages out of the volume mean; 4 % is a third of eps / a = 0.12 on 24 cells, the size
// of the diffuse-interface error (measured -0.2 %, -1.0 %, -1.1 % on 24, 32, 48 cells after 200,
// 300, 450 steps; -2.2 %, -2.6 %, -2.5 % with the plain mean of p that liquid_pressure was).
TEST(DynamicBridge, StaticDropHasTheLaplacePressure) {
  auto run = [](int n, int steps) {
    DynamicBridge b(static_drop(n));
    for (int s = 0; s < steps; ++s) b.step();
    return b.state();
  };
  const FlowState coarse = run(24, 200), finer = run(32, 300);
  EXPECT_NEAR(coarse.liquid_pressure, 2.0 / 0.35, 0.04 * 2.0 / 0.35);
  EXPECT_LT(finer.max_speed, coarse.max_speed);  // measured 1.0e-2 -> 8.1e-3 (Ca_s = Ca |u|, Ca = 1)
}

namespace {
// The Laplacian of phi on the grid over a sphere (the body-fitted rows sheared along the wall), read from the
// chemical potential at construction, mu_c = lambda ((phi^3 - phi) / eps^2 - lap phi), lambda = 3 eps / (2 sqrt 2),
// against the exact one for phi = 0.1 cos(3 beta), beta the polar angle about the sphere's centre: its normal
// derivative on the sphere is zero, which the 90 deg wetting condition imposes. The largest errors over the
// interior rows and over the wall row, up to mid-gap (the mirror plane above is not a zero-gradient plane of this
// phi) and r < 0.6 (nor is the outlet).
std::pair<double, double> sphere_grid_laplacian_errors(int nr) {
  FlowCase c;
  c.gap = 0.8;
  c.flow.speed = 0.0;
  c.grid.nr = nr;
  c.grid.nz = 2 * nr / 3;
  c.lower = {WallKind::sphere, pi / 2};
  c.upper = {WallKind::symmetry, pi / 2};
  const double eps = c.grid.cahn * (c.grid.r_out / nr), lambda = 3.0 * eps / (2.0 * std::sqrt(2.0));
  const double zs = -0.5 * c.gap - 1.0;  // the sphere's centre
  auto beta = [zs](double r, double z) { return std::atan2(r, z - zs); };
  c.liquid = [&](double r, double z) { return std::sqrt(2.0) * eps * std::atanh(0.1 * std::cos(3.0 * beta(r, z))); };
  const FlowSnapshot s = DynamicBridge(c).snapshot();
  double interior = 0.0, wall = 0.0;
  for (int j = 0; j <= s.nz / 2; ++j)
    for (int i = 0; i < 3 * s.nr / 4; ++i) {
      const auto k = static_cast<std::size_t>(j * s.nr + i);
      const double ph = s.phi[k], b = beta(s.r[k], s.z[k]), rho2 = s.r[k] * s.r[k] + (s.z[k] - zs) * (s.z[k] - zs);
      const double exact =
          -0.3 * (std::cos(b) * std::sin(3 * b) + 3 * std::sin(b) * std::cos(3 * b)) / (std::sin(b) * rho2);
      const double e = std::abs((ph * ph * ph - ph) / (eps * eps) - s.mu_c[k] / lambda - exact);
      double& worst = j == 0 ? wall : interior;
      worst = std::max(worst, e);
    }
  return {interior, wall};
}
}  // namespace

// The mapped grid's Laplacian on the sheared rows over a sphere: second order inside (measured order 1.80 from 64 to
// 128 columns, 1.70 from 48 to 96: the wall's slope grows with r), and converging in the wall row, where imposing
// the normal derivative exactly leaves the cell-centred closure's first-order local truncation (measured order 0.61
// from 64 to 128, 0.83 from 128 to 256; a plate shows it too for a phi whose third normal derivative is not zero).
// Probed: without the grid's non-orthogonal terms both errors stay near 0.42 on every grid, and the wetting ghosts
// set as before 3293d29 (the wall row's difference alone) leave the wall row's at 0.114 from 32 to 256 columns.
TEST(DynamicBridge, LaplacianOnTheShearedSphereGridConverges) {
  const auto [in64, wall64] = sphere_grid_laplacian_errors(64);
  const auto [in128, wall128] = sphere_grid_laplacian_errors(128);
  EXPECT_GT(std::log2(in64 / in128), 1.6);      // second order, less the pre-asymptotic 0.2 measured
  EXPECT_GT(std::log2(wall64 / wall128), 0.3);  // half the measured 0.61; an error a finer grid keeps gives 0
}

// Rung 4 (coarse): a bridge started from the exact equilibrium at S = 0.4, walls held still, keeps
// the Young-Laplace pressure, neck and force after t = 0.15 on 36 cells (measured -0.7 %, the force
// -0.7 %; the pressure +2.8 % before the wetting condition's correction at 96c6979). Not 24 cells:
// there eps = 0.05 R and the pressure is +2.7 % off.
TEST(DynamicBridge, StaticBridgeKeepsTheYoungLaplaceEquilibrium) {
  BridgeParams bp = symmetric_bridge(0.1, pi / 6);
  const YoungLaplaceBridge yl(bp);
  const BridgeState eq = yl.equilibrium(0.4);
  const Profile prof = yl.profile(eq, 401);
  const double neck = *std::min_element(prof.r.begin(), prof.r.end());
  DynamicBridge b(sphere_bridge(36, 0.0, 1e-2));
  while (b.state().time < 0.15) b.step(0.15);
  const FlowState st = b.state();
  EXPECT_NEAR(st.liquid_pressure, eq.pressure, 0.03 * eq.pressure);  // 3 %: about eps / neck (0.05 here)
  EXPECT_NEAR(st.neck_radius, neck, 0.03 * neck);
  // 1.5 %: 2 pi r_neck sigma dominates the force, and the discrete surface tension is 0.8 % low at
  // eps = 1.5 dr (discrete_interface_tension); the rest is the neck's and the pressure's share.
  EXPECT_NEAR(b.midplane_force(), eq.force, 0.015 * eq.force);
}

// The neck is read between the grid rows. The symmetric bridge's neck lies on the midplane, halfway
// between the two middle rows of an even nz, where the smallest row alone reads it r'' dz^2 / 8 = 2.8e-4
// too wide on 24 x 16 cells; the parabola through the rows about it leaves 5e-5, an offset of the initial
// field that stays 4e-5 on 48 and 72 columns, so 1e-4 is well under the rows' own error.
TEST(DynamicBridge, NeckIsReadBetweenGridRows) {
  const YoungLaplaceBridge yl(symmetric_bridge(0.1, pi / 6));
  const Profile prof = yl.profile(yl.equilibrium(0.4), 2001);
  const double neck = *std::min_element(prof.r.begin(), prof.r.end());
  const DynamicBridge b(sphere_bridge(24, 0.0, 1e-2));
  EXPECT_NEAR(b.state().neck_radius, neck, 1e-4);
}

// Without the volume constraint the scheme conserves integral (1 + phi) / 2 exactly on the
// stretching grid (round-off only), and the same run twice gives bitwise the same fields. 40 steps
// reach S = 1.25, past rupture (about 0.7); on these 16 x 10 cells at We = 720 the retracting drops
// blow up at S = 1.45 with the mobility at eps = 0.075 R (a third of l_d^2 / Ca).
TEST(DynamicBridge, ConservesTheLiquidAndIsDeterministic) {
  FlowCase c = sphere_bridge(16, 1.0, 0.1);
  c.grid.volume = VolumeConstraint::none;
  DynamicBridge a(c), b(c);
  const double v0 = a.state().liquid_volume;
  for (int s = 0; s < 40; ++s) a.step(), b.step();
  const FlowState st = a.state();
  EXPECT_GT(st.separation, 0.4);
  EXPECT_NEAR(st.liquid_volume / v0, 1.0, 1e-9);
  const FlowSnapshot x = a.snapshot(), y = b.snapshot();
  EXPECT_EQ(x.phi, y.phi);
  EXPECT_EQ(x.uz, y.uz);
  EXPECT_EQ(x.p, y.p);
}

// The volume constraint holds the sharp volume where the Cahn-Hilliard step alone loses it (at
// Ca = 1e-3, where the mobility l_d^2 / Ca is large: 3.4 % in 400 steps on 24 x 16), and puts that
// liquid back on the interface. A normal shift that restores a fraction f of the volume V moves a
// neck of radius r by f V / A (A the interface area), a fraction f V / (A r) of it, below f for
// this bridge (V / (A r) about 0.5; the flow adds to it): measured 2.3 % for f = 3.3 %.
TEST(DynamicBridge, VolumeConstraintHoldsTheSharpVolume) {
  auto run = [](VolumeConstraint v) {
    FlowCase c = sphere_bridge(24, 1.0, 1e-3);
    c.grid.volume = v;
    DynamicBridge b(c);
    const FlowState s0 = b.state();
    for (int s = 0; s < 400; ++s) b.step();
    return std::pair{s0, b.state()};
  };
  const auto [f0, free] = run(VolumeConstraint::none);
  const auto [h0, held] = run(VolumeConstraint::interface_shift);
  EXPECT_EQ(f0.sharp_volume, h0.sharp_volume);
  EXPECT_GT(std::abs(free.sharp_volume / f0.sharp_volume - 1.0), 0.005);  // over the bound
  EXPECT_NEAR(held.sharp_volume / h0.sharp_volume, 1.0, 1e-8);
  EXPECT_GT(held.liquid_volume, free.liquid_volume);  // the liquid put back
  const double put_back = held.liquid_volume / h0.liquid_volume - 1.0;
  EXPECT_GT(put_back, 0.005);
  EXPECT_NEAR(held.neck_radius / free.neck_radius, 1.0, put_back) << held.neck_radius << " " << free.neck_radius;
}

// A symmetric bridge stretched at Ca = 0.1 breaks beyond the quasi-static rupture distance (the
// viscous delay of thesis Fig. 4-16) and splits its liquid evenly.
TEST(DynamicBridge, SymmetricBridgeRupturesLateAndSplitsEvenly) {
  const double qs = YoungLaplaceBridge(symmetric_bridge(0.1, pi / 6)).rupture().rupture_distance;
  const DynamicRupture r = stretch_to_rupture(sphere_bridge(16, 1.0, 0.1));
  EXPECT_GT(r.rupture_distance, qs);
  EXPECT_NEAR(r.transfer_fraction, 0.5, 0.01);
  // Held by the volume constraint (the default). Its one Newton step per time step leaves a
  // remainder that the next step takes up: measured 1e-5 at the rupture step, where cells leave
  // the interface; 1e-4 is 50 x under the bound.
  EXPECT_LT(r.volume_drift, 1e-4);
}

// The implicit viscous term drops the viscous step limit (binding at We = Ca = 0.01: the explicit
// run takes 8 x the steps) and follows the same dynamics: after t = 0.05 the neck agrees to 5 % of
// its change over the run (measured 0.4 %) and the sharp volume to 1e-3 (measured 2e-4).
TEST(DynamicBridge, ImplicitViscosityFollowsTheExplicitRunWithFewerSteps) {
  FlowParams f;
  f.ca = 0.01;
  f.we = 0.01;
  GridParams g;
  g.nr = 16;
  g.nz = 10;
  struct Result {
    FlowState s;
    long steps = 0;
  };
  auto run = [&](ViscousScheme v) {
    g.viscous = v;
    DynamicBridge b(sphere_bridge_case(0.1, pi / 6, pi / 6, 0.4, f, g));
    Result r;
    while (b.state().time < 0.05) b.step(0.05), ++r.steps;
    r.s = b.state();
    return r;
  };
  const double neck0 = DynamicBridge(sphere_bridge_case(0.1, pi / 6, pi / 6, 0.4, f, g)).state().neck_radius;
  const Result ex = run(ViscousScheme::explicit_euler), im = run(ViscousScheme::implicit_euler);
  EXPECT_GT(ex.steps, 5 * im.steps) << ex.steps << " " << im.steps;
  EXPECT_NEAR(im.s.neck_radius, ex.s.neck_radius, 0.05 * std::abs(neck0 - ex.s.neck_radius));
  EXPECT_NEAR(im.s.sharp_volume / ex.s.sharp_volume, 1.0, 1e-3);
}

// Rung 6 (coarse): with the interface width held at eps = 0.05 R, S* hardly moves under refinement:
// 0.6815 / 0.6796 / 0.6771 on 24 / 36 / 54 columns (0.65 %). These grids are not in the asymptotic range
// (the differences grow; the scene dyn-grid-study checks the order on its finest three, 72 / 108 / 162 columns), so the
// test bounds the change: 1 % is half of the 1.8 % it was with the wetting condition on the wall row's phi (0.6630 /
// 0.6564 / 0.6511, before 96c6979), whose first-order error in dz / eps this would catch.
TEST(DynamicBridge, RuptureDistanceHardlyMovesAtFixedInterfaceWidth) {
  // 65 s under the sanitizers, for code the shorter rupture tests run there as well
  if (wp::test::sanitized()) GTEST_SKIP() << "a Release-build physics test";
  std::vector<double> s;
  for (int n : {24, 36, 54}) {
    FlowCase c = sphere_bridge(n, 1.0, 0.01);
    c.grid.cahn = 0.05 / (c.grid.r_out / n);
    s.push_back(stretch_to_rupture(c).rupture_distance);
  }
  const auto [lo, hi] = std::minmax_element(s.begin(), s.end());
  EXPECT_LT(*hi / *lo - 1.0, 0.01) << s[0] << " " << s[1] << " " << s[2];
}

// The wetting condition holds on the wall face: a held 30/30 bridge on 24 columns at eps = 1.5 dr has
// the same pressure on 12 / 18 / 27 rows (measured 0.9720 / 0.9727 / 0.9714 averaged over t = 0.6-1.2,
// 0.13 %). With (1 - phi^2) taken at the wall row's cell centre, half a cell off the wall (before 96c6979),
// the error was first order in dz / eps: 1.0548 / 1.0347 / 1.0184 (3.6 %). 0.5 % lies well between the two.
TEST(DynamicBridge, WettingConditionHoldsOnTheWallFace) {
  std::vector<double> p;
  for (int nz : {12, 18, 27}) {
    FlowCase c = sphere_bridge(24, 0.0, 1e-2);
    c.grid.nz = nz;
    DynamicBridge b(c);
    double sum = 0.0, weight = 0.0;  // averaged over the second half, as the scene's holds (the last step is short)
    while (b.state().time < 1.2) {
      b.step(1.2);
      if (b.state().time > 0.6) sum += b.state().liquid_pressure * b.dt(), weight += b.dt();
    }
    p.push_back(sum / weight);
  }
  const auto [lo, hi] = std::minmax_element(p.begin(), p.end());
  EXPECT_LT(*hi / *lo - 1.0, 0.005) << p[0] << " " << p[1] << " " << p[2];
}

// The wall condition is solved where the wall cells are too tall for the interface: at eps = dr the cells
// beside the outer boundary reach cos(theta) h / (sqrt(2) eps) > 1 as the bridge stretches (1.04 on 72 columns,
// probed), where the face's condition has no root near the gas's bulk value. There phi_f is taken nearer the
// wall row (beta C = 0.75) and the run reaches rupture; taking the face itself, Newton's steps did not
// converge on this grid, and the fixed-point sweeps of 96c6979 blew up on 72 columns.
TEST(DynamicBridge, WettingConditionHoldsWhereTheWallCellsAreTall) {
  if (wp::test::sanitized()) GTEST_SKIP() << "a Release-build physics test";  // 4 s in Release
  FlowCase c = sphere_bridge(48, 1.0, 1e-2);
  c.grid.cahn = 1.0;
  DynamicRupture r;
  EXPECT_NO_THROW(r = stretch_to_rupture(c));
  EXPECT_GT(r.rupture_distance, 0.6);  // past the quasi-static S*, 0.612, as every run at this Ca
}

// The w^2 mobility weight stops most of the halo of dissolved liquid that w lets spread into the
// gas (measured on 24 x 16 at Ca = 1e-3: drift 5.4 % against 12.8 %), at the cost of stiffer contact
// lines (a later rupture). (On this coarse grid the halo of w reaches the outlet at r = 0.8 and a
// little liquid, 5e-4 of it, leaves the domain there: the conserved integral is tested elsewhere.)
TEST(DynamicBridge, SquaredMobilityWeightKeepsMoreOfTheSharpVolume) {
  DynamicRupture r[2];
  int k = 0;
  for (auto w : {MobilityWeight::degenerate, MobilityWeight::degenerate_squared}) {
    FlowCase c = sphere_bridge(24, 1.0, 1e-3);
    c.grid.mobility_weight = w;
    c.grid.volume = VolumeConstraint::none;  // the Cahn-Hilliard step's own loss
    r[k++] = stretch_to_rupture(c);
  }
  // 0.6: "most of it" with room for grid noise around the measured 0.42
  EXPECT_LT(r[1].volume_drift, 0.6 * r[0].volume_drift) << r[1].volume_drift << " vs " << r[0].volume_drift;
  EXPECT_GT(r[1].rupture_distance, r[0].rupture_distance);
}

// A small Cahn-Hilliard update is applied: a drop near rest with a tiny mobility (l_d = 0.002 at
// Ca = 1, M = 2e-6 at eps = 0.047 R) changes phi by about 1e-6 per step, which left the phi rows'
// residual (then times the cell volume, ~1e-4) under the tolerance the mu rows set: phi stayed
// bitwise the same for any such mobility (and without the update, without advection).
TEST(DynamicBridge, SmallCahnHilliardUpdateIsApplied) {
  std::vector<double> phi[2];
  int k = 0;
  for (double ld : {0.002, 0.001}) {
    FlowCase c = static_drop(32);
    c.flow.diffusion_length = ld;
    DynamicBridge b(c);
    for (int s = 0; s < 20; ++s) b.step();
    phi[k++] = b.snapshot().phi;
  }
  double most = 0.0;
  for (std::size_t i = 0; i < phi[0].size(); ++i) most = std::max(most, std::abs(phi[0][i] - phi[1][i]));
  EXPECT_GT(most, 1e-7);  // measured 2.1e-5 (l_d 0.002 against 0.001)
}

// The mobility rule: l_d is given at the reference width; the degenerate weights hold M eps (their
// layer's transport), the constant weight M itself, and `fixed` holds M for every weight.
TEST(DynamicBridge, MobilityHoldsTheSharpLimitsTransport) {
  FlowParams f;
  f.ca = 0.01;
  f.diffusion_length = 0.1;
  const double m_ref = 0.1 * 0.1 / 0.01, half = 0.5 * kMobilityReferenceWidth;
  GridParams g;
  EXPECT_DOUBLE_EQ(mobility(f, g, kMobilityReferenceWidth), m_ref);
  EXPECT_DOUBLE_EQ(mobility(f, g, half), 2.0 * m_ref);
  g.mobility_weight = MobilityWeight::degenerate_squared;
  EXPECT_DOUBLE_EQ(mobility(f, g, half), 2.0 * m_ref);
  g.mobility_weight = MobilityWeight::constant;
  EXPECT_DOUBLE_EQ(mobility(f, g, half), m_ref);
  g.mobility_weight = MobilityWeight::degenerate;
  g.mobility_scaling = MobilityScaling::fixed;
  EXPECT_DOUBLE_EQ(mobility(f, g, half), m_ref);
  EXPECT_THROW(mobility(f, g, 0.0), wp::core::ParameterError);
}

// Rung 2 (coarse): a drop of a = 0.35 with a P2 shape (d0 = 0.1) on 24 cells, eps = 2 dr. Its pole
// first comes down to its lowest at half Rayleigh's period; 25 % is eps / a = 0.24, the size of the
// diffuse-interface error in omega ~ sigma^(1/2) at this resolution (-11 % measured).
TEST(DynamicBridge, DropOscillatesAtRayleighsFrequency) {
  FlowCase c = static_drop(24);
  c.flow.ca = 0.01;
  c.flow.we = 1.0;
  c.flow.diffusion_length = 0.002;
  c.grid.cahn = 2.0;
  c.liquid = sphere_drop(0.35, -0.5, 0.1);
  const double omega = drop_oscillation_frequency(2, 0.35, c.flow.we, c.flow.we * c.flow.density_ratio, 1.0);
  DynamicBridge b(c);
  double lowest = 1e300, t_lowest = 0.0;
  while (b.state().time < 0.8 * std::acos(-1.0) / omega * 2.0) {
    b.step();
    const FlowSnapshot s = b.snapshot();
    double pole = 0.0;  // where phi crosses 0 up the axis column (linear interpolation)
    for (int j = 1; j < s.nz; ++j) {
      const double p0 = s.phi[(j - 1) * s.nr], p1 = s.phi[j * s.nr];
      if (p0 > 0.0 && p1 <= 0.0) pole = s.z[(j - 1) * s.nr] + (s.z[j * s.nr] - s.z[(j - 1) * s.nr]) * p0 / (p0 - p1);
    }
    if (pole < lowest) lowest = pole, t_lowest = s.state.time;
  }
  EXPECT_NEAR(std::acos(-1.0) / t_lowest, omega, 0.25 * omega);
}

// The Cahn-Hilliard step's time error: the drop above (eps = 1.5 dr, n = 24) run for one period at
// cfl 0.25 and 0.125. Its pole height after one period differs by 1.2e-3 R between the two steps when the
// concave part of f' is explicit (an O(dt) interfacial drag: 1.67 / 1.44 x Lamb's damping) and by
// 5e-5 R with that part extrapolated; the bound lies between, at a quarter of the drag's difference.
TEST(DynamicBridge, CahnHilliardStepLeavesNoFirstOrderDrag) {
  auto pole_after_a_period = [](double cfl) {
    FlowCase c = static_drop(24);
    c.flow.ca = 0.01;
    c.flow.we = 1.0;
    c.flow.diffusion_length = 0.002;
    c.grid.cfl = cfl;
    c.liquid = sphere_drop(0.35, -0.5, 0.1);
    const double period =
        2.0 * pi / drop_oscillation_frequency(2, 0.35, c.flow.we, c.flow.we * c.flow.density_ratio, 1.0);
    DynamicBridge b(c);
    while (b.state().time < period) b.step(period);
    const FlowSnapshot s = b.snapshot();
    for (int j = 1; j < s.nz; ++j) {  // where phi crosses 0 up the axis column (linear interpolation)
      const double p0 = s.phi[(j - 1) * s.nr], p1 = s.phi[j * s.nr];
      if (p0 > 0.0 && p1 <= 0.0) return s.z[(j - 1) * s.nr] + (s.z[j * s.nr] - s.z[(j - 1) * s.nr]) * p0 / (p0 - p1);
    }
    return 0.0;
  };
  EXPECT_LT(std::abs(pole_after_a_period(0.25) - pole_after_a_period(0.125)), 3e-4);
}

// Rung 3 (coarse): a thread of radius 0.2 with a sinusoidal neck (k a = 0.7, d0 = 0.02) between two
// mirror planes, nr = 24, eps = 2 dr, pinches off before twice the linear break-up time.
TEST(DynamicBridge, LiquidThreadPinchesOff) {
  // 75 s under the sanitizers; the mirror-plane rupture test covers ruptured() there
  if (wp::test::sanitized()) GTEST_SKIP() << "a Release-build physics test";
  const double a = 0.2, ka = 0.7, k = ka / a, gap = pi / k, r_out = 3.0 * a;
  FlowCase c = static_drop(24);
  c.gap = gap;
  c.grid.r_out = r_out;
  c.grid.nz = static_cast<int>(std::lround(24 * gap / r_out));
  c.flow.ca = 0.01;
  c.flow.we = 1.0;
  c.flow.diffusion_length = 0.002;
  c.grid.cahn = 2.0;
  c.liquid = liquid_thread(a, 0.02, k);
  const double rate = viscous_thread_growth_rate(ka, a, c.flow.we, c.flow.ca, 1.0);
  const double t_linear = std::acosh(1.0 / 0.02) / rate;
  DynamicBridge b(c);
  while (!b.ruptured() && b.state().time < 2.0 * t_linear) b.step();
  EXPECT_TRUE(b.ruptured()) << "t = " << b.state().time << ", linear break-up " << t_linear;
}

// A column of liquid hanging from the upper wall with gas between it and the lower wall: cut if the
// lower wall is a mirror plane (its image hangs below), whole if it is a plate.
TEST(DynamicBridge, RuptureOnAMirrorPlaneIsSeen) {
  for (WallKind lower : {WallKind::symmetry, WallKind::plate}) {
    FlowCase c = static_drop(24);
    c.lower = {lower, pi / 2};
    c.liquid = [](double r, double z) { return std::min(0.2 - r, z + 0.3); };  // r < 0.2, z > -0.3 (walls at -+0.5)
    EXPECT_EQ(DynamicBridge(c).ruptured(), lower == WallKind::symmetry);
  }
}

TEST(DynamicBridge, BadInputNamesTheParameter) {
  FlowCase c = static_drop(24);
  c.flow.ca = -1.0;
  try {
    DynamicBridge b(c);
    FAIL() << "no error";
  } catch (const wp::core::ParameterError& e) {
    EXPECT_EQ(std::string(e.what()), "ca = -1 is outside the allowed range [1e-08, 1000]");
  }
  c = static_drop(4);
  EXPECT_THROW(DynamicBridge{c}, wp::core::ParameterError);
  c = static_drop(24);
  c.liquid = nullptr;
  EXPECT_THROW(DynamicBridge{c}, wp::core::InputError);
}

// Ladder rung 4 of the dynamic bridge solver: a bridge held at a fixed separation, started from
// the exact Young-Laplace equilibrium, must stay there: its pressure, neck radius and neck
// position against the exact model, for equal and unequal angles and with gravity.
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "framework/convergence.hpp"
#include "framework/scene.hpp"
#include "rupture/dynamic/discrete_interface_tension.hpp"
#include "rupture/dynamic/dynamic_bridge.hpp"
#include "rupture/young_laplace_bridge.hpp"
#include "scenes/dynamic_ladder.hpp"
#include "scenes/rupture_common.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::rupture_scenes;
using namespace wp::rupture;
using namespace wp::rupture::dynamic;
using wp::validation::ladder::pc;

struct Case {
  double ti, tj, bond;
};

struct Held {
  double pressure, neck, neck_z, max_speed, drift, force;
  FlowSnapshot last;  // the fields at the end
};

// Hold the bridge still for t = 0.15 (R / v with Ca = 0.01: about 15 capillary-viscous times
// mu R / sigma) and average the liquid pressure and the midplane force over the second half (P drifts
// on by 0.15-0.25 % to t = 3: fixed_width_sweep's text).
Held hold(const Case& k, int nr, double cahn = GridParams{}.cahn) {
  FlowParams f;
  f.ca = 1e-2;
  f.we = dynamic::thesis::water_weber(f.ca);
  f.bond = k.bond;
  f.speed = 0.0;
  GridParams g;
  g.nr = nr;
  g.nz = 2 * nr / 3;
  g.cahn = cahn;
  DynamicBridge b(sphere_bridge_case(0.1, wp::core::deg_to_rad(k.ti), wp::core::deg_to_rad(k.tj), 0.4, f, g));
  const double v0 = b.state().sharp_volume, t_end = 0.15;
  double sum = 0.0, force = 0.0, weight = 0.0;
  while (b.state().time < t_end) {
    b.step(t_end);
    if (b.state().time > 0.5 * t_end)
      sum += b.state().liquid_pressure * b.dt(), force += b.midplane_force() * b.dt(), weight += b.dt();
  }
  const FlowState s = b.state();
  return {sum / weight, s.neck_radius, s.neck_z, s.max_speed, s.sharp_volume / v0 - 1.0, force / weight, b.snapshot()};
}

// The exact meniscus at S = 0.4 for volume V: the liquid pressure at the neck, the neck radius and
// its z. The Young-Laplace P is at sphere i's tip (z = -S/2) and the mean curvature at the neck is
// P + Bo z (gravity along +z); force: the axial force on sphere i toward j; profile: its meridian.
struct Meniscus {
  double pressure, neck, neck_z, force;
  Profile profile;
};
Meniscus meniscus(const Case& k, double volume) {
  const YoungLaplaceBridge yl(angles(volume, k.ti, k.tj, k.bond));
  const BridgeState eq = yl.equilibrium(0.4);
  const Profile prof = yl.profile(eq, 2001);
  const auto it = std::min_element(prof.r.begin(), prof.r.end());
  const double neck_z = prof.z[static_cast<std::size_t>(it - prof.r.begin())] - 0.2;
  return {eq.pressure + k.bond * (neck_z + 0.2), *it, neck_z, eq.force, prof};
}

// The largest |r - r_exact(z)| / r_exact(z) of the phi = 0 contour over the grid rows, against the
// exact meniscus at S = 0.4 (its profile's z from sphere i's tip, so z = z_profile - 0.2); rows that
// cross outside the meniscus's z range (beside the contact lines) are left out.
double profile_error(const FlowSnapshot& s, const Profile& prof) {
  double worst = 0.0;
  for (int j = 0; j < s.nz; ++j) {
    const auto c = ladder::row_crossing_point(s, j);
    if (!c) continue;
    const double z = c->second + 0.2;
    for (std::size_t m = 1; m < prof.z.size(); ++m)
      if ((prof.z[m - 1] - z) * (prof.z[m] - z) <= 0.0 && prof.z[m] != prof.z[m - 1]) {
        const double r =
            prof.r[m - 1] + (z - prof.z[m - 1]) / (prof.z[m] - prof.z[m - 1]) * (prof.r[m] - prof.r[m - 1]);
        worst = std::max(worst, std::abs(c->first / r - 1.0));
        break;
      }
  }
  return worst;
}

// The pressure of the exact meniscus whose neck has radius `neck` (linear between `a`, the meniscus
// of V = 0.1, and that of V = 0.101): what the model's pressure should be for the neck it has.
double pressure_for_neck(const Case& k, const Meniscus& a, double neck) {
  const Meniscus b = meniscus(k, 0.101);
  return a.pressure + (b.pressure - a.pressure) * (neck - a.neck) / (b.neck - a.neck);
}

// The sharp-interface limit taken in order: at each of three or more widths, eps = 1.5 dr of the `coarsest`
// column counts (in a constant ratio), the value on n0, r n0 and r^2 n0 columns (r = grid_ratio) at that fixed eps and
// its grid-converged (Richardson) value, then the finest three widths' values extrapolated to eps -> 0.
struct LimitStudy {
  std::string what;       // the checks' subject, e.g. "pressure, theta 30/30"
  std::string symbol;     // the value's name in the text, e.g. "P"
  std::string reference;  // what gives the exact value, e.g. "Young-Laplace"
  double exact;
  std::vector<int> coarsest;
  double grid_ratio;
  std::function<double(int nr, double cahn)> value;
  std::string csv;
};

struct LimitResult {
  std::string text;
  std::vector<std::vector<double>> values;  // per width, the value on its three grids
  std::vector<double> limits;               // per width, its grid-converged value
  bool exact_in_range;                      // the check's verdict
};

LimitResult ordered_limit(SceneContext& ctx, const LimitStudy& s) {
  const double r_out = GridParams{}.r_out, c0 = GridParams{}.cahn, r = s.grid_ratio;
  const double eps_ratio = static_cast<double>(s.coarsest[1]) / s.coarsest[0];
  std::vector<double> widths, limits, grid_gci;
  std::vector<std::vector<double>> values;
  std::string series;
  for (int n0 : s.coarsest) {
    const double eps = c0 * r_out / n0;
    const std::vector<int> grids{n0, static_cast<int>(std::lround(r * n0)), static_cast<int>(std::lround(r * r * n0))};
    std::vector<double> v;
    for (int n : grids) v.push_back(s.value(n, eps * n / r_out));
    const Convergence g = richardson(v[0], v[1], v[2], r);
    ctx.check_true(fmt::format("{}, eps = {:.4f} R fixed: monotone convergence under grid refinement (eps / dr = "
                               "{:.4g}, {:.4g}, {:.4g})",
                               s.what, eps, c0, c0 * r, c0 * r * r),
                   "> 1", g.q, g.monotone, "Richardson extrapolation needs monotone convergence");
    widths.push_back(eps), limits.push_back(g.limit), grid_gci.push_back(g.gci), values.push_back(v);
    series += fmt::format("eps = {:.4f} R: {} = {:.4f} / {:.4f} / {:.4f} on {} / {} / {} columns ({}); ", eps, s.symbol,
                          v[0], v[1], v[2], grids[0], grids[1], grids[2],
                          g.monotone ? fmt::format("observed order {:.2f}, grid-converged {} = {:.4f}, GCI {:.2f} %",
                                                   g.order, s.symbol, g.limit, 100 * g.gci)
                                     : fmt::format("not monotone: the finest grid's {} is taken", s.symbol));
  }
  // eps -> 0: Richardson with the formal orders 1 and 2 bracket the limit; the observed order's value is reported
  // (inside [1, 2] it lies between them, outside it is no bound: order 0.15 took the cap's range to +13 %).
  const std::size_t m = limits.size();
  const Convergence e = richardson(limits[m - 3], limits[m - 2], limits[m - 1], eps_ratio);
  std::vector<double> ends{richardson_limit(limits[m - 2], limits[m - 1], eps_ratio, 1.0),
                           richardson_limit(limits[m - 2], limits[m - 1], eps_ratio, 2.0)};
  const double margin = grid_gci[m - 1] * std::abs(limits[m - 1]);
  const double lo = *std::min_element(ends.begin(), ends.end()) - margin,
               hi = *std::max_element(ends.begin(), ends.end()) + margin;
  const bool inside = s.exact >= lo && s.exact <= hi;
  ctx.check_true(
      s.what + ": sharp-interface limit (grid-converged at each eps, then eps -> 0" +
          (m > 3 ? " over the finest three widths" : "") + ") against " + s.reference,
      fmt::format("{:.4f} ({})", s.exact, s.reference),
      fmt::format("[{:.4f}, {:.4f}]: {:.4f} / {:.4f} with the orders 1 / 2, +- {:.4f}", lo, hi, ends[0], ends[1],
                  margin),
      inside,
      "the exact value must lie in the range of the eps -> 0 extrapolations with the formal orders 1 and 2, widened "
      "by the finest width's grid convergence index (Roache, factor of safety 1.25); until the report at 98c6711 the "
      "range also took in the observed order's extrapolation, and until the report at cde774c this column showed "
      "the observed order's extrapolation, not the range");
  ctx.write_csv(
      s.csv,
      {{"eps (R)", widths}, {fmt::format("grid-converged {} (-)", s.symbol), limits}, {"grid GCI (-)", grid_gci}});
  std::string coarse;
  if (m > 3) {  // what the coarsest three widths alone gave
    const Convergence c = richardson(limits[0], limits[1], limits[2], eps_ratio);
    coarse = fmt::format(
        "; from the coarsest three widths alone it was {} (observed order {:.2f}), {:.4f} / {:.4f} with the orders 1 / "
        "2",
        c.monotone ? fmt::format("{:.4f}", c.limit) : std::string("not monotone"), c.order,
        richardson_limit(limits[1], limits[2], eps_ratio, 1.0), richardson_limit(limits[1], limits[2], eps_ratio, 2.0));
  }
  return {fmt::format("The limits taken in order, {} ({} {} {:.4f}): {}then eps -> 0{}: {} (observed order {:.2f}), "
                      "{:.4f} / {:.4f} with the orders 1 / 2{}. ",
                      s.what, s.reference, s.symbol, s.exact, series, m > 3 ? " from the finest three widths" : "",
                      e.monotone ? fmt::format("{:.4f}", e.limit) : std::string("not monotone"), e.order, ends[0],
                      ends[1], coarse),
          values, limits, inside};
}

// The bridge's pressure: widths 1.5 dr of `coarsest` columns (24 / 36 / 54, and 81 for 30/30), each on three grids
// refined by 1.5 (121.5 -> 122 columns). 30/30's fourth width showed that its coarsest three were not yet in the
// asymptotic range in eps (the scene's text).
std::string bridge_limit(SceneContext& ctx, const Case& k, const std::vector<int>& coarsest) {
  return ordered_limit(ctx, {fmt::format("pressure, theta {:.0f}/{:.0f}", k.ti, k.tj), "P", "Young-Laplace",
                             meniscus(k, 0.1).pressure, coarsest, 1.5,
                             [&](int n, double cahn) { return hold(k, n, cahn).pressure; },
                             fmt::format("dyn-static-bridge-sharp-limit-{:.0f}-{:.0f}.csv", k.ti, k.tj)})
      .text;
}

// The 30/30 bridge's pressure at the fixed width eps = 1.5 dr of 36 columns (the ordered limit's second width,
// whose series there was not monotone before the wetting condition's correction at 96c6979) on three more grids,
// eps / dr = 2, 2.67, 3.54 (48 / 64 / 85 columns), and what was found behind it (probed).
std::string fixed_width_sweep(SceneContext& ctx) {
  const Case k{30, 30, 0.0};
  const double r_out = GridParams{}.r_out, eps = GridParams{}.cahn * r_out / 36;
  const std::vector<int> grids{48, 64, 85};
  std::vector<double> cahn, p;
  for (int n : grids) {
    cahn.push_back(eps * n / r_out);
    p.push_back(hold(k, n, cahn.back()).pressure);
  }
  const Convergence c = richardson(p[0], p[1], p[2], 4.0 / 3.0);
  ctx.write_csv("dyn-static-bridge-fixed-width.csv", {{"eps / dr (-)", cahn}, {"P (-)", p}});
  return fmt::format(
      "At eps = {:.4f} R fixed, theta 30/30 also on {} / {} / {} columns (eps / dr = {:.2f} / {:.2f} / {:.2f}): P = "
      "{:.5f} / {:.5f} / {:.5f}, ratio of differences {:.3f} ({}). Finding (a correction at 96c6979, solved by Newton "
      "steps since 7b0231a): the wetting condition took (1 - phi^2) at the wall row's cell centre, half a cell off "
      "the wall, not on the wall face: a first-order error in dz / eps that grows with cos(theta). It now takes the "
      "face's phi, the mean of the wall row's and the ghost's (nearer the wall row where the wall cells are too tall "
      "for the interface to keep a unique root, cos(theta) h / (sqrt(2) eps) > 0.75). Before it (probed at 274e352), "
      "at eps = 0.0500 R on 36 "
      "columns the held 30/30 bridge's P was 1.0529 / 1.0353 / 1.0223 / 1.0160 on 16 / 24 / 36 / 48 rows (held to t "
      "= 2.4), and with it 0.9833 / 0.9834 / 0.9831 / 0.9837 (probed at 8851f2d, the face's phi in fixed-point "
      "sweeps). So at a fixed "
      "width the default refinement (rows with columns) carried that error, by steps that grew with eps / dr: at eps "
      "= 0.0500 R, P fell from 1.0448 on 24 columns to 1.0271 on 122 (eps / dr = 7.6, the bound on eps / dr raised "
      "from 4 to 8 for the probe), and held to a steady state (t = 9.6) it was 1.0386 / 1.0350 / 1.0294 / 1.0205 on "
      "24 / 36 / 54 / 81 columns, while 60/60 and 90/90, where cos(theta) is smaller or zero, converged at that "
      "width (2.6931 / 2.7119 / 2.7194 / 2.7226 and 4.6382 / 4.6659 / 4.6779 / 4.6843). With the face's phi the "
      "30/30 series at eps = 0.0500 R was 0.9982 / 1.0058 / 1.0100 / 1.0120 on 24 / 36 / 54 / 81 columns (probed at "
      "8851f2d), monotone. The correction moved S* of the test RuptureDistanceHardlyMovesAtFixedInterfaceWidth on 24 "
      "/ 36 / 54 columns from 0.6630 / 0.6564 / 0.6511 to 0.6815 / 0.6796 / 0.6771, and the 36-column bridge's P at t "
      "= 0.15 from +2.8 % to -0.7 % off Young-Laplace. Seen on the way (probed at 274e352, before it): the held "
      "bridge's largest speeds are in the gas, beside the walls and at the front of the gas's rise to its "
      "Gibbs-Thomson bulk phi = -1 + mu_c eps sqrt(2) / 3 (-0.988 at eps = 0.0500 R), a front of degenerate "
      "diffusion a few cells wide that spreads out from the bridge; at 30 deg a film of that liquid creeps along the "
      "spheres ahead of it (phi + 1 = 0.02 in the wall row at r = 0.7 by t = 4.8, where the midplane's gas is still "
      "at -1), but switching the wetting flux off where the wall cell's |phi| > 0.985 moved the steady P by at most "
      "0.0013; the pressure also drifted during the hold, to t = 3 by a further 0.15-0.25 % on 36 / 54 / 81 columns "
      "at eps = 0.0333 R, more on the finer grids. ",
      eps, grids[0], grids[1], grids[2], cahn[0], cahn[1], cahn[2], p[0], p[1], p[2], c.q,
      c.monotone ? "monotone" : "not monotone");
}

// The pressure of the 30/30 bridge against the interface's resolution: eps = 1, 1.5, 2 dr on the
// finest fast grid, and eps = 2 dr on three grids (ratio 1.5) with Richardson's estimate (eps and dr
// -> 0 together).
std::string profile_resolution(SceneContext& ctx) {
  const Case k{30, 30, 0.0};
  const double p_yl = meniscus(k, 0.1).pressure;
  std::vector<double> cahns{1.0, 1.5, 2.0}, p_cahn;
  for (double c : cahns) p_cahn.push_back(hold(k, 54, c).pressure);
  const std::vector<int> grids{36, 54, 81};
  std::vector<double> p2;
  for (int n : grids) p2.push_back(n == 54 ? p_cahn[2] : hold(k, n, 2.0).pressure);  // 54 with eps = 2 dr: run above
  const Convergence c = richardson(p2[0], p2[1], p2[2], 1.5);
  ctx.check_true("pressure, theta 30/30, eps = 2 dr: monotone convergence on 36 / 54 / 81 columns", "> 1", c.q,
                 c.monotone, "Richardson extrapolation needs monotone convergence");
  ctx.write_csv("dyn-static-bridge-resolution.csv", {{"eps / dr (-)", cahns}, {"P on 54 columns (-)", p_cahn},
                                                    {"columns (-)", {36.0, 54.0, 81.0}}, {"P with eps = 2 dr (-)", p2}});
  return fmt::format(
             "Interface resolution, theta 30/30 (Young-Laplace P {:.4f}): on 54 x 36 cells P = {} with eps = {} dr; "
             "with eps = 2 dr on 36 / 54 / 81 columns P = {} (ratio of differences {:.2f}, observed order {:.2f}, "
             "Richardson P = {:.4f}, GCI {:.1f} %). ",
             p_yl, fmt::format("{:.4f}", fmt::join(p_cahn, " / ")), fmt::format("{}", fmt::join(cahns, " / ")),
             fmt::format("{:.4f}", fmt::join(p2, " / ")), c.q, c.order, c.limit, 100.0 * c.gci) +
         bridge_limit(ctx, k, {24, 36, 54, 81}) + fixed_width_sweep(ctx) +
         bridge_limit(ctx, Case{20, 40, 0.0}, {24, 36, 54});
}

// The x in [lo, hi] where the increasing function f reaches `target` (bisection to round-off).
template <typename F>
double increasing_root(const F& f, double target, double lo, double hi) {
  for (int it = 0; it < 100; ++it) (f(0.5 * (lo + hi)) < target ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

constexpr double kCapWall = -0.4;  // the caps' lower wall: the plate, or the sphere's tip (gap 0.8 to the mirror)

// A sessile cap of radius a meeting the lower wall at theta, exact at rest with P = 2 / a. On the unit sphere
// its centre lies d = sqrt(1 + a^2 - 2 a cos theta) from the sphere's, and the liquid outside the sphere is the
// cap's sphere less the lens the two share; on the plate it is a spherical segment.
struct CapShape {
  bool plate;
  double centre_z(double a, double theta) const {
    return plate ? kCapWall - a * std::cos(theta) : kCapWall - 1.0 + std::sqrt(1.0 + a * a - 2.0 * a * std::cos(theta));
  }
  double thickness(double a, double theta) const { return centre_z(a, theta) + a - kCapWall; }  // on the axis
  double volume(double a, double theta) const {
    if (plate) return wp::core::pi * a * a * a * (2.0 - 3.0 * std::cos(theta) + std::pow(std::cos(theta), 3)) / 3.0;
    const double d = std::sqrt(1.0 + a * a - 2.0 * a * std::cos(theta));
    const double lens = wp::core::pi * std::pow(1.0 + a - d, 2) *
                        (d * d + 2.0 * d * a - 3.0 * a * a + 2.0 * d + 6.0 * a - 3.0) / (12.0 * d);
    return 4.0 / 3.0 * wp::core::pi * a * a * a - lens;
  }
  // The radius for a volume (the volume grows with a).
  double radius(double v, double theta) const {
    return increasing_root([&](double a) { return volume(a, theta); }, v, 0.01, 2.0);
  }
  // The angle of the cap with volume v and its apex at z = apex (at a fixed volume the apex rises with theta).
  double angle(double v, double apex) const {
    const auto apex_at = [&](double t) {
      const double a = radius(v, t);
      return centre_z(a, t) + a;
    };
    return increasing_root(apex_at, apex, 0.05, wp::core::pi - 0.05);
  }
  // The angle of the cap with volume v and radius a (at a fixed radius the volume grows with theta).
  double angle_for_radius(double v, double a) const {
    return increasing_root([&](double t) { return volume(a, t); }, v, 0.05, wp::core::pi - 0.05);
  }
};

// The phi = 0 crossing on the axis (the first cell column), from below.
double apex_z(const FlowSnapshot& s) {
  for (int j = 0; j + 1 < s.nz; ++j) {
    const auto k = static_cast<std::size_t>(j * s.nr), n = static_cast<std::size_t>((j + 1) * s.nr);
    if (s.phi[k] > 0.0 && s.phi[n] <= 0.0) return s.z[k] + s.phi[k] / (s.phi[k] - s.phi[n]) * (s.z[n] - s.z[k]);
  }
  throw wp::core::SolverError("sessile cap: no phi = 0 crossing on the axis");
}

struct CapResult {
  double pressure_error;      // P a / 2 - 1, a of the exact cap with the model's sharp volume
  double angle_deg;           // the contact angle of the exact cap with the model's volume and apex
  double pressure_angle_deg;  // ... with the model's volume and radius 2 / P
};

// Rows for square cells on the axis (dz = dr: the gap -2 kCapWall over r_out), as the bridges' cells are near
// their contact lines; the caps' cells were 1.5 x taller than wide before (nz = 2 nr / 3, kept as a comparison).
int square_rows(int nr) { return static_cast<int>(std::lround(nr * -2.0 * kCapWall / GridParams{}.r_out)); }

// The cap held for t = 0.15 under a mirror plane at z = -kCapWall, the liquid pressure averaged over the
// second half (steady by then: the apex angle of a 30 deg cap on 54 columns moves 0.03 deg by t = 1.2, probed on the
// caps' earlier cells, 1.5 x taller than wide).
CapResult hold_cap(const CapShape& shape, double a, double theta_deg, int nr, double cahn, int nz) {
  FlowParams f;
  f.ca = 1e-2;
  f.we = dynamic::thesis::water_weber(f.ca);
  f.speed = 0.0;
  FlowCase c;
  c.gap = -2.0 * kCapWall;
  c.flow = f;
  c.grid.nr = nr;
  c.grid.nz = nz;
  c.grid.cahn = cahn;
  const double theta = wp::core::deg_to_rad(theta_deg);
  c.lower = {shape.plate ? WallKind::plate : WallKind::sphere, theta};
  c.upper = {WallKind::symmetry, wp::core::pi / 2};
  c.liquid = sphere_drop(a, shape.centre_z(a, theta));
  DynamicBridge b(c);
  const double t_end = 0.15;
  double sum = 0.0, weight = 0.0;
  while (b.state().time < t_end) {
    b.step(t_end);
    if (b.state().time > 0.5 * t_end) sum += b.state().liquid_pressure * b.dt(), weight += b.dt();
  }
  const double v = b.state().sharp_volume, p = sum / weight, deg = 180.0 / wp::core::pi;
  return {p * shape.radius(v, theta) / 2.0 - 1.0, shape.angle(v, apex_z(b.snapshot())) * deg,
          shape.angle_for_radius(v, 2.0 / p) * deg};
}

struct CapSeries {
  std::string text;
  std::vector<CapResult> at30;  // the 30 deg caps, one per grid
};

// Caps at each angle on each grid, the finest checked.
CapSeries cap_series(SceneContext& ctx, const CapShape& shape, double a, const std::vector<int>& grids,
                     const std::vector<double>& angles, std::vector<Column>& cols) {
  std::vector<CapResult> at30;
  const std::string wall = shape.plate ? "plate" : "sphere";
  std::vector<std::string> parts;
  for (double th : angles) {
    std::vector<CapResult> res;
    std::vector<double> e, ang, pang;
    for (int n : grids) {
      res.push_back(hold_cap(shape, a, th, n, GridParams{}.cahn, square_rows(n)));
      e.push_back(100.0 * res.back().pressure_error);
      ang.push_back(res.back().angle_deg);
      pang.push_back(res.back().pressure_angle_deg);
    }
    cols.push_back({fmt::format("{} cap pressure error {:.0f} deg (%)", wall, th), e});
    cols.push_back({fmt::format("{} cap apex angle {:.0f} deg (deg)", wall, th), ang});
    cols.push_back({fmt::format("{} cap pressure angle {:.0f} deg (deg)", wall, th), pang});
    ctx.check_close(fmt::format("sessile cap on a {}, {:.0f} deg, finest grid: pressure", wall, th), 0.0,
                    res.back().pressure_error, wp::core::Tolerance{0.03, 0.0}, "as for the bridge's pressure");
    parts.push_back(fmt::format("{:.0f} deg {:+.2f} (apex angle {:.1f}, pressure angle {:.1f} deg)", th,
                                fmt::join(e, " / "), fmt::join(ang, " / "), fmt::join(pang, " / ")));
    if (th == 30.0) at30 = res;
  }
  return {
      fmt::format("on the {} (radius {}) on {} columns: {}", wall, a, fmt::join(grids, " / "), fmt::join(parts, "; ")),
      at30};
}

// A thicker 30 deg cap on the plate (radius 0.9) in the sharp-interface limit taken in order, as the sphere's cap:
// widths 1.5 dr of 36 / 54 / 81 columns, each on three grids refined by 4 / 3. The coarsest grid of each width is
// the tied grid, so the runs also tell whether the default width's error on the plate is the cap's thinness or the
// resolution of eps = 1.5 cells, which the tied grids carry unchanged.
std::string thick_plate_cap(SceneContext& ctx, const CapShape& plate) {
  constexpr double kProbedShift = 5.5;  // % in the caps' P from the scaled condition (probed at 98c6711, the text)
  const double a = 0.9, cahn0 = GridParams{}.cahn, r_out = GridParams{}.r_out;
  const std::vector<int> widths{36, 54, 81};
  const LimitResult lim = ordered_limit(
      ctx, {"sessile cap on a plate (radius 0.9), 30 deg, P a / 2", "P a / 2", "the exact cap", 1.0, widths, 4.0 / 3.0,
            [&](int n, double cahn) { return 1.0 + hold_cap(plate, a, 30.0, n, cahn, square_rows(n)).pressure_error; },
            "dyn-static-bridge-sharp-limit-plate-cap-30.csv"});
  std::vector<double> tied, converged;  // pressure errors (%): tied grids, and each width's grid-converged value
  for (std::size_t k = 0; k < widths.size(); ++k)
    tied.push_back(100.0 * (lim.values[k][0] - 1.0)), converged.push_back(100.0 * (lim.limits[k] - 1.0));
  ctx.write_csv("dyn-static-bridge-thick-plate-cap.csv",
                {{"columns (-)", std::vector<double>(widths.begin(), widths.end())},
                 {"pressure error at eps = 1.5 dr (%)", tied},
                 {"grid-converged pressure error at eps = 1.5 dr of these columns (%)", converged}});
  // Young's law on the grid with the discrete planar tension: cos(theta_h) = cos(theta) sigma / sigma_h
  const double sigma_h = lattice_potential(cahn0).mean, th = wp::core::deg_to_rad(30.0);
  const double dtheta = (th - std::acos(std::cos(th) / sigma_h)) * 180.0 / wp::core::pi;
  const double resolution = tied[1] - converged[1];  // on 54 columns: the tied error less the width's own
  return fmt::format(
      "A thicker 30 deg cap on the plate (radius {}, {:.1f} eps thick on the axis at {} columns) shows why: with the "
      "width tied to the grid its pressure error is {:+.2f} / {:+.2f} / {:+.2f} % on {} / {} / {} columns, while at "
      "each of those widths held fixed it converges under grid refinement, to {:+.2f} / {:+.2f} / {:+.2f} % (the "
      "limits taken in order, below). So at the default width most of the plate cap's error is the resolution of eps "
      "= {} cells, which the tied grids carry unchanged, not the cap's thinness; the model's sharp-interface limit "
      "{} the exact cap. {}Which error of the resolution it is, is not yet known. The condition's local error "
      "is not it: across the wall face, where the profile is tanh in the distance along the interface's normal, the "
      "face mean asks a difference delta (1 - phi_f^2), delta = cos(theta) dz / (sqrt(2) eps), where the profile has "
      "2 tanh(delta / 2) at the contact line, 1 + delta^2 / 12 times less (1.4 % in cos(theta) at 30 deg and eps = "
      "1.5 dz: the angle 1.4 deg smaller). Scaled by 2 tanh(delta / 2) / delta (probed at 98c6711, the code not "
      "kept), the condition moved the caps' pressure by +5.4 to +5.7 %: the radius 0.5 cap to -0.54 / +0.73 % on 54 "
      "/ 81 columns and the radius 0.9 cap to +1.91 / +2.15 %, and the 30/30 bridge's P on 54 columns from 0.9585 to "
      "1.0117 (Young-Laplace 0.9722). That is {:.1f} times the thick cap's resolution error on {} columns ({:+.2f} %, "
      "its tied error less its width's grid-converged error). The face mean's wall energy is exact on the grid, "
      "which is why: on a plate the wall row's equation is the variation of a wall energy F(phi_w) whose jump "
      "between the phases is the integral of (1 - phi_f^2) (1 - delta phi_f) dphi_f over [-1, 1], 4 / 3 as in the "
      "continuum for any delta, so the scaling took delta^2 / 12 off Young's wall energy. The discrete interface's "
      "own tension is a candidate: at eps = {} dr a planar interface aligned with the grid has sigma_h = {:.4f} "
      "sigma (lattice_potential, dyn-interface-pinning), so Young's law on the grid, cos(theta_h) = cos(theta) sigma "
      "/ sigma_h, makes the angle {:.2f} deg smaller at 30 deg. With the wall energy scaled by sigma_h / sigma "
      "instead (probed at 4aded06 and 40ef4a2, the code not kept) the radius 0.5 cap was -2.90 / -1.70 % on 54 / 81 "
      "columns and the radius 0.9 cap -0.49 / -0.33 %, and the 30 deg cap on the sphere -0.73 / -0.79 / -0.20 % on "
      "36 / 54 / 81 columns, but the tied 30/30 bridge's P rose to 1.0308 / 1.0024 / 0.9934 / 0.9921 on 24 / 36 / 54 "
      "/ 81 columns, past Young-Laplace (0.9722) by about +2 % where it was about -1.6 % below it, and the tied S* "
      "at Ca = 0.01 (dyn-grid-study) by +0.004 (0.7074 / 0.7198 / 0.7269 on 32 / 48 / 72 columns). So on the plate "
      "the discrete tension accounts for most of the tied error, and on the spheres' sheared grid the bridge's tied "
      "error is about half of what that scaling shifts (probed). Neither scaling is taken: each is probed on these "
      "cases only.",
      a, plate.thickness(a, th) / (cahn0 * r_out / widths[1]), widths[1], tied[0], tied[1], tied[2], widths[0],
      widths[1], widths[2], converged[0], converged[1], converged[2], cahn0,
      lim.exact_in_range ? "brackets" : "does not bracket", lim.text, kProbedShift / std::abs(resolution), widths[1],
      resolution, cahn0, sigma_h, dtheta);
}

// The wetting condition on the curved wall alone: sessile caps (no neck to amplify an error) on the sphere at
// 30 / 60 / 90 deg on 36 / 54 / 81 columns (24 leave no cell of a thin cap's bulk, phi > 0.9, to read the
// pressure from) and on the plate at 30 / 60 deg on 54 / 81 (radius 0.5: a thinner cap leaves no bulk on 36),
// all on square cells; the 30 deg caps on the sphere and on the plate (radius 0.9) also in the sharp-interface
// limit taken in order, and the sphere's on the taller cells of the caps' grid before, as a comparison.
std::string sessile_caps(SceneContext& ctx) {
  const double a_sphere = 0.45, a_plate = 0.5;  // the caps' radii
  const std::vector<int> grids{36, 54, 81};
  std::vector<Column> cols{{"columns (-)", std::vector<double>(grids.begin(), grids.end())}};
  const std::vector<int> plate_grids{54, 81};
  std::vector<Column> plate_cols{{"columns (-)", std::vector<double>(plate_grids.begin(), plate_grids.end())}};
  const CapShape sphere{false}, plate{true};
  const CapSeries on_sphere = cap_series(ctx, sphere, a_sphere, grids, {30.0, 60.0, 90.0}, cols);
  const CapSeries on_plate = cap_series(ctx, plate, a_plate, plate_grids, {30.0, 60.0}, plate_cols);
  const std::vector<CapResult>& at30 = on_sphere.at30;
  const double cahn0 = GridParams{}.cahn;
  // P a / 2 of the 30 deg cap on the sphere at the widths 1.5 dr of 36 / 54 / 81 columns, each on three grids
  // refined by 4 / 3 (eps / dr = 1.5, 2, 2.67: a ratio of 1.5 would ask 182 columns, about 2.4 x the cost of 144, as
  // a run costs ~ n^3.7 here); the tied runs above are the coarsest of each.
  const auto cap_value = [&](int n, double cahn) {
    for (std::size_t k = 0; k < grids.size(); ++k)
      if (grids[k] == n && std::abs(cahn - cahn0) < 1e-12) return 1.0 + at30[k].pressure_error;
    return 1.0 + hold_cap(sphere, a_sphere, 30.0, n, cahn, square_rows(n)).pressure_error;
  };
  const std::string limit =
      ordered_limit(ctx, {"sessile cap on a sphere, 30 deg, P a / 2", "P a / 2", "the exact cap", 1.0, grids, 4.0 / 3.0,
                          cap_value, "dyn-static-bridge-sharp-limit-cap-30.csv"})
          .text;
  // the same 30 deg caps on cells 1.5 x taller than wide (the caps' grid before): eps = 1.5 dr is one cell height
  const std::vector<int> tall_grids{grids[1], grids[2]};
  std::vector<CapResult> tall;
  for (int n : tall_grids) tall.push_back(hold_cap(sphere, a_sphere, 30.0, n, cahn0, 2 * n / 3));
  ctx.write_csv("dyn-static-bridge-caps.csv", cols);
  ctx.write_csv("dyn-static-bridge-plate-caps.csv", plate_cols);
  std::vector<double> te, ta, se, sa;
  for (std::size_t k = 0; k < tall.size(); ++k) {  // the square-cell caps on the same grids (grids[1], grids[2])
    te.push_back(100.0 * tall[k].pressure_error), ta.push_back(tall[k].angle_deg);
    se.push_back(100.0 * at30[k + 1].pressure_error), sa.push_back(at30[k + 1].angle_deg);
  }
  ctx.write_csv("dyn-static-bridge-cap-aspect.csv", {{"columns (-)", {tall_grids.begin(), tall_grids.end()}},
                                                     {"sphere cap pressure error 30 deg on square cells (%)", se},
                                                     {"sphere cap apex angle 30 deg on square cells (deg)", sa},
                                                     {"sphere cap pressure error 30 deg on cells dz = 1.5 dr (%)", te},
                                                     {"sphere cap apex angle 30 deg on cells dz = 1.5 dr (deg)", ta}});
  // how steep P is in theta at a fixed volume: the radius's rise for one degree less at 30 deg
  auto per_degree = [](const CapShape& shape, double a) {
    const double th = wp::core::deg_to_rad(30.0), v = shape.volume(a, th);
    return 100.0 * (shape.radius(v, th - wp::core::deg_to_rad(1.0)) / a - 1.0);
  };
  // first order in dr at a fixed eps / dr, from the two finest grids: the part of the default width's error
  // that does not fall with the grid
  const auto fixed_ratio = [](const std::vector<CapResult>& r, const std::vector<int>& n) {
    const double c = r[r.size() - 2].pressure_error, f = r.back().pressure_error;
    const double ratio = static_cast<double>(n.back()) / n[n.size() - 2];
    return 100.0 * (f + (f - c) / (ratio - 1.0));
  };
  const std::string slope = fmt::format(
      "Finding: at the default width the 30 deg caps do not tend to the exact cap as the tied grid is refined. "
      "Extrapolated to dr -> 0 at a fixed eps / dr = {} (first order, from {} / {} columns) the pressure error is "
      "{:+.1f} % on the sphere and {:+.1f} % on the plate; before the wetting condition's correction at 96c6979 "
      "(the report at e189bfb) they were -2.2 % and -1.6 %, and the plate's cap was +0.9 % on 81 columns. The "
      "correction takes the condition's (1 - phi^2) on the wall face, which made the bridges' fixed-width series "
      "converge, and it left the plate cap's pressure low at the default width (a smaller angle, by about a degree). "
      "{} The limits taken in order (above) give the exact cap on the sphere. Probed before the correction, with "
      "the former pressure mean (2bbd857): "
      "at eps / dr = 2 and 2.67 the same extrapolation gave -0.5 % and +0.3 % (72 / 108 and 96 / 144 columns); "
      "the apex angle's deficit grew with the wall's slope at the contact line (0.2 / 1.0 / 1.3 deg for caps of "
      "radius 0.3 / 0.45 / 0.6, where the sphere slopes 12 / 20 / 32 deg, on 54 columns), which we read then as a "
      "resolution error of eps = {} cells on the sloped wall; the geometric condition of Ding & Spelt (2007), n . "
      "grad phi = -cot(theta) |t . grad phi|, gave -4.30 % against -4.49 % on 54 columns (our trial of it went wrong "
      "on the plate, -46 %); and in the wall row the r-faces' difference along the column is centred (the mean of "
      "the interior difference and the wall face's, the second-order closure), where the interior difference alone "
      "gave -6.58 % and the wall face's alone -2.53 % (-1.76 % on 81 columns). The wall face's difference alone is "
      "a first-order closure, whose wall-row error on a smooth phi is 2-5 x the centred one's (32 to 128 columns, "
      "the field of the test LaplacianOnTheShearedSphereGridConverges), so the centred closure stays (the trial code "
      "was not kept). For small angles on spheres use at least 2 cells across the interface (`--interface-cells "
      "2`).",
      cahn0, grids[grids.size() - 2], grids.back(), fixed_ratio(at30, grids), fixed_ratio(on_plate.at30, plate_grids),
      thick_plate_cap(ctx, plate), cahn0);
  return fmt::format(
      "Sessile caps (exact P = 2 / a; pressure errors in %; apex angle: the contact angle of the exact cap with the "
      "model's volume and apex height; pressure angle: with its volume and radius 2 / P) {}; {}. At a fixed volume "
      "a 30 deg cap's radius grows by {:.1f} % on the sphere ({:.1f} % on the plate) for each degree less, so a 3 % "
      "check on its pressure asks the angle to within about a degree. Finding: the caps' cells are square on the "
      "axis (dz = dr), as the bridges' are near their contact lines; on cells 1.5 x taller than wide (nz = 2 nr / 3, "
      "the caps' grid before), where eps = 1.5 dr is one cell height across the rows, the 30 deg cap on the sphere "
      "on {} columns is {:+.2f} % (apex angle {:.1f} deg), against {:+.2f} % ({:.1f} deg) on square cells (before "
      "the wetting condition's correction at 96c6979, -5.05 / -5.80 % against -2.82 / -2.61 %, the report at "
      "e189bfb: that part of the error grew with the cells' height, as the condition's error in dz / eps did; the "
      "finding above). On square cells the 30 deg cap on the sphere is "
      "{:+.2f} % on the finest grid at the default width, where the plate's is {:+.2f} %; the cap is {:.1f} eps "
      "thick on the axis there. {} {}",
      on_sphere.text, on_plate.text, per_degree(sphere, a_sphere), per_degree(plate, a_plate),
      fmt::join(tall_grids, " / "), fmt::join(te, " / "), fmt::join(ta, " / "), fmt::join(se, " / "),
      fmt::join(sa, " / "), 100.0 * at30.back().pressure_error, 100.0 * on_plate.at30.back().pressure_error,
      sphere.thickness(a_sphere, wp::core::deg_to_rad(30.0)) / (cahn0 * GridParams{}.r_out / grids.back()), limit,
      slope);
}

void run(SceneContext& ctx) {
  const std::vector<Case> cases{{30, 30, 0.0}, {20, 40, 0.0}, {30, 30, 0.5}, {60, 60, 0.0}};
  const std::vector<int> grids = ctx.full() ? std::vector<int>{24, 36, 54, 81} : std::vector<int>{24, 36, 54};
  std::vector<double> h;
  for (int n : grids) h.push_back(0.8 / n);
  std::vector<Column> cols{{"dr (R)", h}};
  Figure fig{"dyn-static-bridge.png", "Static bridge (S = 0.4, V = 0.1): error against Young-Laplace", "radial cell size dr / R",
             "relative error", true, true, {}};
  std::string got;
  std::vector<double> own_neck;       // the model's P against the exact P of a meniscus with the model's neck, - 1
  std::vector<double> amplification;  // (1 / r_neck + |kappa_meridian|) / P of the exact meniscus
  bool errors_fall = true;            // every case's pressure error falls from grid to grid
  for (const Case& k : cases) {
    const Meniscus exact = meniscus(k, 0.1);
    const double neck = exact.neck, neck_z = exact.neck_z, p_neck = exact.pressure;
    amplification.push_back((1.0 / neck + std::abs(p_neck - 1.0 / neck)) / p_neck);
    std::vector<double> ep, en, ef, eprof, sp, dv;
    Held last{};
    for (int n : grids) {
      last = hold(k, n);
      ep.push_back(std::abs(last.pressure / p_neck - 1.0));
      en.push_back(std::abs(last.neck / neck - 1.0));
      ef.push_back(std::abs(last.force / exact.force - 1.0));
      eprof.push_back(profile_error(last.last, exact.profile));
      sp.push_back(last.max_speed * 1e-2);  // spurious-current capillary number Ca |u|
      dv.push_back(last.drift);
    }
    errors_fall = errors_fall && std::is_sorted(ep.rbegin(), ep.rend()) && ep.front() > ep.back();
    const std::string name = fmt::format("theta {:.0f}/{:.0f} Bo {}", k.ti, k.tj, k.bond);
    cols.push_back({"pressure error " + name + " (-)", ep});
    cols.push_back({"neck error " + name + " (-)", en});
    cols.push_back({"force error " + name + " (-)", ef});
    cols.push_back({"profile error " + name + " (-)", eprof});
    cols.push_back({"Ca_spurious " + name + " (-)", sp});
    cols.push_back({"sharp volume drift " + name + " (-)", dv});
    fig.series.push_back({"pressure " + name, "dyn-static-bridge.csv", "dr (R)", "pressure error " + name + " (-)", "line"});
    fig.series.push_back({"neck " + name, "dyn-static-bridge.csv", "dr (R)", "neck error " + name + " (-)", "dashed"});
    if (k.bond == 0.0)
      fig.series.push_back(
          {"force " + name, "dyn-static-bridge.csv", "dr (R)", "force error " + name + " (-)", "points"});
    // Tolerances: the pressure and neck carry an O(eps) diffuse-interface error; 3 % is eps / neck
    // at eps = dr on the finest default grid (dr = 0.015, neck ~ 0.23) times 0.5, kept when the
    // default width became 1.5 dr.
    ctx.check_close(
        "pressure at the neck, " + name + ", finest grid", p_neck, last.pressure, wp::core::Tolerance{0.0, 0.03},
        "O(eps / neck) diffuse-interface error: half of eps / neck = 0.065 at eps = dr on the finest default grid "
        "(not loosened for the default 1.5 dr)");
    ctx.check_close("neck radius, " + name + ", finest grid", neck, last.neck, wp::core::Tolerance{0.0, 0.03},
                    "as for the pressure");
    ctx.check_close(
        "profile: largest |r / r_exact(z) - 1| of the phi = 0 contour over the rows, " + name + ", finest grid", 0.0,
        eprof.back(), wp::core::Tolerance{0.03, 0.0}, "as for the pressure");
    // With gravity the midplane carries the weight of the liquid beyond it too: not the force on a sphere.
    if (k.bond == 0.0)
      ctx.check_close("axial force on the spheres (midplane stress), " + name + ", finest grid", exact.force,
                      last.force, wp::core::Tolerance{0.0, 0.03}, "as for the pressure");
    if (k.ti != k.tj || k.bond != 0.0)
      ctx.check_close("neck position z, " + name, neck_z, last.neck_z, wp::core::Tolerance{0.8 / grids.back(), 0.0},
                      "one radial cell: the neck is located at a cell centre on the axis");
    const double p_own = pressure_for_neck(k, exact, last.neck);
    own_neck.push_back(last.pressure / p_own - 1.0);
    got += fmt::format(
        "{}: Young-Laplace P at the neck {:.4f}, neck {:.4f} at z = {:+.4f}; finest grid {:.4f}, {:.4f} at z = "
        "{:+.4f} (the exact meniscus with that neck has P = {:.4f}: {}); errors in P {} on dr = {}; axial force "
        "{:.4f} against Young-Laplace {:.4f} (errors {}); profile errors {}; spurious currents Ca |u| = {:.1e} .. "
        "{:.1e}; sharp volume drift {:+.2f} % .. {:+.2f} %. ",
        name, p_neck, neck, neck_z, last.pressure, last.neck, last.neck_z, p_own, pc(last.pressure / p_own - 1.0),
        f3_list(ep), fmt::format("{:.4f}", fmt::join(h, " / ")), last.force, exact.force,
        fmt::format("{:.4f}", fmt::join(ef, " / ")), fmt::format("{:.4f}", fmt::join(eprof, " / ")), sp.front(),
        sp.back(), 100 * dv.front(), 100 * dv.back());
  }
  got += profile_resolution(ctx);
  got += sessile_caps(ctx);
  const auto [own_lo, own_hi] = std::minmax_element(own_neck.begin(), own_neck.end());
  const auto [amp_lo, amp_hi] = std::minmax_element(amplification.begin(), amplification.end());
  got += fmt::format(
      "Finding (a correction at 2bbd857): the liquid's pressure was the mean of p over phi > 0.9, which takes in "
      "the layer's tail, where at rest the potential form's force mu_c grad phi makes p = p_bulk - mu_c (1 - phi). It "
      "read about 1 % low: for 30/30 at eps = 0.0333 R on 36 / 54 / 81 columns at t = 0.15 the mean of p over phi > "
      "0.9 was 0.9873 / 0.9939 / 0.9855, over phi > 0.99 0.9976 / 1.0032 / 0.9956, and the mean of p + mu_c (1 - "
      "phi) over phi > 0.9 is 0.9992 / 1.0044 / 0.9964 (probed). The liquid's pressure is now that last mean, p "
      "extrapolated to phi = 1 (a bias of O(eps / size) taken out of every pressure in rungs 1, 1b and 4). With the "
      "former mean the 30 deg cap on the sphere was -3.7 % on the finest grid, outside its 3 % check, the 30/30 "
      "ordered limit 0.8023, outside its range, and the caps' 0.0333 R series not monotone; the 30/30 bridge's 0.05 R "
      "series was monotone (ratio 1.23) and was not after it, before the wetting condition's correction (96c6979). "
      "The numbers marked probed in the cap finding above were taken with the former mean. "
      "Finding: the neck is right on every grid, and at the default eps = {} dr the pressure's error {} (the errors "
      "above). Against the exact meniscus that has the model's own neck, the pressure is "
      "{} to {} off. At the neck P = 1 / r_neck + kappa_meridian is the difference of two curvatures, each {:.1f} to "
      "{:.1f} times P in size (summed), so a relative error in the capillary pressure of the two is amplified that "
      "much; the drop and the thread at this width are 0-3 % low (dyn-static-drop, dyn-interface-pinning). With eps "
      "= dr the pressure was 2-12 % low and erratic, from the lattice potential (dyn-interface-pinning). Finding (a "
      "correction at 3293d29): the wetting ghosts on the spheres were set from the wall row's difference along the "
      "row, while the wall face's gradient in the fluxes takes the mean of the wall row's and the ghost row's. On a "
      "sloped wall (n_r != 0) the condition applied was then not the one asked, by an amount that at a width tied to "
      "the grid does not fall: the pressure's error grew under refinement (+0.5 / -1.8 / -3.0 % on 24 / 36 / 54 "
      "columns for 30/30 at 1.5 dr, -4.7 % on 122), and a 30 deg cap on a sphere was 9 % low. The ghosts now solve "
      "the condition as the fluxes see it (a tridiagonal system along each wall row; plates and mirror planes are "
      "unchanged). At that commit the limits taken in order still gave the exact meniscus: at a fixed eps the "
      "pressure converged under grid refinement, by differences of 0-1.5 % that were not always monotone, and the "
      "grid-converged pressures fell toward Young-Laplace as eps fell (the diffuse-interface error, O(eps), is "
      "positive here). ",
      GridParams{}.cahn, errors_fall ? "falls as the grid is refined" : "does not fall steadily as the grid is refined",
      pc(*own_lo), pc(*own_hi), *amp_lo, *amp_hi);
  ctx.write_csv("dyn-static-bridge.csv", cols);
  ctx.figure(fig);
  ctx.thesis_states(
      "Not in the thesis: the dynamic model must hold an equilibrium bridge still (ladder rung 4 of issue 6): "
      "profile, pressure and force against the exact Young-Laplace model.");
  ctx.we_got(got);
}
const SceneInfo kInfo{"dyn-static-bridge", "Dynamic solver, rung 4: a static bridge against Young-Laplace", "4.5 (solver verification)"};
WP_REGISTER_SCENE(kInfo, run);
}  // namespace

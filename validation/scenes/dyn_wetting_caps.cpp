// Ladder rung 4b of the dynamic bridge solver: the wetting condition alone. Sessile caps (no neck to amplify an
// error) on a sphere and on a flat plate, held still, against the exact spherical cap with the model's volume:
// their Laplace pressure at the default interface width, and the sharp-interface limit taken in order.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "framework/convergence.hpp"
#include "framework/scene.hpp"
#include "rupture/dynamic/discrete_interface_tension.hpp"
#include "rupture/dynamic/dynamic_bridge.hpp"
#include "scenes/dynamic_ladder.hpp"
#include "scenes/rupture_common.hpp"
#include "scenes/sharp_interface_limit.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::rupture_scenes;
using namespace wp::validation::ladder;
using namespace wp::rupture;
using namespace wp::rupture::dynamic;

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
  std::vector<int> grids30;     // the 30 deg caps' grids (columns)
  std::vector<CapResult> at30;  // the 30 deg caps, one per grid
};

// How steep P is in theta at a fixed volume: the radius's rise (%) for one degree less at theta_deg.
double per_degree(const CapShape& shape, double a, double theta_deg) {
  const double th = wp::core::deg_to_rad(theta_deg), v = shape.volume(a, th);
  return 100.0 * (shape.radius(v, th - wp::core::deg_to_rad(1.0)) / a - 1.0);
}

std::string cap_csv(const CapShape& shape, double theta_deg) {
  return fmt::format("dyn-wetting-caps-{}-{:.0f}.csv", shape.plate ? "plate" : "sphere", theta_deg);
}

// Caps at each angle on its grids (the angle in degrees, its column counts), the finest checked; a CSV per angle.
CapSeries cap_series(SceneContext& ctx, const CapShape& shape, double a,
                     const std::vector<std::pair<double, std::vector<int>>>& runs) {
  CapSeries out;
  const std::string wall = shape.plate ? "plate" : "sphere";
  std::vector<std::string> parts;
  for (const auto& [th, grids] : runs) {
    std::vector<CapResult> res;
    std::vector<double> e, ang, pang;
    for (int n : grids) {
      res.push_back(hold_cap(shape, a, th, n, GridParams{}.cahn, square_rows(n)));
      e.push_back(100.0 * res.back().pressure_error);
      ang.push_back(res.back().angle_deg);
      pang.push_back(res.back().pressure_angle_deg);
    }
    ctx.write_csv(cap_csv(shape, th), {{"columns (-)", std::vector<double>(grids.begin(), grids.end())},
                                       {"pressure error (%)", e},
                                       {"apex angle (deg)", ang},
                                       {"pressure angle (deg)", pang}});
    ctx.check_close(fmt::format("sessile cap on a {}, {:.0f} deg, finest grid: pressure", wall, th), 0.0,
                    res.back().pressure_error, wp::core::Tolerance{0.03, 0.0},
                    fmt::format("as for the bridge's pressure (dyn-static-bridge); here it is {:.2f} deg of the "
                                "contact angle at the cap's volume",
                                3.0 / per_degree(shape, a, th)));
    parts.push_back(fmt::format("{:.0f} deg on {} columns {:+.2f} (apex angle {:.1f}, pressure angle {:.1f} deg)", th,
                                fmt::join(grids, " / "), fmt::join(e, " / "), fmt::join(ang, " / "),
                                fmt::join(pang, " / ")));
    if (th == 30.0) out.grids30 = grids, out.at30 = res;
  }
  out.text = fmt::format("on the {} (radius {}): {}", wall, a, fmt::join(parts, "; "));
  return out;
}

// The 30 deg caps' pressure error (%) extrapolated to dr -> 0 at the fixed eps / dr of the default width, from
// their two finest grids, with the orders 1 and 2: the part of the default width's error that does not fall.
std::pair<double, double> tied_limit(const CapSeries& c) {
  const std::size_t m = c.at30.size();
  const double ratio = static_cast<double>(c.grids30[m - 1]) / c.grids30[m - 2];
  const double f1 = c.at30[m - 2].pressure_error, f2 = c.at30[m - 1].pressure_error;
  return {100.0 * richardson_limit(f1, f2, ratio, 1.0), 100.0 * richardson_limit(f1, f2, ratio, 2.0)};
}

// A thicker 30 deg cap on the plate (radius 0.9) in the sharp-interface limit taken in order, as the sphere's cap:
// widths 1.5 dr of 36 / 54 / 81 columns, each on three grids refined by 4 / 3. The coarsest grid of each width is
// the tied grid, so the runs also tell whether the default width's error on the plate is the cap's thinness or the
// resolution of eps = 1.5 cells, which the tied grids carry unchanged. `thin`: the radius 0.5 caps' tied series.
std::string thick_plate_cap(SceneContext& ctx, const CapShape& plate, const CapSeries& thin) {
  constexpr double kProbedShift = 5.5;  // % in the caps' P from the scaled condition (probed at 98c6711, the text)
  const double a = 0.9, cahn0 = GridParams{}.cahn, r_out = GridParams{}.r_out;
  const std::vector<int> widths{36, 54, 81};
  const LimitResult lim = ordered_limit(
      ctx, {"sessile cap on a plate (radius 0.9), 30 deg, P a / 2", "P a / 2", "the exact cap", 1.0, widths, 4.0 / 3.0,
            [&](int n, double cahn) { return 1.0 + hold_cap(plate, a, 30.0, n, cahn, square_rows(n)).pressure_error; },
            "dyn-wetting-caps-sharp-limit-plate-cap-30.csv"});
  std::vector<double> tied, converged;  // pressure errors (%): tied grids, and each width's grid-converged value
  for (std::size_t k = 0; k < widths.size(); ++k)
    tied.push_back(100.0 * (lim.values[k][0] - 1.0)), converged.push_back(100.0 * (lim.limits[k] - 1.0));
  ctx.write_csv("dyn-wetting-caps-thick-plate-cap.csv",
                {{"columns (-)", std::vector<double>(widths.begin(), widths.end())},
                 {"pressure error at eps = 1.5 dr (%)", tied},
                 {"grid-converged pressure error at eps = 1.5 dr of these columns (%)", converged}});
  // Young's law on the grid with the discrete planar tension: cos(theta_h) = cos(theta) sigma / sigma_h, and the
  // pressure error of a cap with that angle at a fixed volume (on a plate the same for any radius)
  const double sigma_h = lattice_potential(cahn0).mean, th = wp::core::deg_to_rad(30.0);
  const double theta_h = std::acos(std::cos(th) / sigma_h), dtheta = (th - theta_h) * 180.0 / wp::core::pi;
  const double shift = 100.0 * (a / plate.radius(plate.volume(a, th), theta_h) - 1.0);
  ctx.write_csv("dyn-wetting-caps-discrete-tension.csv",
                {{"columns (-)", {static_cast<double>(widths.front()), static_cast<double>(thin.grids30.back())}},
                 {"pressure error of the angle sigma_h gives (%)", {shift, shift}},
                 {"the checks' bound (%)", {-3.0, -3.0}}});
  const auto [thin1, thin2] = tied_limit(thin);
  const double resolution = tied[1] - converged[1];  // on 54 columns: the tied error less the width's own
  return fmt::format(
      "A thicker 30 deg cap on the plate (radius {}, {:.1f} eps thick on the axis at {} columns) shows why: with the "
      "width tied to the grid its pressure error is {:+.2f} / {:+.2f} / {:+.2f} % on {} / {} / {} columns, while at "
      "each of those widths held fixed it converges under grid refinement, to {:+.2f} / {:+.2f} / {:+.2f} % (the "
      "limits taken in order, below). So at the default width most of the plate cap's error is the resolution of eps "
      "= {} cells, which the tied grids carry unchanged, not the cap's thinness; the range of the eps -> 0 "
      "extrapolations {} the exact cap. {}Which error of the resolution it is: the condition's local error is not "
      "it. Across the wall face, where the profile is tanh in the distance along the interface's normal, the "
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
      "own tension is what remains: at eps = {} dr a planar interface aligned with the grid has sigma_h = {:.4f} "
      "sigma (lattice_potential, dyn-interface-pinning), so Young's law on the grid, cos(theta_h) = cos(theta) sigma "
      "/ sigma_h, makes the angle {:.2f} deg smaller at 30 deg, which at a fixed volume is {:+.2f} % in a plate cap's "
      "pressure. The radius 0.5 cap's tied series extrapolates to {:+.2f} / {:+.2f} % (orders 1 / 2, above), a range "
      "that {} it, and the radius 0.9 cap's tied errors on {} / {} columns are {:+.2f} / {:+.2f} %: on the plate "
      "the default width's error tends to about the discrete tension's angle, just past the 3 % check, so that check "
      "fails on every grid we can run, and it is kept as it is. With the wall energy scaled by sigma_h / sigma "
      "(probed at 4aded06 and 40ef4a2, the code not kept) the radius 0.5 cap was -2.90 / -1.70 % on 54 / 81 "
      "columns and the radius 0.9 cap -0.49 / -0.33 %, and the 30 deg cap on the sphere -0.73 / -0.79 / -0.20 % on "
      "36 / 54 / 81 columns, but the tied 30/30 bridge's P rose to 1.0308 / 1.0024 / 0.9934 / 0.9921 on 24 / 36 / 54 "
      "/ 81 columns, past Young-Laplace (0.9722) by about +2 % where it was about -1.6 % below it, and the tied S* "
      "at Ca = 0.01 (dyn-grid-study) by +0.004 (0.7074 / 0.7198 / 0.7269 on 32 / 48 / 72 columns). So on the "
      "spheres' sheared grid the bridge's tied error is about half of what that scaling shifts (probed), and the "
      "scaling is not taken: it would trade the bridges' accuracy, the thesis's problem, for the plate's. ",
      a, plate.thickness(a, th) / (cahn0 * r_out / widths[1]), widths[1], tied[0], tied[1], tied[2], widths[0],
      widths[1], widths[2], converged[0], converged[1], converged[2], cahn0,
      lim.exact_in_range ? "contains" : "does not contain", lim.text, kProbedShift / std::abs(resolution), widths[1],
      resolution, cahn0, sigma_h, dtheta, shift, thin1, thin2,
      (shift - thin1) * (shift - thin2) <= 0.0 ? "holds" : "does not hold", widths[1], widths[2], tied[1], tied[2]);
}

// The wetting condition alone: sessile caps (no neck to amplify an error) on the sphere at 30 / 60 / 90 deg on
// 36 / 54 / 81 columns (24 leave no cell of a thin cap's bulk, phi > 0.9, to read the pressure from) and on the
// plate at 30 deg on 54 / 81 / 122 / 162 columns and at 60 deg on 54 / 81 (radius 0.5: a thinner cap leaves no
// bulk on 36), all on square cells; the 30 deg caps on the sphere and on the plate (radius 0.9) also in the
// sharp-interface limit taken in order, and the sphere's on the taller cells of the caps' grid before, as a
// comparison.
std::string sessile_caps(SceneContext& ctx) {
  const double a_sphere = 0.45, a_plate = 0.5;  // the caps' radii
  const std::vector<int> grids{36, 54, 81};
  const CapShape sphere{false}, plate{true};
  const CapSeries on_sphere = cap_series(ctx, sphere, a_sphere, {{30.0, grids}, {60.0, grids}, {90.0, grids}});
  const CapSeries on_plate = cap_series(ctx, plate, a_plate, {{30.0, {54, 81, 122, 162}}, {60.0, {54, 81}}});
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
                          cap_value, "dyn-wetting-caps-sharp-limit-cap-30.csv"})
          .text;
  // the same 30 deg caps on cells 1.5 x taller than wide (the caps' grid before): eps = 1.5 dr is one cell height
  const std::vector<int> tall_grids{grids[1], grids[2]};
  std::vector<CapResult> tall;
  for (int n : tall_grids) tall.push_back(hold_cap(sphere, a_sphere, 30.0, n, cahn0, 2 * n / 3));
  std::vector<double> te, ta, se, sa;
  for (std::size_t k = 0; k < tall.size(); ++k) {  // the square-cell caps on the same grids (grids[1], grids[2])
    te.push_back(100.0 * tall[k].pressure_error), ta.push_back(tall[k].angle_deg);
    se.push_back(100.0 * at30[k + 1].pressure_error), sa.push_back(at30[k + 1].angle_deg);
  }
  ctx.write_csv("dyn-wetting-caps-cap-aspect.csv", {{"columns (-)", {tall_grids.begin(), tall_grids.end()}},
                                                    {"sphere cap pressure error 30 deg on square cells (%)", se},
                                                    {"sphere cap apex angle 30 deg on square cells (deg)", sa},
                                                    {"sphere cap pressure error 30 deg on cells dz = 1.5 dr (%)", te},
                                                    {"sphere cap apex angle 30 deg on cells dz = 1.5 dr (deg)", ta}});
  const auto [sphere1, sphere2] = tied_limit(on_sphere);
  const auto [plate1, plate2] = tied_limit(on_plate);
  const std::string slope = fmt::format(
      "Finding: at the default width the 30 deg caps do not tend to the exact cap as the tied grid is refined. "
      "Extrapolated to dr -> 0 at a fixed eps / dr = {} from the finest two grids with the orders 1 / 2, the pressure "
      "error is {:+.1f} / {:+.1f} % on the sphere ({} / {} columns) and {:+.1f} / {:+.1f} % on the plate ({} / {}); "
      "before the wetting condition's correction at 96c6979 (the report at e189bfb) the first-order values from 54 / "
      "81 columns were -2.2 % on the sphere and -1.6 % on the plate, and the plate's cap was +0.9 % on 81 columns. The "
      "correction takes the condition's (1 - phi^2) on the wall face, which made the bridges' fixed-width series "
      "converge, and it left the plate cap's pressure low at the default width (a smaller angle, by about a degree). "
      "{}The limits taken in order (above) give the exact cap on the sphere. Probed before the correction, with "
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
      cahn0, sphere1, sphere2, on_sphere.grids30[1], on_sphere.grids30[2], plate1, plate2,
      on_plate.grids30[on_plate.grids30.size() - 2], on_plate.grids30.back(), thick_plate_cap(ctx, plate, on_plate),
      cahn0);
  return fmt::format(
      "Sessile caps (exact P = 2 / a; pressure errors in %; apex angle: the contact angle of the exact cap with the "
      "model's volume and apex height; pressure angle: with its volume and radius 2 / P) {}; {}. At a fixed volume "
      "a 30 deg cap's radius grows by {:.1f} % on the sphere ({:.1f} % on the plate) for each degree less, so a 3 % "
      "check on its pressure asks the angle to within {:.1f} deg on the sphere and {:.1f} deg on the plate. Finding: "
      "the caps' cells are square on the axis (dz = dr), as the bridges' are near their contact lines; on cells 1.5 x "
      "taller than wide (nz = 2 nr / 3, the caps' grid before), where eps = 1.5 dr is one cell height across the "
      "rows, the 30 deg cap on the sphere on {} columns is {:+.2f} % (apex angle {:.1f} deg), against {:+.2f} % "
      "({:.1f} deg) on square cells (before the wetting condition's correction at 96c6979, -5.05 / -5.80 % against "
      "-2.82 / -2.61 %, the report at e189bfb: that part of the error grew with the cells' height, as the condition's "
      "error in dz / eps did; the finding below). On square cells the 30 deg cap on the sphere is {:+.2f} % on the "
      "finest grid at the default width, {:.1f} eps thick on the axis there; the plate's is {:+.2f} % on {} "
      "columns. {} {}",
      on_sphere.text, on_plate.text, per_degree(sphere, a_sphere, 30.0), per_degree(plate, a_plate, 30.0),
      3.0 / per_degree(sphere, a_sphere, 30.0), 3.0 / per_degree(plate, a_plate, 30.0), fmt::join(tall_grids, " / "),
      fmt::join(te, " / "), fmt::join(ta, " / "), fmt::join(se, " / "), fmt::join(sa, " / "),
      100.0 * at30.back().pressure_error,
      sphere.thickness(a_sphere, wp::core::deg_to_rad(30.0)) / (cahn0 * GridParams{}.r_out / grids.back()),
      100.0 * on_plate.at30.back().pressure_error, on_plate.grids30.back(), limit, slope);
}

// The caps' pressure errors against the tied grid, with the angle the discrete tension gives on the plate.
Figure caps_figure(const CapShape& sphere, const CapShape& plate) {
  Figure fig{"dyn-wetting-caps.png",
             "Sessile caps at eps = 1.5 dr: pressure error against the exact cap",
             "columns (-)",
             "P a / 2 - 1 (%)",
             true,
             false,
             {}};
  for (double th : {30.0, 60.0, 90.0})
    fig.series.push_back(
        {fmt::format("sphere, {:.0f} deg", th), cap_csv(sphere, th), "columns (-)", "pressure error (%)", "line"});
  for (double th : {30.0, 60.0})
    fig.series.push_back(
        {fmt::format("plate, {:.0f} deg", th), cap_csv(plate, th), "columns (-)", "pressure error (%)", "dashed"});
  fig.series.push_back({"plate, radius 0.9, 30 deg", "dyn-wetting-caps-thick-plate-cap.csv", "columns (-)",
                        "pressure error at eps = 1.5 dr (%)", "points"});
  fig.series.push_back({"plate, 30 deg: the angle sigma_h gives", "dyn-wetting-caps-discrete-tension.csv",
                        "columns (-)", "pressure error of the angle sigma_h gives (%)", "dotted"});
  fig.series.push_back(
      {"the checks' bound", "dyn-wetting-caps-discrete-tension.csv", "columns (-)", "the checks' bound (%)", "dotted"});
  return fig;
}

void run(SceneContext& ctx) {
  ctx.thesis_states(
      "Not in the thesis: the dynamic model's contact-angle condition must give a sessile cap its exact Laplace "
      "pressure (a diagnostic of ladder rung 4 of issue 6, on the sphere and, as a control, on a flat plate).");
  ctx.we_got(sessile_caps(ctx));
  ctx.figure(caps_figure(CapShape{false}, CapShape{true}));
}
const SceneInfo kInfo{"dyn-wetting-caps", "Dynamic solver, rung 4b: the wetting condition alone, sessile caps",
                      "4.5 (solver verification)", "4b"};
WP_REGISTER_SCENE(kInfo, run);
}  // namespace

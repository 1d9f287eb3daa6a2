// Ladder rung 4 of the dynamic bridge solver: a bridge held at a fixed separation, started from
// the exact Young-Laplace equilibrium, must stay there: its pressure, neck radius and neck
// position against the exact model, for equal and unequal angles and with gravity.
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "framework/convergence.hpp"
#include "framework/scene.hpp"
#include "rupture/dynamic/dynamic_bridge.hpp"
#include "rupture/young_laplace_bridge.hpp"
#include "scenes/dynamic_ladder.hpp"
#include "scenes/rupture_common.hpp"
#include "scenes/sharp_interface_limit.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::rupture_scenes;
using namespace wp::rupture;
using namespace wp::rupture::dynamic;
using namespace wp::validation::ladder;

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
  const auto [own_lo, own_hi] = std::minmax_element(own_neck.begin(), own_neck.end());
  const auto [amp_lo, amp_hi] = std::minmax_element(amplification.begin(), amplification.end());
  got += fmt::format(
      "Finding (a correction at 2bbd857): the liquid's pressure was the mean of p over phi > 0.9, which takes in "
      "the layer's tail, where at rest the potential form's force mu_c grad phi makes p = p_bulk - mu_c (1 - phi). It "
      "read about 1 % low: for 30/30 at eps = 0.0333 R on 36 / 54 / 81 columns at t = 0.15 the mean of p over phi > "
      "0.9 was 0.9873 / 0.9939 / 0.9855, over phi > 0.99 0.9976 / 1.0032 / 0.9956, and the mean of p + mu_c (1 - "
      "phi) over phi > 0.9 is 0.9992 / 1.0044 / 0.9964 (probed). The liquid's pressure is now that last mean, p "
      "extrapolated to phi = 1 (a bias of O(eps / size) taken out of every pressure in rungs 1, 1b and 4). With the "
      "former mean the 30 deg cap on the sphere (dyn-wetting-caps) was -3.7 % on the finest grid, outside its 3 % "
      "check, the 30/30 "
      "ordered limit 0.8023, outside its range, and the caps' 0.0333 R series not monotone; the 30/30 bridge's 0.05 R "
      "series was monotone (ratio 1.23) and was not after it, before the wetting condition's correction (96c6979). "
      "The numbers marked probed in dyn-wetting-caps' finding were taken with the former mean. "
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
const SceneInfo kInfo{"dyn-static-bridge", "Dynamic solver, rung 4: a static bridge against Young-Laplace",
                      "4.5 (solver verification)", "4"};
WP_REGISTER_SCENE(kInfo, run);
}  // namespace

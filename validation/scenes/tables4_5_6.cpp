// Tables 4-5 and 4-6: the thesis's FLUENT grid studies of stretching bridges with unequal contact
// angles (cases 5 and 6 of Table 4-4: V = 0.1, theta 30/40 and 30/50 deg, Ca = 1e-3 and 1e-2), against
// the dynamic solver on two grids (three presets with --full). The Weber number is not stated: two
// readings are run, Table 4-1's water at R = 1 mm with Ca set by the speed (We = Ca^2 / Oh^2), and
// inertia negligible (We = 0.01, implicit viscous term).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "framework/scene.hpp"
#include "rupture/dynamic/dynamic_bridge.hpp"
#include "rupture/young_laplace_bridge.hpp"
#include "scenes/dynamic_ladder.hpp"
#include "scenes/rupture_common.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::rupture_scenes;
using namespace wp::rupture;
using namespace wp::rupture::dynamic;

struct GridRuns {
  std::vector<double> cells, s, tf, secs;
};

// The thesis's three grids for one case and Ca, from the data file.
GridRuns thesis_series(const Table& t, double theta_j, double ca) {
  GridRuns out;
  for (std::size_t k = 0; k < t.rows(); ++k) {
    if (t.column("theta_j (deg)").values[k] != theta_j || t.column("Ca (-)").values[k] != ca) continue;
    out.cells.push_back(t.column("cells (-)").values[k]);
    out.s.push_back(t.column("S* (-)").values[k]);
    out.tf.push_back(t.column("TF_j (-)").values[k]);
  }
  if (out.s.size() != 3)
    throw wp::core::DataFileError("thesis_tables_4_5_4_6.csv", 0,
                                  fmt::format("expected 3 grids for theta_j {} deg, Ca {}, found {}", theta_j, ca, out.s.size()));
  return out;
}

// The spread of a grid series (|finest - coarsest|): each discretization's own uncertainty.
double spread(const std::vector<double>& v) { return std::abs(v.back() - v.front()); }

// Values by [case][Ca] of one reading of the Weber number.
struct Reading {
  std::string label;
  double s[2][2], tf[2][2];
};

// The thesis's statements on these cases (4.8.3.1, 4.8.3.2), on one reading's values.
void trend_checks(SceneContext& ctx, const Reading& ours, const Reading& thesis) {
  const std::string w = ", " + ours.label;
  ctx.check_true("at Ca = 1e-3 the larger angle difference ruptures first (case 6 S* < case 5 S*)" + w, "S*(30/50) < S*(30/40)",
                 fmt::format("{:.3f} < {:.3f}", ours.s[1][0], ours.s[0][0]), ours.s[1][0] < ours.s[0][0],
                 fmt::format("thesis 4.8.3.1 and Tables 4-5, 4-6: {:.3f} < {:.3f}", thesis.s[1][0], thesis.s[0][0]));
  const double diff_lo = ours.s[0][0] - ours.s[1][0], diff_hi = ours.s[0][1] - ours.s[1][1];
  ctx.check_true("the angle effect on S* fades as Ca rises (|S*_5 - S*_6| smaller at Ca = 1e-2)" + w, "smaller at Ca = 1e-2",
                 fmt::format("{:.3f} at 1e-3, {:.3f} at 1e-2", diff_lo, diff_hi), std::abs(diff_hi) < std::abs(diff_lo),
                 fmt::format("thesis 4.8.3.1 (Fig. 4-23); its tables: {:.3f} at 1e-3, {:.3f} at 1e-2",
                             thesis.s[0][0] - thesis.s[1][0], thesis.s[0][1] - thesis.s[1][1]));
  for (int c = 0; c < 2; ++c) {
    const std::string name = fmt::format("case {}", c + 5) + w;
    ctx.check_true("S* rises with Ca, " + name, "S*(1e-2) > S*(1e-3)", fmt::format("{:.3f} > {:.3f}", ours.s[c][1], ours.s[c][0]),
                   ours.s[c][1] > ours.s[c][0], "thesis 4.8.3.1: the rupture distance increases with the capillary number");
    ctx.check_true("TF_j rises toward 0.5 with Ca, " + name, "TF_j(1e-3) < TF_j(1e-2) < 0.5",
                   fmt::format("{:.3f} < {:.3f}", ours.tf[c][0], ours.tf[c][1]), ours.tf[c][0] < ours.tf[c][1] && ours.tf[c][1] < 0.5,
                   fmt::format("thesis 4.8.3.2 (Fig. 4-26); its tables: {:.3f} -> {:.3f}", thesis.tf[c][0], thesis.tf[c][1]));
  }
}

void tables_4_5_6(SceneContext& ctx) {
  const Table data = read_csv(ctx.data_dir() / "thesis_tables_4_5_4_6.csv");
  // Fast default: 32 x 21 and the coarse preset (48 x 32, ratio 1.5); --full: the coarse, medium and
  // fine presets. Our finest grid is compared with the thesis's intermediate one. The low-We reading
  // runs on one grid (32 x 21; --full: 48 x 32).
  std::vector<int> grids{32, grid_preset(GridLevel::coarse).nr};
  if (ctx.full()) grids = {grid_preset(GridLevel::coarse).nr, grid_preset(GridLevel::medium).nr, grid_preset(GridLevel::fine).nr};
  const int low_nr = ctx.full() ? grid_preset(GridLevel::coarse).nr : 32;
  const std::vector<double> cas{1e-3, 1e-2};
  Figure fs{"tables4-5-6-s.png", "Rupture distance against cells: NS (this solver) and FLUENT (Tables 4-5, 4-6)", "cells",
            "S* / R", true, false, {}};
  Figure ft{"tables4-5-6-tf.png", "Transfer fraction of the larger-angle sphere against cells", "cells", "TF_j", true, false, {}};
  Reading water{"water (We = Ca^2 / Oh^2)", {}, {}}, low{fmt::format("We = {}", ladder::kInertiaFreeWe), {}, {}}, thesis{"FLUENT", {}, {}};
  // ASME V&V 20 style: the comparison error against the two discretizations' uncertainties
  const std::string why = "the two discretizations' own uncertainty: the thesis's coarse-to-fine spread plus ours across "
                          "the grids run (ASME V&V 20: a difference within the numerical uncertainty is not resolved)";
  const std::string why_low = "as for the water reading, with our spread taken from the water reading's grids (one grid "
                              "is run at this We)";
  std::string got;
  int lw_cells = 0;
  for (int c = 0; c < 2; ++c) {
    const double tj = c == 0 ? 40.0 : 50.0;
    const double s_qs = YoungLaplaceBridge(angles(0.1, 30, tj)).rupture().rupture_distance;
    for (int m = 0; m < 2; ++m) {
      const double ca = cas[static_cast<std::size_t>(m)];
      const GridRuns th = thesis_series(data, tj, ca);
      GridRuns ns;
      for (int nr : grids) {
        const ladder::Run run = ladder::stretch(30, tj, ca, s_qs, ladder::bridge_grid(nr));
        ns.cells.push_back(run.r.cells), ns.s.push_back(run.r.rupture_distance);
        ns.tf.push_back(1.0 - run.r.transfer_fraction), ns.secs.push_back(run.seconds);
      }
      const ladder::Run lw = ladder::stretch_inertia_free(0.1, 30, tj, ca, low_nr, s_qs);
      const double lw_s = lw.r.rupture_distance, lw_tf = 1.0 - lw.r.transfer_fraction;
      lw_cells = lw.r.cells;
      const std::string name = fmt::format("case {} (30/{:.0f}), Ca = {}", c + 5, tj, ca);
      const std::string tag = fmt::format("tables4-5-6-case{}-ca{}", c + 5, m == 0 ? "1e-3" : "1e-2");
      ctx.write_csv(tag + ".csv", {{"cells (-)", ns.cells}, {"S* (-)", ns.s}, {"TF_j (-)", ns.tf}, {"wall seconds (s)", ns.secs}});
      ctx.write_csv(tag + "-low-we.csv", {{"cells (-)", {static_cast<double>(lw.r.cells)}}, {"S* (-)", {lw_s}},
                                          {"TF_j (-)", {lw_tf}}, {"wall seconds (s)", {lw.seconds}}});
      ctx.write_csv(tag + "-thesis.csv", {{"cells (-)", th.cells}, {"S* (-)", th.s}, {"TF_j (-)", th.tf}});
      const std::string style = m == 0 ? "points" : "line";
      for (auto* fig : {&fs, &ft}) {
        const std::string y = fig == &fs ? "S* (-)" : "TF_j (-)";
        fig->series.push_back({"NS water " + name, tag + ".csv", "cells (-)", y, style});
        fig->series.push_back({"NS We 0.01 " + name, tag + "-low-we.csv", "cells (-)", y, "points"});
        fig->series.push_back({"FLUENT " + name, tag + "-thesis.csv", "cells (-)", y, "dashed"});
      }
      water.s[c][m] = ns.s.back(), water.tf[c][m] = ns.tf.back(), low.s[c][m] = lw_s, low.tf[c][m] = lw_tf;
      thesis.s[c][m] = th.s[1], thesis.tf[c][m] = th.tf[1];
      ctx.check_close("S* on our finest grid against the thesis's intermediate grid, water, " + name, th.s[1], ns.s.back(),
                      wp::core::Tolerance{spread(th.s) + spread(ns.s), 0.0}, why);
      ctx.check_close("TF_j on our finest grid against the thesis's intermediate grid, water, " + name, th.tf[1], ns.tf.back(),
                      wp::core::Tolerance{spread(th.tf) + spread(ns.tf), 0.0}, why);
      ctx.check_close("S* against the thesis's intermediate grid, We = 0.01, " + name, th.s[1], lw_s,
                      wp::core::Tolerance{spread(th.s) + spread(ns.s), 0.0}, why_low);
      ctx.check_close("TF_j against the thesis's intermediate grid, We = 0.01, " + name, th.tf[1], lw_tf,
                      wp::core::Tolerance{spread(th.tf) + spread(ns.tf), 0.0}, why_low);
      got += fmt::format("{}: water S* {} and TF_j {} on {} cells ({} s); We = 0.01 S* {:.3f} and TF_j {:.3f} on {} cells "
                         "({:.1f} s); FLUENT {} and {} on {} cells. ",
                         name, f3_list(ns.s), f3_list(ns.tf),
                         fmt::format("{:.0f}", fmt::join(ns.cells, " / ")), fmt::format("{:.1f}", fmt::join(ns.secs, " / ")),
                         lw_s, lw_tf, lw.r.cells, lw.seconds, f3_list(th.s),
                         f3_list(th.tf), fmt::format("{:.0f}", fmt::join(th.cells, " / ")));
    }
  }
  ctx.figure(fs);
  ctx.figure(ft);
  trend_checks(ctx, water, thesis);
  trend_checks(ctx, low, thesis);
  ctx.thesis_states("Table 4-5 (case 5, 30/40, intermediate grid): S* 0.596 and TF_j 0.160 at Ca = 1e-3; 0.713 and 0.396 at "
                    "Ca = 1e-2. Table 4-6 (case 6, 30/50): 0.560 and 0.049; 0.703 and 0.202. Fine and intermediate grids "
                    "differ by less than 1 %. The rupture distance grows with Ca, the larger angle difference ruptures "
                    "first at low Ca, and the angle effect fades at high Ca (4.8.3.1). The Weber number is not stated; "
                    "Table 4-1's conditions (1 mm/s, R = 1 mm, water's density and surface tension) \"remain unchanged "
                    "unless otherwise specified\", which read literally sets Ca by the viscosity at We = 1.4e-5.");
  ctx.we_got(
      got +
      "Two readings of the Weber number, both from the Young-Laplace equilibrium at 0.8 of the quasi-static S*: "
      "Table 4-1's water at R = 1 mm, Ca set by the speed (We = Ca^2 / Oh^2: 0.072 at Ca = 1e-3, 7.2 at 1e-2), "
      "and We = 0.01 (the thesis's bound for negligible inertia, 4.7: We < 1e-2) with the implicit viscous term. " +
      fmt::format("The interface width is the default eps = {} dr, whose S* grows under refinement "
                  "(dyn-grid-study), so our grid spread is large at Ca = 1e-2. ",
                  GridParams{}.cahn));
  // [case][Ca]: case 5 (30/40), 6 (30/50); Ca 1e-3, 1e-2
  auto pair_s = [](const Reading& r, int m) { return fmt::format("{:.3f} / {:.3f}", r.s[0][m], r.s[1][m]); };
  auto pair_tf = [](const Reading& r, int m) { return fmt::format("{:.3f} / {:.3f}", r.tf[0][m], r.tf[1][m]); };
  auto pair_pct = [&](const Reading& r, int m) {
    return fmt::format("{} / {}", pct(r.s[0][m], thesis.s[0][m]), pct(r.s[1][m], thesis.s[1][m]));
  };
  bool between = true;  // the tables' S* between the two readings at Ca = 1e-2
  for (int c = 0; c < 2; ++c)
    between = between && std::min(low.s[c][1], water.s[c][1]) < thesis.s[c][1] && thesis.s[c][1] < std::max(low.s[c][1], water.s[c][1]);
  ctx.we_got(fmt::format(
      "Finding (30/40 / 30/50; the checks above say which values agree within the numerical uncertainty). At Ca = 1e-3 "
      "with inertia negligible (We = 0.01, {} cells): S* {} against FLUENT's {}, TF_j {} against {}. Along the water line "
      "at Ca = 1e-3 (We = 0.072): S* {} from the tables, TF_j {}. At Ca = 1e-2 the water line (We = 7.2) gives S* {} "
      "from the tables (TF_j {}), and We = 0.01 gives {} (TF_j {}), against TF_j {}. {}",
      lw_cells, pair_s(low, 0), pair_s(thesis, 0), pair_tf(low, 0), pair_tf(thesis, 0), pair_pct(water, 0), pair_tf(water, 0),
      pair_pct(water, 1), pair_tf(water, 1), pair_pct(low, 1), pair_tf(low, 1), pair_tf(thesis, 1),
      between ? "The tables' S* lies between the two readings at Ca = 1e-2: the thesis's runs had some inertia, or contact "
                "lines that moved less freely than ours (FLUENT moves them by the VOF scheme's numerical slip at the cell "
                "size, ours by Cahn-Hilliard diffusion over l_d = 0.1 R)."
              : "The tables' S* is not between the two readings at Ca = 1e-2."));
  ctx.we_got("An intermediate We = 0.072 on 48 x 32 at Ca = 1e-2 gave S* 0.676 / 0.648 and TF_j 0.310 / 0.138 (probed "
             "outside the report before 3293d29, without the volume constraint: `wetparticles bridge-dynamic --volume 0.1 "
             "--contact-angles-deg 30,40 --ca 0.01 --we 0.072 --grid 48 --volume-constraint none`). The literal reading "
             "(We = 1.4e-5) is out of reach: the capillary-wave step limit costs 27 x the steps of We = 0.01, and the "
             "larger visco-capillary step of Galusinski & Vigneaux grew spurious velocities (about 150 v, probed).");
}

const SceneInfo kInfo{"tables4-5-6", "Grid studies of stretching bridges with unequal angles (cases 5, 6)", "Tables 4-5, 4-6, 4.8.2"};
WP_REGISTER_SCENE(kInfo, tables_4_5_6);
}  // namespace

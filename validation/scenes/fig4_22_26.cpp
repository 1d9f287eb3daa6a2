// Figs. 4-22, 4-23, 4-25 and 4-26: rupture distance and liquid transfer fraction against Ca for the
// unequal-angle cases 3-6 of Table 4-4 (V = 0.05: theta 30/10, 30/20; V = 0.1: 30/40, 30/50), with
// inertia negligible (We = 0.01, see dynamic_ladder.hpp). The figures are not digitized: the checks are
// the thesis's statements about them (4.8.3), and the points of Tables 4-5 and 4-6 (cases 5 and 6 on
// the intermediate grid, the grid of the whole section; read from data/tables4-5-6/) are drawn with the curves.
#include <cmath>
#include <string>
#include <vector>

#include "framework/scene.hpp"
#include "rupture/young_laplace_bridge.hpp"
#include "scenes/dynamic_ladder.hpp"
#include "scenes/rupture_common.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::rupture_scenes;
using namespace wp::rupture;

struct Case {
  int id;
  double volume, theta_j;  // theta_i = 30 deg
};
const Case kCases[] = {{3, 0.05, 10}, {4, 0.05, 20}, {5, 0.1, 40}, {6, 0.1, 50}};

struct Curve {
  std::vector<double> s, tf;  // S*, TF of sphere j (the right-hand one), at each Ca
};

bool monotone_toward_half(const std::vector<double>& tf) {
  for (std::size_t k = 1; k < tf.size(); ++k)
    if (!(std::abs(tf[k] - 0.5) < std::abs(tf[k - 1] - 0.5))) return false;
  return true;
}

void fig_4_22_26(SceneContext& ctx) {
  const std::vector<double> cas = ctx.full() ? std::vector<double>{1e-3, 3e-3, 1e-2, 3e-2, 0.1} : std::vector<double>{1e-3, 1e-2, 0.1};
  const int nr = ctx.full() ? 48 : 32;
  std::vector<Column> cols{{"Ca (-)", cas}};
  Figure fs{"fig4-22-26-s.png", "Rupture distance against Ca, cases 3-6 (We = 0.01)", "Ca", "S* / R", true, false, {}};
  Figure ft{"fig4-22-26-tf.png", "Transfer fraction of the right-hand sphere against Ca, cases 3-6", "Ca", "TF_j", true, false, {}};
  std::vector<Curve> curves;
  std::string got;
  for (const Case& c : kCases) {
    const double s_qs = YoungLaplaceBridge(angles(c.volume, 30, c.theta_j)).rupture().rupture_distance;
    Curve cv;
    std::vector<double> secs;
    for (double ca : cas) {
      const ladder::Run run = ladder::stretch_inertia_free(c.volume, 30, c.theta_j, ca, nr, s_qs);
      cv.s.push_back(run.r.rupture_distance), cv.tf.push_back(1.0 - run.r.transfer_fraction), secs.push_back(run.seconds);
    }
    const std::string name = fmt::format("case {} (V {}, 30/{:.0f})", c.id, c.volume, c.theta_j);
    const std::string col = fmt::format("case {} (V {} 30/{:.0f})", c.id, c.volume, c.theta_j);  // CSV names: no commas
    cols.push_back({"S* " + col + " (-)", cv.s});
    cols.push_back({"TF_j " + col + " (-)", cv.tf});
    fs.series.push_back({"NS " + name, "fig4-22-26.csv", "Ca (-)", "S* " + col + " (-)", "line"});
    ft.series.push_back({"NS " + name, "fig4-22-26.csv", "Ca (-)", "TF_j " + col + " (-)", "line"});
    got += fmt::format("{}: S* {} and TF_j {} at Ca = {} ({} s). ", name, f3_list(cv.s),
                       f3_list(cv.tf), fmt::format("{}", fmt::join(cas, " / ")),
                       fmt::format("{:.0f}", fmt::join(secs, " / ")));
    ctx.check_true("S* rises with Ca, " + name, "increasing", f3_list(cv.s), increasing(cv.s),
                   "thesis 4.8.3.1 (Figs. 4-22, 4-23): the rupture distance increases with the capillary number");
    const bool smaller_angle_gets_more = c.theta_j < 30.0;
    bool side_ok = true;
    for (double t : cv.tf) side_ok = side_ok && (smaller_angle_gets_more ? t > 0.5 : t < 0.5);
    ctx.check_true("more liquid goes to the smaller contact angle at every Ca, " + name, smaller_angle_gets_more ? "TF_j > 0.5" : "TF_j < 0.5",
                   f3_list(cv.tf), side_ok,
                   "thesis 4.8.3.2: \"more liquid is always transferred to the particle with the smaller contact angle\"");
    ctx.check_true("TF_j moves toward 0.5 as Ca rises, " + name, "|TF_j - 0.5| decreasing", f3_list(cv.tf),
                   monotone_toward_half(cv.tf),
                   "thesis 4.8.3.2 (Figs. 4-25, 4-26): the distribution depends less on the angles as Ca rises, tending to 0.5");
    curves.push_back(cv);
  }
  // The pairs of equal volume: (3, 4) and (5, 6); the first of each pair has the larger angle difference
  // for V = 0.05 (30/10 against 30/20), the second for V = 0.1 (30/50 against 30/40).
  for (int pair = 0; pair < 2; ++pair) {
    const Curve& a = curves[static_cast<std::size_t>(2 * pair)];
    const Curve& b = curves[static_cast<std::size_t>(2 * pair + 1)];
    const Curve& larger_diff = pair == 0 ? a : b;
    const Curve& smaller_diff = pair == 0 ? b : a;
    const std::string name = pair == 0 ? "cases 3, 4 (V 0.05)" : "cases 5, 6 (V 0.1)";
    ctx.check_true("at the lowest Ca the larger angle difference ruptures first, " + name, "S*(larger difference) smaller",
                   fmt::format("{:.3f} < {:.3f}", larger_diff.s.front(), smaller_diff.s.front()),
                   larger_diff.s.front() < smaller_diff.s.front(), "thesis 4.8.3.1, item 2 (Figs. 4-22, 4-23)");
    const double ds_lo = std::abs(a.s.front() - b.s.front()), ds_hi = std::abs(a.s.back() - b.s.back());
    ctx.check_true("the angle effect on S* fades as Ca rises, " + name, "smaller at the highest Ca",
                   fmt::format("{:.3f} at Ca {}, {:.3f} at Ca {}", ds_lo, cas.front(), ds_hi, cas.back()), ds_hi < ds_lo,
                   "thesis 4.8.3.1, item 3: \"the impact of the contact angle difference on the rupture distance gradually vanishes\"");
    const double dt_lo = std::abs(a.tf.front() - b.tf.front()), dt_hi = std::abs(a.tf.back() - b.tf.back());
    ctx.check_true("the angle effect on TF fades as Ca rises, " + name, "smaller at the highest Ca",
                   fmt::format("{:.3f} at Ca {}, {:.3f} at Ca {}", dt_lo, cas.front(), dt_hi, cas.back()), dt_hi < dt_lo,
                   "thesis 4.8.3.2: the liquid distribution becomes almost independent of the angles at large Ca");
  }
  ctx.write_csv("fig4-22-26.csv", cols);
  // The tables' points (cases 5 and 6) on the curves.
  const Table t = read_csv(ctx.data_root() / "tables4-5-6" / "thesis_tables_4_5_4_6.csv");
  for (double tj : {40.0, 50.0}) {
    std::vector<double> ca, s, tf;
    for (std::size_t k = 0; k < t.rows(); ++k)
      if (t.column("theta_j (deg)").values[k] == tj && t.column("cells (-)").values[k] == 10800) {
        ca.push_back(t.column("Ca (-)").values[k]);
        s.push_back(t.column("S* (-)").values[k]);
        tf.push_back(t.column("TF_j (-)").values[k]);
      }
    const std::string file = fmt::format("fig4-22-26-fluent-30-{:.0f}.csv", tj);
    ctx.write_csv(file, {{"Ca (-)", ca}, {"S* (-)", s}, {"TF_j (-)", tf}});
    fs.series.push_back({fmt::format("FLUENT 30/{:.0f} (Tables 4-5, 4-6)", tj), file, "Ca (-)", "S* (-)", "points"});
    ft.series.push_back({fmt::format("FLUENT 30/{:.0f} (Tables 4-5, 4-6)", tj), file, "Ca (-)", "TF_j (-)", "points"});
  }
  ctx.figure(fs);
  ctx.figure(ft);
  ctx.no_data("S* and TF against Ca for cases 3-6 (Figs. 4-22, 4-23, 4-25, 4-26)", nullptr,
              "the figures are missing from the thesis text and not digitized; Tables 4-5 and 4-6 give their points for "
              "cases 5 and 6 at Ca = 1e-3 and 1e-2 (compared in tables4-5-6)");
  ctx.thesis_states("S* grows with Ca; at low Ca the larger angle difference gives the lower S*; the angle effect on S* "
                    "gradually vanishes as Ca increases (4.8.3.1). More liquid always goes to the smaller angle; the split "
                    "depends strongly on the angles at low Ca and tends to 0.5 at high Ca: a quasi-static zone up to Ca = "
                    "1e-3, a transition zone (S-shaped) up to about 0.1, and a dynamic zone beyond (4.8.3.2).");
  ctx.we_got(got + fmt::format("On {} x {} cells, from the Young-Laplace equilibrium at 0.8 of the quasi-static S*, We = {} "
                               "(inertia negligible) with the implicit viscous term.",
                               nr, 2 * nr / 3, ladder::kInertiaFreeWe));
  ctx.we_got(fmt::format("Finding: at the highest Ca run ({}) the split still depends on the angles: TF_j {:.2f} / {:.2f} "
                         "(V = 0.05, cases 3 / 4) and {:.2f} / {:.2f} (V = 0.1, cases 5 / 6), where the thesis's curves reach "
                         "their dynamic zone near 0.5. For V = 0.1 the difference in TF between 30/40 and 30/50 goes from "
                         "{:.3f} to {:.3f} over the Ca run, and the difference in S* from {:.3f} to {:.3f}. The tables' "
                         "points (cases 5, 6) are compared in tables4-5-6.",
                         cas.back(), curves[0].tf.back(), curves[1].tf.back(), curves[2].tf.back(), curves[3].tf.back(),
                         std::abs(curves[2].tf.front() - curves[3].tf.front()), std::abs(curves[2].tf.back() - curves[3].tf.back()),
                         std::abs(curves[2].s.front() - curves[3].s.front()), std::abs(curves[2].s.back() - curves[3].s.back())));
}

const SceneInfo kInfo{"fig4-22-26", "S* and transfer fraction against Ca, unequal angles (cases 3-6)",
                      "Figs. 4-22, 4-23, 4-25, 4-26, 4.8.3"};
WP_REGISTER_SCENE(kInfo, fig_4_22_26);
}  // namespace

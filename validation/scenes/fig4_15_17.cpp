// Figs. 4-15, 4-16 and 4-17: the rupture distance against the Weber number (Ca = 1e-3), the capillary
// number (We = 1e-4) and the Bond number (Ca = 1e-3, We = 1e-4), for the thesis's three cases
// (V, theta) = (0.1, 30), (0.2, 20), (0.3, 10 deg), equal angles (4.6.2). The figures are not
// digitized: the checks are the thesis's statements about them. We = 1e-4 is read as We = 0.01
// (kInertiaFreeWe: the thesis puts S* within 5 % of its We -> 0 asymptote up to We = 1e-2, 4.6.2);
// a run at We = 1e-4 would take 10 x the steps (the capillary-wave limit, dt ~ We^(1/2)).
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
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

struct Case {
  int id;
  double volume, theta;
  double asymptote_we_bo, asymptote_ca;  // the thesis's asymptotes: Figs. 4-15 and 4-17, Fig. 4-16 (4.6.2)
  double simplified;                     // the thesis's simplified model (4.6.2)
};
const Case kCases[] = {{1, 0.1, 30, 0.64, 0.62, 0.65}, {2, 0.2, 20, 0.83, 0.80, 0.76}, {3, 0.3, 10, 0.90, 0.87, 0.78}};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// S* at (Ca, We, Bo), from the Young-Laplace equilibrium (same Bo) at 0.8 of its quasi-static S*;
// NaN, with the solver's message in `failures`, if the run blows up.
double rupture_at(const Case& c, double ca, double we, double bo, int nr, std::string& failures) {
  const double s_qs = YoungLaplaceBridge(angles(c.volume, c.theta, c.theta, bo)).rupture().rupture_distance;
  try {
    return ladder::stretch_at(c.volume, c.theta, c.theta, ca, we, bo, nr, s_qs).r.rupture_distance;
  } catch (const wp::core::SolverError& e) {  // part of the finding: the run and its failure are reported
    failures += fmt::format("case {} at Ca = {}, We = {}, Bo = {}: {}. ", c.id, ca, we, bo, e.what());
    return kNaN;
  }
}

std::size_t index_of(const std::vector<double>& v, double x) {
  return static_cast<std::size_t>(std::find(v.begin(), v.end(), x) - v.begin());
}

struct Sweep {
  std::string axis, file, figure, number, title;  // e.g. "We", "fig4-15", "Fig. 4-15", "Weber"
  std::vector<double> x;
  bool rising;  // the thesis's trend
};

void fig_4_15_17(SceneContext& ctx) {
  const double ca0 = 1e-3, we0 = ladder::kInertiaFreeWe;
  const int nr = ctx.full() ? 48 : 32;
  // Fast mode: the sweeps for case 1, the base point (Ca = 1e-3, We = 0.01, Bo = 0) for cases 2, 3.
  const std::vector<Sweep> sweeps{
      {"We", "fig4-15", "Fig. 4-15", "Weber", "Rupture distance against We (Ca = 1e-3)",
       ctx.full() ? std::vector<double>{1e-2, 3e-2, 0.1, 0.3, 1} : std::vector<double>{1e-2, 0.1, 1}, true},
      {"Ca", "fig4-16", "Fig. 4-16", "capillary", "Rupture distance against Ca (We = 0.01 for the thesis's 1e-4)",
       ctx.full() ? std::vector<double>{1e-4, 3e-4, 1e-3, 3e-3, 1e-2} : std::vector<double>{1e-4, 1e-3, 1e-2}, true},
      {"Bo", "fig4-17", "Fig. 4-17", "Bond", "Rupture distance against Bo (Ca = 1e-3, We = 0.01 for the thesis's 1e-4)",
       ctx.full() ? std::vector<double>{0.0, 0.1, 0.3, 1, 3} : std::vector<double>{0.0, 0.1, 1}, false}};
  std::string got, failures;
  std::vector<std::optional<double>> base(3);  // S* at (Ca 1e-3, We 0.01, Bo 0) by case, once run (NaN: failed)
  for (const Sweep& sw : sweeps) {
    std::vector<Column> cols{{sw.axis + " (-)", sw.x}};
    Figure fig{sw.file + ".png", sw.title, sw.axis, "S* / R", sw.axis != "Bo", false, {}};
    for (const Case& c : kCases) {
      if (c.id > 1 && !ctx.full()) continue;
      std::vector<double> s;
      for (double x : sw.x) {
        const double ca = sw.axis == "Ca" ? x : ca0, we = sw.axis == "We" ? x : we0, bo = sw.axis == "Bo" ? x : 0.0;
        const bool is_base = ca == ca0 && we == we0 && bo == 0.0;
        const auto k = static_cast<std::size_t>(c.id - 1);
        if (is_base && base[k]) {
          s.push_back(*base[k]);
          continue;
        }
        s.push_back(rupture_at(c, ca, we, bo, nr, failures));
        if (is_base) base[k] = s.back();
      }
      const std::string name = fmt::format("case {} (V {}, theta {:.0f})", c.id, c.volume, c.theta);
      const std::string col = fmt::format("S* case {} (-)", c.id);
      cols.push_back({col, s});
      fig.series.push_back({"NS " + name, sw.file + ".csv", sw.axis + " (-)", col, "line"});
      got += fmt::format("{}, {}: S* {} at {} = {}. ", sw.file, name, f3_list(s), sw.axis,
                         fmt::format("{}", fmt::join(sw.x, " / ")));
      ctx.check_true(fmt::format("S* {} with {}, {}", sw.rising ? "rises" : "falls", sw.axis, name),
                     sw.rising ? "increasing" : "decreasing", f3_list(s), sw.rising ? increasing(s) : decreasing(s),
                     fmt::format("thesis 4.6.2 ({}): the rupture distance {} as the {} number increases", sw.figure,
                                 sw.rising ? "increases" : "decreases", sw.number));
      if (sw.axis == "Ca") {
        ctx.check_close("S* at Ca = 1e-4 against the thesis's asymptote (Fig. 4-16), " + name, c.asymptote_ca,
                        s.front(), wp::core::Tolerance{0.0, 0.05},
                        "5 %: the thesis's own band around its asymptote, which also bounds our We = 0.01 reading "
                        "of its We = 1e-4");
        ctx.check_close("S* at Ca = 1e-3 within 5 % of S* at Ca = 1e-4, " + name, s.front(), s[index_of(sw.x, 1e-3)],
                        wp::core::Tolerance{0.0, 0.05},
                        "thesis 4.6.2 (Fig. 4-16): within 5 % of the asymptote up to Ca = 1e-3");
      }
      if (sw.axis == "Bo")
        ctx.check_close("S* at Bo = 1 within 5 % of S* at Bo = 0, " + name, s.front(), s[index_of(sw.x, 1.0)],
                        wp::core::Tolerance{0.0, 0.05},
                        "thesis 4.6.2 (Fig. 4-17): within 5 % of the asymptote up to Bo = 1");
    }
    ctx.write_csv(sw.file + ".csv", cols);
    ctx.figure(fig);
  }
  // The asymptote of Figs. 4-15 and 4-17 (We, Bo -> 0 at Ca = 1e-3), every case.
  std::vector<double> ids, ours, thesis, young_laplace;
  for (const Case& c : kCases) {
    const auto k = static_cast<std::size_t>(c.id - 1);
    if (!base[k]) base[k] = rupture_at(c, ca0, we0, 0.0, nr, failures);
    const double yl = YoungLaplaceBridge(angles(c.volume, c.theta, c.theta)).rupture().rupture_distance;
    ids.push_back(c.id), ours.push_back(*base[k]), thesis.push_back(c.asymptote_we_bo), young_laplace.push_back(yl);
    const std::string name = fmt::format("case {} (V {}, theta {:.0f})", c.id, c.volume, c.theta);
    ctx.check_close("S* at Ca = 1e-3, We = 0.01, Bo = 0 against the thesis's asymptote (Figs. 4-15, 4-17), " + name,
                    c.asymptote_we_bo, *base[k], wp::core::Tolerance{0.0, 0.05},
                    "thesis 4.6.2: within 5 % of the asymptote up to We = 1e-2 and Bo = 1");
    got += fmt::format(
        "{}: S* {:.3f} at Ca = 1e-3, We = 0.01, Bo = 0 (Young-Laplace {:.3f}; the thesis's asymptote {:.2f}, its "
        "simplified model {:.2f}). ",
        name, *base[k], yl, c.asymptote_we_bo, c.simplified);
  }
  ctx.write_csv("fig4-15-17-asymptotes.csv", {{"case (-)", ids},
                                              {"S* NS (-)", ours},
                                              {"S* thesis asymptote (-)", thesis},
                                              {"S* Young-Laplace (-)", young_laplace}});
  ctx.no_data("S* against We, Ca and Bo (Figs. 4-15, 4-16, 4-17)", nullptr,
              "the figures are missing from the thesis text and not digitized; the thesis states their asymptotes "
              "and 5 % bands");
  ctx.thesis_states(
      "Cases (V, theta) = (0.1, 30), (0.2, 20), (0.3, 10 deg); simplified model 0.65 / 0.76 / 0.78. S* rises with "
      "We (Ca = 1e-3) toward the asymptotes 0.64 / 0.83 / 0.90 for We <= 1e-4, within 5 % of them up to We = 1e-2; "
      "rises with Ca (We = 1e-4), asymptotes 0.62 / 0.80 / 0.87 for Ca <= 1e-4, within 5 % up to Ca = 1e-3; falls "
      "with Bo (Ca = 1e-3, We = 1e-4), asymptotes 0.64 / 0.83 / 0.9 for Bo <= 0.1, within 5 % up to Bo = 1 (4.6.2).");
  ctx.we_got(
      got +
      fmt::format("On {} x {} cells, from the Young-Laplace equilibrium at 0.8 of the quasi-static S*, the implicit "
                  "viscous term; the thesis's We = 1e-4 read as We = 0.01. {}",
                  nr, 2 * nr / 3, failures.empty() ? std::string() : "Runs that failed: " + failures));
  std::vector<double> contact;  // cases 2 and 3: the contact line's r at 0.8 S* and at S* (Young-Laplace)
  for (const Case& c : {kCases[1], kCases[2]}) {
    const YoungLaplaceBridge yl(angles(c.volume, c.theta, c.theta));
    const double s_qs = yl.rupture().rupture_distance;
    for (double s : {0.8 * s_qs, s_qs}) contact.push_back(std::sin(yl.equilibrium(s).filling_angle_i));
  }
  ctx.we_got(fmt::format(
      "Finding: the thesis's asymptotes for cases 2 and 3 ({:.2f} / {:.2f}) lie above both its simplified model and "
      "the exact quasi-static S* ({:.3f} / {:.3f}, Young-Laplace), by {} / {}: even a converged solver that reaches "
      "the quasi-static limit at low Ca, We and Bo would not meet them (quasi-static-asymptotes compares them "
      "further). Case 1's asymptote is {} from Young-Laplace. Here cases 2 and 3 give S* {:.3f} / {:.3f} on {} x {} "
      "cells, {} / {} from Young-Laplace. Their contact lines lie at r = {:.2f}-{:.2f} and {:.2f}-{:.2f} from 0.8 S* "
      "to S* (Young-Laplace), toward the outer boundary r_out = 0.8 where the sphere-fitted cells are most skewed "
      "and tallest. Finding (probed at b10fc2d, outside the report): there the wetting condition's limiter acts "
      "(phi_f taken nearer the wall row where C = cos(theta) h / (sqrt(2) eps) > 0.75, h the wall cell's height "
      "normal to the wall; dynamic_bridge.cpp). At case 3's contact line, located where the phi = 0 crossings of "
      "the two wall rows extrapolate to the wall, C rises from 0.73 at S = 0.65 to 0.90 at rupture on 32 x 21 cells "
      "(C is the same on every grid with eps tied to dr). With the limiter's threshold raised to 0.95, where it "
      "does not act in this run, S* is 0.8452 on 32 x 21 and 0.8402 on 48 x 32 cells, against 0.8380 / 0.8323 "
      "with it: the limiter lowers case 3's S* by about 0.9 %, a tenth of its distance from Young-Laplace. With eps = "
      "dr (the default before the lattice potential "
      "made it 1.5 dr, dyn-interface-pinning) case 2 ruptured below the quasi-static S* (0.661) and case 3 blew up "
      "near its contact line; probed then with the walls held still from the exact equilibrium at 0.8 S* (the code "
      "was not kept), the neck of V = 0.2, 20 deg settled 3 % thin on 32 x 21 cells and 1.2 % on 48 x 32 (V = 0.3, "
      "30 deg: 4.7 %), and a domain of r_out = 0.9 blew up as well.",
      kCases[1].asymptote_we_bo, kCases[2].asymptote_we_bo, young_laplace[1], young_laplace[2],
      pct(kCases[1].asymptote_we_bo, young_laplace[1]), pct(kCases[2].asymptote_we_bo, young_laplace[2]),
      pct(kCases[0].asymptote_we_bo, young_laplace[0]), ours[1], ours[2], nr, 2 * nr / 3,
      pct(ours[1], young_laplace[1]), pct(ours[2], young_laplace[2]), contact[0], contact[1], contact[2], contact[3]));
}

const SceneInfo kInfo{"fig4-15-17", "S* against We, Ca and Bo for the cases (0.1, 30), (0.2, 20), (0.3, 10 deg)",
                      "Figs. 4-15, 4-16, 4-17, 4.6.2"};
WP_REGISTER_SCENE(kInfo, fig_4_15_17);
}  // namespace

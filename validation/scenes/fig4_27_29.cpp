// Figs. 4-27 and 4-29: rupture distance and transfer fraction of the larger-angle sphere against Ca
// with gravity along the axis (Bo = 1, pointing to either sphere, and Bo = 0), for Table 4-7's series 2
// (V = 0.1, theta 30/40 and 30/50), with inertia negligible (We = 0.01, see dynamic_ladder.hpp). The
// figures are not digitized: the checks are the thesis's statements about them (4.9.2).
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

// Bo > 0 points gravity from sphere i (30 deg) to sphere j (the larger angle).
const double kBonds[] = {-1.0, 0.0, 1.0};
std::string bond_name(double bo) {
  return bo > 0 ? "g toward the larger angle (Bo = 1)" : bo < 0 ? "g toward the smaller angle (Bo = 1)" : "no gravity";
}

struct Curves {
  std::vector<double> s[3], tf[3];  // by kBonds, at each Ca
};

// a < b < c at every Ca.
bool ordered(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& c) {
  for (std::size_t k = 0; k < a.size(); ++k)
    if (!(a[k] < b[k] && b[k] < c[k])) return false;
  return true;
}

void fig_4_27_29(SceneContext& ctx) {
  const std::vector<double> cas = ctx.full() ? std::vector<double>{1e-3, 3e-3, 1e-2, 3e-2, 0.1} : std::vector<double>{1e-3, 1e-2};
  const int nr = ctx.full() ? 48 : 32;
  std::string got, fading;
  for (double tj : {40.0, 50.0}) {
    const std::string pair = fmt::format("30/{:.0f}", tj);
    Figure fs{fmt::format("fig4-27-29-s-30-{:.0f}.png", tj), "Rupture distance against Ca with gravity, " + pair, "Ca", "S* / R",
              true, false, {}};
    Figure ft{fmt::format("fig4-27-29-tf-30-{:.0f}.png", tj), "Transfer fraction of the " + fmt::format("{:.0f}", tj) +
              " deg sphere against Ca with gravity", "Ca", "TF_j", true, false, {}};
    std::vector<Column> cols{{"Ca (-)", cas}};
    Curves cv;
    for (int b = 0; b < 3; ++b) {
      const double bo = kBonds[b];
      const double s_qs = YoungLaplaceBridge(angles(0.1, 30, tj, bo)).rupture().rupture_distance;
      for (double ca : cas) {
        const ladder::Run run = ladder::stretch_inertia_free(0.1, 30, tj, ca, nr, s_qs, bo);
        cv.s[b].push_back(run.r.rupture_distance), cv.tf[b].push_back(1.0 - run.r.transfer_fraction);
      }
      const std::string col = bo > 0 ? "Bo +1" : bo < 0 ? "Bo -1" : "Bo 0";
      cols.push_back({"S* " + col + " (-)", cv.s[b]});
      cols.push_back({"TF_j " + col + " (-)", cv.tf[b]});
      const std::string csv = fmt::format("fig4-27-29-30-{:.0f}.csv", tj);
      const std::string style = bo == 0.0 ? "dashed" : "line";
      fs.series.push_back({bond_name(bo), csv, "Ca (-)", "S* " + col + " (-)", style});
      ft.series.push_back({bond_name(bo), csv, "Ca (-)", "TF_j " + col + " (-)", style});
      got += fmt::format("{}, {}: S* {} and TF_j {}. ", pair, bond_name(bo), f3_list(cv.s[b]), f3_list(cv.tf[b]));
    }
    ctx.write_csv(fmt::format("fig4-27-29-30-{:.0f}.csv", tj), cols);
    ctx.figure(fs);
    ctx.figure(ft);
    // kBonds order: [0] toward the smaller angle, [1] none, [2] toward the larger angle
    ctx.check_true("at Ca = 1e-3, gravity toward the smaller angle lowers S* and toward the larger angle raises it, " + pair,
                   "S*(toward i) < S*(none) < S*(toward j)",
                   fmt::format("{:.3f} < {:.3f} < {:.3f}", cv.s[0].front(), cv.s[1].front(), cv.s[2].front()),
                   cv.s[0].front() < cv.s[1].front() && cv.s[1].front() < cv.s[2].front(),
                   "thesis 4.9.2.1 (Fig. 4-27): the rupture distance decreases when gravity is directed to the particle "
                   "with the smaller contact angle and increases when it is directed to the one with the greater angle");
    const double g_lo = cv.s[2].front() - cv.s[0].front(), g_hi = cv.s[2].back() - cv.s[0].back();
    ctx.check_true("the effect of gravity on S* becomes less significant as Ca rises, " + pair, "smaller at the highest Ca",
                   fmt::format("{:.3f} at Ca {}, {:.3f} at Ca {}", g_lo, cas.front(), g_hi, cas.back()),
                   std::abs(g_hi) < std::abs(g_lo), "thesis 4.9.2.1 (Fig. 4-27)");
    fading += fmt::format("{}for {} it {} ({:.3f} to {:.3f})", fading.empty() ? "" : "; ", pair,
                          std::abs(g_hi) < std::abs(g_lo) ? "fades" : "does not fade", g_lo, g_hi);
    ctx.check_true("gravity shifts the TF_j curve up when toward the larger angle, down when toward the smaller, with no "
                   "gravity between, " + pair,
                   "TF_j(toward i) < TF_j(none) < TF_j(toward j) at every Ca",
                   fmt::format("toward i {}; none {}; toward j {}", f3_list(cv.tf[0]), f3_list(cv.tf[1]), f3_list(cv.tf[2])),
                   ordered(cv.tf[0], cv.tf[1], cv.tf[2]), "thesis 4.9.2.2 (Fig. 4-29)");
  }
  ctx.no_data("S* and TF against Ca with gravity (Figs. 4-27, 4-29)", nullptr,
              "the figures are missing from the thesis text and not digitized");
  ctx.thesis_states("With Bo = 1 along the axis, at small Ca gravity lowers S* when it points to the sphere with the "
                    "smaller contact angle and raises it when it points to the larger one; the effect fades as Ca rises "
                    "(4.9.2.1, Fig. 4-27). Gravity shifts the transfer-fraction curve toward the sphere it points to, "
                    "and the curve without gravity lies approximately between (4.9.2.2, Fig. 4-29).");
  ctx.we_got(got + fmt::format("At Ca = {} on {} x {} cells, from the Young-Laplace equilibrium (with the same Bo) at 0.8 "
                               "of its quasi-static S*, We = {} (inertia negligible) with the implicit viscous term.",
                               fmt::format("{}", fmt::join(cas, " / ")), nr, 2 * nr / 3, ladder::kInertiaFreeWe));
  ctx.we_got(fmt::format("Finding: the effect of gravity on S* (S* toward j less S* toward i) from Ca = {} to {}: {}. The "
                         "directions of the effects are checked above. The fast mode stops at Ca = 1e-2, --full runs up to 0.1.",
                         cas.front(), cas.back(), fading));
}

const SceneInfo kInfo{"fig4-27-29", "S* and transfer fraction against Ca with gravity, unequal angles (Bo = 1)",
                      "Figs. 4-27, 4-29, 4.9.2"};
WP_REGISTER_SCENE(kInfo, fig_4_27_29);
}  // namespace

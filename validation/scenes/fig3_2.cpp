// Fig. 3-2: bitumen film thickness against normalized reaction time for h0 = 10, 20, 30 um (3-5),
// with the coke yields and final roughness it implies (3.3.2).
#include "coker/thickness.hpp"
#include "coker_support.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::coker_scenes;
using wp::core::Tolerance;
namespace ck = wp::coker;

std::vector<double> times(double step) {
  std::vector<double> t;
  const auto n = static_cast<int>(std::lround(1.0 / step));
  for (int i = 0; i <= n; ++i) t.push_back(i * step);
  return t;
}

void fig3_2(SceneContext& ctx) {
  const ck::ThicknessCorrelation thesis(ck::thesis::thickness_3_5()), inside(ck::thesis::thickness_3_5_linear_inside());
  const auto t = times(ctx.full() ? 1e-4 : 1e-3);
  Figure fig{"thickness.png",
             "Fig. 3-2: bitumen film thickness (3-5)",
             "normalized reaction time t (-)",
             "h (um)",
             false,
             false,
             {}};
  constexpr std::array<double, 3> h0s{10.0, 20.0, 30.0}, yields{0.08, 0.10, 0.12};
  for (std::size_t i = 0; i < h0s.size(); ++i) {
    std::vector<double> h, h_in;
    bool decreasing = true;
    for (double ti : t) {
      h.push_back(thesis.thickness(h0s[i] * 1e-6, ti).thickness * 1e6);
      h_in.push_back(inside.thickness(h0s[i] * 1e-6, ti).thickness * 1e6);
      if (h.size() > 1) decreasing = decreasing && h.back() < h[h.size() - 2];
    }
    const std::string l = um_label(h0s[i]);
    ctx.write_csv("thickness_" + l + ".csv", {{"t (-)", t}, {"h (um)", h}, {"h with +0.04t inside (um)", h_in}});
    fig.series.push_back({"h0 = " + l, "thickness_" + l + ".csv", "t (-)", "h (um)"});
    fig.series.push_back({"h0 = " + l + ", +0.04 t inside the bracket", "thickness_" + l + ".csv", "t (-)",
                          "h with +0.04t inside (um)", "dashed"});
    ctx.check_true("thickness strictly decreasing, h0 = " + l, "h(t_i+1) < h(t_i)", decreasing ? "yes" : "no",
                   decreasing, "condition 1 of 3.3.2");
    const double y = thesis.coke_yield(h0s[i] * 1e-6);
    ctx.check_close("coke yield h(1)/h0, h0 = " + l, yields[i], y, Tolerance{0.01, 0},
                    "the thesis assumes 'about' integer percentages ('fair agreement' with the literature): one "
                    "percentage point; rounding alone (0.5 point) is missed by the 10 um film (7.3 %), see below");
    ctx.we_got(fmt::format("h0 = {}: h(1) = {:.3f} um, yield {:.2f} %; with +0.04 t inside the bracket {:.2f} %.", l,
                           y * h0s[i], 100 * y, 100 * inside.coke_yield(h0s[i] * 1e-6)));
  }
  ctx.figure(fig);
  const bool grows =
      thesis.coke_yield(10e-6) < thesis.coke_yield(20e-6) && thesis.coke_yield(20e-6) < thesis.coke_yield(30e-6);
  ctx.check_true("coke yield increases with the film", "y(10) < y(20) < y(30)", grows ? "yes" : "no", grows,
                 "condition 2 of 3.3.2 (Radmanesh et al.)");
  for (double h0 : films_um) {
    const double ha = ck::final_roughness(thesis, h0 * 1e-6, 6.5e-6) * 1e6;
    ctx.check_close("final roughness 6.5 + h(1)/2 (um), h0 = " + um_label(h0),
                    *ck::thesis::printed_roughness(h0 * 1e-6) * 1e6, ha, Tolerance{0.05, 0},
                    "printed to 0.1 um (3.3.2, Table 3-2)");
  }
  ctx.thesis_states(
      "The film thins with time; coke yields of 8, 10, 12 % for 10, 20, 30 um are assumed; roughness "
      "grows from 6.5 um by half the remaining bitumen, to 7.2, 7.5, 8.3 um for 15, 20, 30 um (3.3.2).");
  ctx.we_got(
      "Reading of 3-5: h = (h0^0.1534 - 0.4708 t^0.3)^(1/0.1534) (um). The extracted '+ 0.04 t' cannot be inside "
      "the bracket (yields 9.5/12.7/14.6 % instead of 8/10/12 %, dashed curves); outside it adds at most 0.04 um. "
      "The 10 um film gives 7.3 %, not 8 %: the thesis's correlation itself misses that stated target by 0.7 "
      "point, while the independent roughness numbers (which use h(1)) are matched to 0.05 um. dh/dt is "
      "infinite at t = 0 (t^0.3).");
  ctx.no_data("thickness curves against Fig. 3-2", "Fig. 3-2", "the figure is not digitized");
}

WP_REGISTER_SCENE({"fig3-2", "Bitumen film thickness vs normalized reaction time", "Fig. 3-2, section 3.3.2"}, fig3_2);

}  // namespace

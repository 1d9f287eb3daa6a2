// Fig. 4-28: quasi-static transfer fraction of the upper particle vs Bond number, equal angles.
#include <cmath>

#include "framework/scene.hpp"
#include "rupture/young_laplace_bridge.hpp"
#include "scenes/rupture_common.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::rupture_scenes;
using namespace wp::rupture;

void run(SceneContext& ctx) {
  const auto bo = lin_space(0, 2, ctx.full() ? 41 : 11);
  Figure fig{"fig4-28.png", "Quasi-static TF of the particle gravity points away from (Fig. 4-28)", "Bo = rho g R^2 / sigma", "TF_i", false, false, {}};
  std::vector<Column> cols{{"Bo (-)", bo}};
  std::string got;
  for (const auto& p0 : thesis::cases_4_6_2()) {
    std::vector<double> tf, s;
    for (double b : bo) {
      auto p = p0;
      p.bond = b;
      const auto r = YoungLaplaceBridge(p).rupture();
      tf.push_back(r.transfer_fraction), s.push_back(r.rupture_distance);
    }
    const std::string name = fmt::format("V {} theta {:.0f}", p0.volume, p0.contact_angle_i * 180 / wp::core::pi);
    cols.push_back({"TF_i " + name + " (-)", tf});
    cols.push_back({"S* " + name + " (-)", s});
    fig.series.push_back({name + " deg", "fig4-28.csv", "Bo (-)", "TF_i " + name + " (-)", "line"});
    std::vector<double> neg(tf.rbegin(), tf.rend());
    ctx.check_true("TF_i falls with Bo, " + name, "decreasing, 0.5 at Bo = 0", fmt::format("{:.3f} .. {:.3f}", tf.front(), tf.back()),
                   increasing(neg) && tf.front() == 0.5, "stated in 4.9.2.2");
    got += fmt::format("{}: TF_i {:.3f} at Bo = 1, {:.3f} at Bo = 2; S* {:.3f} -> {:.3f}. ", name, tf[tf.size() / 2], tf.back(), s.front(), s.back());
  }
  // Near Bo = 0: the departure from 0.5 against Bo (local exponent from Bo = 1e-3 and 1e-2).
  auto shift = [](double b) {
    auto p = thesis::table_4_1();
    p.bond = b;
    return 0.5 - YoungLaplaceBridge(p).rupture().transfer_fraction;
  };
  const double d3 = shift(1e-3), d2 = shift(1e-2);
  const double exponent = std::log(d2 / d3) / std::log(10.0);
  got += fmt::format("Near Bo = 0 (V = 0.1, theta = 30): 0.5 - TF_i = {:.4f} at Bo = 0.001 and {:.4f} at Bo = 0.01, a local "
                     "exponent {:.2f}: the quasi-static split departs from 0.5 like a fractional power of Bo, because the "
                     "symmetric bridge loses stability where a symmetry-breaking mode is (nearly) neutral too. The thesis's NS "
                     "runs, at finite Ca, find a uniform split at small Bo instead. ",
                     d3, d2, exponent);
  ctx.write_csv("fig4-28.csv", cols);
  ctx.figure(fig);
  ctx.thesis_states("At very low Ca and equal angles the liquid splits evenly at small Bo and the upper particle's share falls "
                    "as Bo grows (Fig. 4-28, NS).");
  ctx.we_got(got);
}
const SceneInfo kInfo{"fig4-28", "Quasi-static transfer fraction vs Bond number", "Fig. 4-28, 4.9.2.2"};
WP_REGISTER_SCENE(kInfo, run);
}  // namespace

// Fig. 2-8: dimensionless rupture energy (2-22) against the bridge volume, against Pitois et al.'s
// measurements when a digitization is supplied.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "collision/energy_model.hpp"
#include "framework/grid.hpp"
#include "framework/scene.hpp"

namespace wp::validation {
namespace {

void run(SceneContext& ctx) {
  const auto volumes = log_space(1e-4, 0.3, ctx.full() ? 300 : 60);
  Column v{"V/R^3 (-)", volumes}, w{"W_rup/(sigma R^2) (-)", {}};
  double worst_identity = 0.0;
  for (double V : volumes) {
    w.values.push_back(collision::rupture_energy_dimensionless(V, 0.0));
    auto p = collision::thesis::table_2_1();
    p.bridge_volume = V * std::pow(p.radius, 3);
    const collision::Collision c(p);  // 2-21 in SI through the model, against 2-22
    const double si = collision::rupture_energy(c) / (p.surface_tension * p.radius * p.radius);
    worst_identity = std::max(worst_identity, std::abs(si / w.values.back() - 1.0));
  }
  ctx.write_csv("rupture_energy.csv", {v, w});
  Figure fig{"fig2-8.png", "Fig. 2-8: rupture energy of a pendular bridge (2-22), theta = 0", "V_b/R^3 (-)",
             "W_rup/(sigma R^2) (-)", true, true, {{"2-22", "rupture_energy.csv", "V/R^3 (-)", "W_rup/(sigma R^2) (-)", "line"}}};
  ctx.check_close("2-22 equals 2-21 / (sigma R^2)", 0.0, worst_identity, {1e-12, 0.0},
                  "two code paths of one formula: round-off only");
  const auto data = ctx.data_dir() / "pitois2000_rupture_energy.csv";
  if (std::filesystem::exists(data)) {
    const Table t = read_csv(data);
    const auto& x = t.columns.at(0).values;
    const auto& y = t.columns.at(1).values;
    double sq = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double r = collision::rupture_energy_dimensionless(x[i], 0.0) / y[i] - 1.0;
      sq += r * r;
    }
    const double rms = std::sqrt(sq / static_cast<double>(x.size()));
    ctx.write_csv("data.csv", {{"V/R^3 (-)", x}, {"W_rup/(sigma R^2) (-)", y}});
    fig.series.push_back({"Pitois et al. (2000)", "data.csv", "V/R^3 (-)", "W_rup/(sigma R^2) (-)", "points"});
    ctx.check_close("RMS relative error of 2-22 at the digitized volumes", 0.0, rms, {0.15, 0.0},
                    "'excellent agreement' on a log-log figure, plus a digitizing error of a few percent");
  } else {
    ctx.no_data("2-22 vs Pitois et al. (2000) rupture energies", "agreement",
                "the data are not public here; drop a digitization (columns V/R^3, W_rup/(sigma R^2)) at "
                "data/fig2-8/pitois2000_rupture_energy.csv");
  }
  ctx.figure(fig);
  ctx.thesis_states("Pitois et al.'s measured rupture energies agree with 2-22 (2.3.4.2)");
  ctx.we_got(fmt::format("2-22 from V/R^3 = 1e-4 to 0.3; it equals 2-21 through the model to {:.1e}.", worst_identity));
}

WP_REGISTER_SCENE(SceneInfo({"fig2-8", "Rupture energy vs bridge volume", "Fig. 2-8, section 2.3.4.2"}), run);

}  // namespace
}  // namespace wp::validation

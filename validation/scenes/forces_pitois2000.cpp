// forces-pitois2000: the bridge force of 2-2 + 2-3 against Pitois et al. (2000) Fig. 5, a bridge
// stretched slowly between two equal spheres. The paper's liquid properties are not available
// here, so the scene identifies sigma and mu from the curve (the force is linear in both) and
// checks that the identified surface tension is that of a silicone oil.
#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>

#include "collision/bridge_forces.hpp"
#include "core/constants.hpp"
#include "framework/grid.hpp"
#include "framework/scene.hpp"

namespace wp::validation {
namespace {

constexpr double R = 4e-3;            // sphere radius (Fig. 5 caption, data header)
constexpr double Vb = 1.1e-9;         // bridge volume 1.1 mm^3
constexpr double gap_rate = 5e-6;     // d(2D)/dt, m/s

struct Basis {
  double cap, vis;  // force per unit sigma and per unit mu at full gap s (m)
};
Basis basis(double s) {
  const double a = collision::bridge_constant(Vb, R), D = 0.5 * s;
  return {collision::capillary_force(D, R, 1.0, 0.0, a), -collision::viscous_force(D, 0.5 * gap_rate, R, 1.0, a)};
}

void run(SceneContext& ctx) {
  const Table t = read_csv(ctx.data_dir() / "pitois2000_fig5_separation.csv");
  const auto& x = t.column("D_over_R").values;
  const auto& f = t.column("F_mN").values;
  // Least squares on relative residuals: minimise sum ((sigma c_i + mu v_i) / F_i - 1)^2.
  Eigen::MatrixXd A(x.size(), 2);
  Eigen::VectorXd b = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Basis g = basis(x[i] * R);
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    A(k, 0) = g.cap / (f[i] * 1e-3);
    A(k, 1) = g.vis / (f[i] * 1e-3);
  }
  const Eigen::Vector2d p = A.colPivHouseholderQr().solve(b);
  const double sigma = p(0), mu = p(1);
  const double rms = std::sqrt((A * p - b).squaredNorm() / static_cast<double>(x.size()));
  Column xs{"D/R (-)", log_space(x.front(), x.back(), 80)}, fc{"F_capillary (mN)", {}}, fv{"F_viscous (mN)", {}},
      ft{"F_total (mN)", {}};
  for (double s : xs.values) {
    const Basis g = basis(s * R);
    fc.values.push_back(1e3 * sigma * g.cap);
    fv.values.push_back(1e3 * mu * g.vis);
    ft.values.push_back(fc.values.back() + fv.values.back());
  }
  ctx.write_csv("model.csv", {xs, fc, fv, ft});
  ctx.write_csv("pitois_fig5.csv", {{"D/R (-)", x}, {"F (mN)", f}});
  ctx.figure({"forces-pitois2000.png", "Bridge force on separation: 2-2 + 2-3 vs Pitois et al. (2000) Fig. 5",
              "D/R (full gap) (-)", "F (mN)", true, true,
              {{"Pitois et al. 2000, Fig. 5", "pitois_fig5.csv", "D/R (-)", "F (mN)", "points"},
               {"model, total", "model.csv", "D/R (-)", "F_total (mN)", "line"},
               {"capillary 2-3", "model.csv", "D/R (-)", "F_capillary (mN)", "dashed"},
               {"viscous 2-2", "model.csv", "D/R (-)", "F_viscous (mN)", "dotted"}}});
  ctx.thesis_states("the thesis uses Pitois et al.'s viscous (2-2) and capillary (2-3) bridge forces with the volume "
                    "correction (Appendices A, B), which Pitois et al. validated against these measurements");
  ctx.we_got(fmt::format("R = 4 mm, V_b = 1.1 mm^3, gap rate 5 um/s (from the figure caption). The paper's silicone "
                         "oil properties could not be established here, so sigma and mu were identified from the "
                         "curve: sigma = {:.4g} N/m, mu = {:.4g} Pa s; RMS relative misfit {:.1f} %.",
                         sigma, mu, 100 * rms));
  ctx.no_data("model with the paper's stated sigma and mu vs Fig. 5", "agreement within the digitizing error",
              "Pitois et al.'s liquid properties are not available here (not in the thesis, the data header or the "
              "digitizing source); not guessed");
  ctx.check_true("identified surface tension is a silicone oil's", "0.019 <= sigma <= 0.0215 N/m", sigma,
                 sigma >= 0.019 && sigma <= 0.0215,
                 "PDMS silicone oils have 19-21.5 mN/m at room temperature; a wrong force law would not land there");
  ctx.check_close("RMS relative misfit of the two-parameter curve", 0.0, rms, {0.10, 0.0},
                  "digitizing uncertainty of a few percent of the axis range on a log-log plot, plus lubrication "
                  "theory's error at the largest gaps");
}

WP_REGISTER_SCENE(SceneInfo({"forces-pitois2000", "Bridge forces vs Pitois et al. (2000) Fig. 5",
                             "Eqs 2-2, 2-3, Appendices A-B"}),
                  run);

}  // namespace
}  // namespace wp::validation

// Capillary force vs separation from the exact quasi-static model, against the Chapter 2 form
// F = 2 pi R sigma cos(theta) (1 - S / sqrt(S^2 + 2 V / (pi R))) (Pitois et al.; eq. 2-3 with
// D = S / 2 and a^2 = V / (2 pi R)).
#include <algorithm>

#include "framework/scene.hpp"
#include "rupture/young_laplace_bridge.hpp"
#include "scenes/rupture_common.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::rupture_scenes;
using namespace wp::rupture;

void run(SceneContext& ctx) {
  Figure fig{"bridge-force.png", "Capillary force vs separation, exact model vs Chapter 2 form", "S / R", "F / (sigma R)", false, false, {}};
  std::string got;
  for (double V : {0.01, 0.1}) {
    for (double deg : {0.0, 30.0}) {
      const auto r = YoungLaplaceBridge(angles(V, deg, deg)).rupture();
      std::vector<double> S, F, P;
      for (const auto& b : r.branch) {
        S.push_back(b.separation), F.push_back(b.force);
        P.push_back(2 * wp::core::pi * std::cos(wp::core::deg_to_rad(deg)) *
                    (1 - b.separation / std::sqrt(b.separation * b.separation + 2 * V / wp::core::pi)));
      }
      const std::string file = fmt::format("force-V{}-theta{:.0f}.csv", V, deg);
      ctx.write_csv(file, {{"S (R)", S}, {"F exact (sigma R)", F}, {"F Chapter 2 (sigma R)", P}});
      fig.series.push_back({fmt::format("exact, V = {}, theta = {:.0f}", V, deg), file, "S (R)", "F exact (sigma R)", "line"});
      fig.series.push_back({fmt::format("Chapter 2 form, V = {}, theta = {:.0f}", V, deg), file, "S (R)", "F Chapter 2 (sigma R)", "dashed"});
      if (V == 0.01)
        ctx.check_close(fmt::format("V = 0.01, theta = {:.0f}: force at the smallest separation (S = {:.4f})", deg, S.front()),
                        P.front(), F.front(), wp::core::Tolerance{0, 0.05},
                        "the Chapter 2 form is a small-filling-angle (Derjaguin) approximation; 5 % at V = 0.01");
      // The toroidal (circular-meridian) force with the exact filling angle, as a cross-check.
      const double phi = r.branch.front().filling_angle_i, th = wp::core::deg_to_rad(deg);
      const double rho1 = ((1 - std::cos(phi)) + 0.5 * S.front()) / std::cos(phi + th);
      const double rho2 = std::sin(phi) - rho1 * (1 - std::sin(phi + th));
      const double toroidal = 2 * wp::core::pi * std::sin(phi) * std::sin(phi + th) +
                              wp::core::pi * std::sin(phi) * std::sin(phi) * (1 / rho1 - 1 / rho2);
      got += fmt::format("V = {}, theta = {:.0f}: F = {:.3f} at S = {:.4f} (filling angle {:.3f} rad; Chapter 2 form {:.3f}, "
                         "toroidal approximation {:.3f}); {:.3f} (Chapter 2 form {:.3f}) at rupture S* = {:.3f}. ",
                         V, deg, F.front(), S.front(), phi, P.front(), toroidal, F.back(), P.back(), S.back());
    }
  }
  ctx.figure(fig);
  ctx.thesis_states("Chapter 2 uses F = 2 pi R sigma cos(theta) g(D) for the capillary force of a bridge of volume V_b (Pitois et al.).");
  ctx.we_got(got + "The exact force on sphere i is surface tension at its contact line plus the Laplace pressure on the wetted "
             "cap. Near contact it lies between the toroidal approximation at the same filling angle and the "
             "Chapter 2 (Derjaguin-type) form, which neglects the finite filling angle: at V = 0.01 the Chapter 2 form overestimates "
             "the force by the amounts in the checks (a finding about the Chapter 2 force model, not tuned away). The test "
             "RuptureYoungLaplace.ForceAtContactMatchesChapter2 shows agreement within 5 % at V = 1e-4.");
}
const SceneInfo kInfo{"bridge-force", "Capillary force vs separation: exact quasi-static bridge vs Chapter 2 form", "Eq. 2-3, Chapter 4 quasi-static"};
WP_REGISTER_SCENE(kInfo, run);
}  // namespace

// Figs. 4-18 and 4-20: bridge profiles at rupture, the thesis's parabola against the exact
// quasi-static meniscus, for equal (30/30) and unequal (30/40 deg) contact angles, V = 0.1.
#include <algorithm>

#include "framework/scene.hpp"
#include "rupture/parabolic_bridge.hpp"
#include "rupture/young_laplace_bridge.hpp"
#include "scenes/rupture_common.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::rupture_scenes;
using namespace wp::rupture;

// r at fraction zeta of the way from the first contact line to the last (z increasing).
double r_at(const Profile& p, double zeta) {
  const double z = p.z.front() + zeta * (p.z.back() - p.z.front());
  const auto it = std::lower_bound(p.z.begin(), p.z.end(), z);
  if (it == p.z.begin()) return p.r.front();
  if (it == p.z.end()) return p.r.back();
  const auto k = static_cast<std::size_t>(it - p.z.begin());
  const double w = (z - p.z[k - 1]) / (p.z[k] - p.z[k - 1]);
  return p.r[k - 1] + w * (p.r[k] - p.r[k - 1]);
}

void run(SceneContext& ctx) {
  std::vector<double> shape_error;
  std::string got;
  for (double tj : {30.0, 40.0}) {
    const auto p = angles(0.1, 30, tj);
    const YoungLaplaceBridge yl(p);
    const auto r = yl.rupture();
    const auto ex = yl.profile(r.at_rupture, 401);
    const auto q = ParabolicBridge(p).solve();
    const auto pa = q.profile(101);
    const std::string file = fmt::format("profiles-30-{:.0f}.csv", tj);
    const std::string file_p = fmt::format("parabola-30-{:.0f}.csv", tj);
    ctx.write_csv(file, {{"z (R)", ex.z}, {"r (R)", ex.r}});
    ctx.write_csv(file_p, {{"z (R)", pa.z}, {"r (R)", pa.r}});
    ctx.figure({fmt::format("fig4-{}.png", tj == 30.0 ? 18 : 20),
                fmt::format("Profiles at rupture, theta = 30/{:.0f} deg, V = 0.1 (Fig. 4-{})", tj, tj == 30.0 ? 18 : 20),
                "z / R (from the tip of sphere i)", "r / R", false, false,
                {{fmt::format("exact quasi-static, S* = {:.3f}", r.rupture_distance), file, "z (R)", "r (R)", "line"},
                 {fmt::format("parabola (simplified), S* = {:.3f}", q.rupture_distance), file_p, "z (R)", "r (R)", "points"}}});
    // Shape in the normalized axial coordinate between the contact lines, relative to the neck.
    double sq = 0;
    const int n = 200;
    for (int k = 0; k <= n; ++k) {
      const double d = r_at(pa, 1.0 * k / n) - r_at(ex, 1.0 * k / n);
      sq += d * d;
    }
    const double rms = std::sqrt(sq / (n + 1)) / r.neck_radius;
    shape_error.push_back(rms);
    const double pneck = *std::min_element(pa.r.begin(), pa.r.end());
    got += fmt::format("theta 30/{:.0f}: S* parabolic {:.3f} vs exact {:.3f} ({}); neck radius {:.3f} vs {:.3f}; shape RMS "
                       "difference {:.1f} % of the exact neck radius; TF_i {:.3f} vs {:.3f}. ",
                       tj, q.rupture_distance, r.rupture_distance, pct(q.rupture_distance, r.rupture_distance), pneck,
                       r.neck_radius, 100 * rms, q.transfer_fraction, r.transfer_fraction);
  }
  ctx.check_true("the parabola fits the equal-angle bridge better than the unequal-angle one", "RMS(30/30) < RMS(30/40)",
                 fmt::format("{:.1f} % vs {:.1f} %", 100 * shape_error[0], 100 * shape_error[1]), shape_error[0] < shape_error[1],
                 "the thesis's 4.6.3 conclusion, tested against the exact quasi-static meniscus instead of NS");
  ctx.thesis_states("At rupture the parabola does not represent the simulated bridge; a few ms before rupture it does for equal "
                    "angles (30 deg), but not for unequal angles (30/40 deg).");
  ctx.we_got(got + "Both curves are quasi-static bridges at their own rupture separations; the exact one is the limit of the "
             "thesis's NS profile 'a few ms before rupture' (a stable equilibrium).");
}
const SceneInfo kInfo{"fig4-18-20", "Bridge profiles at rupture: parabola vs exact meniscus", "Figs. 4-18, 4-20, 4.6.3"};
WP_REGISTER_SCENE(kInfo, run);
}  // namespace

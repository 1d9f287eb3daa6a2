// Section 3.4.2: maximum possible agglomerate size (3-9) and particle count (porosity 0.5), and the
// flow regions of Table 3-1 that set the collision velocity.
#include "coker/agglomerate.hpp"
#include "coker/flow_regions.hpp"
#include "coker_support.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::coker_scenes;
using wp::core::Tolerance;
namespace ck = wp::coker;

struct Case {
  double temperature_c, printed_peak, collision_velocity, printed_radius_um, printed_count, peak_tol;
  const char* name;
};

void agglomerates(SceneContext& ctx) {
  const std::array<Case, 2> cases{{{503.0, 2.50, 0.5, 375.0, 62.0, 0.01, "intermediate, 503 C"},
                                   {530.0, 1.75, 0.2, 656.0, 335.0, 0.005, "well-mixed, 530 C"}}};
  std::vector<double> uc_axis, r503, r530;
  for (const auto& c : cases) {
    const double R = 75e-6;
    const ck::Agglomerate printed = ck::max_agglomerate(R, c.printed_peak, c.collision_velocity);
    ctx.check_close(std::string("R_agg from the printed peak (um), ") + c.name, c.printed_radius_um,
                    printed.radius * 1e6, Tolerance{0.5, 0}, "printed as an integer in um");
    ctx.check_close(std::string("particles from the printed peak, ") + c.name, c.printed_count, printed.particles,
                    Tolerance{1.0, 0}, "printed 'approximately' as an integer (62.5 is printed as 62)");
    const double peak = thesis_model(c.temperature_c, 30.0).grid_summary(thesis_step).peak_velocity;
    const ck::Agglomerate ours = ck::max_agglomerate(R, peak, c.collision_velocity);
    const double r_tol = R * c.peak_tol / c.collision_velocity * 1e6;
    ctx.check_close(std::string("R_agg from our peak (um), ") + c.name, c.printed_radius_um, ours.radius * 1e6,
                    Tolerance{0.5 + r_tol, 0},
                    fmt::format("integer printing plus the peak's tolerance ({:g} m/s) times R/u_c", c.peak_tol));
    ctx.check_close(std::string("particles from our peak, ") + c.name, c.printed_count, ours.particles,
                    Tolerance{1.0 + 3.0 * c.printed_count * c.peak_tol / c.printed_peak, 0},
                    "integer printing plus 3x the peak's relative tolerance (N ~ u*^3)");
    ctx.we_got(fmt::format(
        "{}: our 30 um peak {:.4f} m/s gives R_agg = {:.1f} um and N = {:.1f} (the printed peak "
        "{:g} m/s gives {:.1f} um, {:.2f}).",
        c.name, peak, ours.radius * 1e6, ours.particles, c.printed_peak, printed.radius * 1e6, printed.particles));
  }
  // Curves: R_agg against the collision velocity over Table 3-1's range, at the two peaks.
  const double p503 = thesis_model(503.0, 30.0).grid_summary(thesis_step).peak_velocity;
  const double p530 = thesis_model(530.0, 30.0).grid_summary(thesis_step).peak_velocity;
  for (double uc = 0.2; uc <= 1.5 + 1e-12; uc += 0.01) {
    uc_axis.push_back(uc);
    r503.push_back(ck::max_agglomerate(75e-6, p503, uc).radius * 1e6);
    r530.push_back(ck::max_agglomerate(75e-6, p530, uc).radius * 1e6);
  }
  ctx.write_csv("agglomerate_radius.csv",
                {{"u_c (m/s)", uc_axis}, {"R_agg 503C (um)", r503}, {"R_agg 530C (um)", r530}});
  ctx.figure({"agglomerate_radius.png",
              "Maximum agglomerate radius (3-9), 30 um film",
              "collision velocity u_c (m/s)",
              "R_agg (um)",
              false,
              true,
              {{"503 C", "agglomerate_radius.csv", "u_c (m/s)", "R_agg 503C (um)"},
               {"530 C", "agglomerate_radius.csv", "u_c (m/s)", "R_agg 530C (um)"}}});
  // Table 3-1
  using ck::FlowRegion;
  const bool regions = ck::region_for_velocity(2.0) == FlowRegion::jet &&
                       ck::region_for_velocity(0.5) == FlowRegion::intermediate &&
                       ck::region_for_velocity(0.25) == FlowRegion::well_mixed && !ck::region_for_velocity(0.1);
  ctx.check_true("Table 3-1 regions by collision velocity",
                 "2 -> jet, 0.5 -> intermediate, 0.25 -> well-mixed, 0.1 -> none",
                 regions ? "as expected" : "different", regions, "the table's ranges (> 1.5, 0.3-1.5, 0.2-0.3 m/s)");
  ctx.thesis_states(
      "R_agg = R u*_p / u_c: 2.50 m/s against 0.5 m/s gives 375 um and about 62 particles; 1.75 m/s "
      "against 0.2 m/s gives 656 um and about 335 particles (3.4.2, porosity 0.5).");
  ctx.we_got(
      "Particle count read as N = (1 - porosity) (R_agg/R)^3 (solid volume of the agglomerate over one particle's). "
      "Granular temperature read as theta = 4 u_c^2 / (9 pi) (the extraction '24 9 c u theta pi' is garbled).");
  // 3.2.1: the granular temperatures quoted with the Table 3-1 velocities
  constexpr std::array<std::array<double, 3>, 3> quoted{
      {{0.2, 0.0057, 0.00005}, {0.3, 0.0127, 0.00005}, {1.5, 0.318, 0.0005}}};
  for (const auto& [uc, theta, half_unit] : quoted)
    ctx.check_close(fmt::format("granular temperature at u_c = {:g} m/s (m2/s2)", uc), theta,
                    ck::granular_temperature(uc), Tolerance{half_unit, 0},
                    "half a unit of the printed last digit (3.2.1)");
}

WP_REGISTER_SCENE({"agglomerates", "Maximum agglomerate size and particle count", "Eq. 3-9, section 3.4.2, Table 3-1"},
                  agglomerates);

}  // namespace

// Table 5-3: the coating cases C1..C5 (moisture content 5-11, wet radius 5-14, wet density 5-15).
#include <fmt/format.h>

#include "bed/coatings.hpp"
#include "framework/scene.hpp"

namespace wp::validation {
namespace {

void run(SceneContext& ctx) {
  // Table 5-3 as printed
  const double moisture[] = {0.6, 2.8, 5.5, 10.9, 16.2};         // %
  const double radius[] = {2.01, 2.05, 2.1, 2.2, 2.3};            // mm
  const double density[] = {2675, 2580, 2470, 2280, 2120};        // kg/m^3
  const double density_half_unit[] = {0.5, 5, 5, 5, 5};           // 2675 has four digits, the others three
  Column c{"case (-)", {}}, h{"h (mm)", {}}, x{"moisture (%)", {}}, r{"r_w (mm)", {}}, rho{"rho_w (kg/m^3)", {}},
      xt{"moisture thesis (%)", {}}, rhot{"rho_w thesis (kg/m^3)", {}};
  for (int k = 0; k < 5; ++k) {
    const auto name = bed::thesis::coating_names[static_cast<std::size_t>(k)];
    const bed::Coating coat(bed::thesis::coating(name, 0.0));
    c.values.push_back(k + 1);
    h.values.push_back(1e3 * coat.params().thickness);
    x.values.push_back(100.0 * coat.moisture_content());
    r.values.push_back(1e3 * coat.wet_radius());
    rho.values.push_back(coat.wet_density());
    xt.values.push_back(moisture[k]);
    rhot.values.push_back(density[k]);
    ctx.check_close(fmt::format("{} moisture content (%)", name), moisture[k], x.values.back(), {0.05, 0.0},
                    "half a unit of the printed last digit (one decimal)");
    ctx.check_close(fmt::format("{} wet radius (mm)", name), radius[k], r.values.back(), {1e-9, 0.0},
                    "r_w = r_d + h is exact");
    ctx.check_close(fmt::format("{} wet density (kg/m^3)", name), density[k], rho.values.back(),
                    {density_half_unit[k], 0.0}, "half a unit of the printed last digit");
  }
  ctx.write_csv("table5-3.csv", {c, h, x, xt, r, rho, rhot});
  ctx.figure({"table5-3.png", "Table 5-3: moisture content of the coatings C1..C5", "case (-)", "moisture content (%)",
              false, false,
              {{"computed (5-11)", "table5-3.csv", "case (-)", "moisture (%)", "line"},
               {"Table 5-3", "table5-3.csv", "case (-)", "moisture thesis (%)", "points"}}});
  ctx.thesis_states("C1..C5: coating 0.01 / 0.05 / 0.1 / 0.2 / 0.3 mm; moisture 0.6 / 2.8 / 5.5 / 10.9 / 16.2 %; wet "
                    "radius 2.01 / 2.05 / 2.1 / 2.2 / 2.3 mm; wet density 2675 / 2580 / 2470 / 2280 / 2120 kg/m^3 "
                    "(dry r_d = 2 mm, rho_s = 2700, Table 5-4)");
  ctx.we_got(fmt::format("With the liquid density of Table 5-4 (rho_l = 1000 kg/m^3) equations 5-11..5-15 give {:.2f} / "
                         "{:.2f} / {:.2f} / {:.2f} / {:.2f} % and {:.1f} / {:.1f} / {:.1f} / {:.1f} / {:.1f} kg/m^3: "
                         "every printed value to its last digit, so no other liquid density is needed.",
                         x.values[0], x.values[1], x.values[2], x.values[3], x.values[4], rho.values[0], rho.values[1],
                         rho.values[2], rho.values[3], rho.values[4]));
}

WP_REGISTER_SCENE(SceneInfo({"table5-3", "Coating cases: moisture content, wet radius and density", "Table 5-3, 5-11..5-15"}),
                  run);

}  // namespace
}  // namespace wp::validation

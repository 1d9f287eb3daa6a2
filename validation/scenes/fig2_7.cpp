// Fig. 2-7a..c: critical Stokes number against h0/ha for R = 0.8, 1.0, 2.0 mm: Ennis (2-24) and the
// volume-corrected forms 2-29 and 2-30, against Barnocky & Davis's data when a digitization is supplied.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "collision/energy_model.hpp"
#include "framework/grid.hpp"
#include "framework/scene.hpp"

namespace wp::validation {
namespace {

double critical_stokes(int model, double R, double h0) {
  auto p = collision::thesis::table_2_1();
  p.radius = R;
  p.film = h0;
  const collision::Collision c(p);
  return model == 0 ? collision::critical_stokes_2_24(c)
                    : model == 1 ? collision::critical_stokes_2_29(c) : collision::critical_stokes_2_30(c);
}

void compare_with_data(SceneContext& ctx, const std::string& tag, double R, const std::filesystem::path& file) {
  const Table t = read_csv(file);
  const auto& x = t.columns.at(0).values;
  const auto& y = t.columns.at(1).values;
  double over = 0.0, err[3] = {0, 0, 0};
  const double ha = collision::thesis::table_2_1().roughness;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int m = 0; m < 3; ++m) {
      const double r = std::log(critical_stokes(m, R, x[i] * ha) / y[i]);  // model at the digitized x
      err[m] += r * r;
      if (m == 0) over += r;
    }
  for (double& v : err) v = std::sqrt(v / static_cast<double>(x.size()));
  ctx.check_true(tag + ": Ennis 2-24 overestimates the data", "mean log(2-24/data) > 0", over / double(x.size()),
                 over > 0.0, "the thesis's statement, as a sign of the mean log ratio");
  ctx.check_true(tag + ": 2-29 and 2-30 closer to the data than 2-24", "RMS log error of 2-29 and 2-30 < that of 2-24",
                 fmt::format("{:.3f} / {:.3f} / {:.3f}", err[0], err[1], err[2]), err[1] < err[0] && err[2] < err[0],
                 "RMS of log(model/data) at the digitized points");
}

void run(SceneContext& ctx) {
  const double ha = collision::thesis::table_2_1().roughness;
  const auto ratios = log_space(1.05, 100.0, ctx.full() ? 200 : 40);
  for (const auto& [tag, R] : {std::pair{"R0.8mm", 0.8e-3}, {"R1.0mm", 1.0e-3}, {"R2.0mm", 2.0e-3}}) {
    Column x{"h0/ha (-)", ratios}, s24{"St_2_24 (-)", {}}, s29{"St_2_29 (-)", {}}, s30{"St_2_30 (-)", {}};
    bool below = true;
    for (double r : ratios) {
      s24.values.push_back(critical_stokes(0, R, r * ha));
      s29.values.push_back(critical_stokes(1, R, r * ha));
      s30.values.push_back(critical_stokes(2, R, r * ha));
      below = below && s29.values.back() < s24.values.back();
    }
    const std::string csv = std::string("stokes_") + tag + ".csv";
    ctx.write_csv(csv, {x, s24, s29, s30});
    Figure fig{std::string("fig2-7_") + tag + ".png", fmt::format("Fig. 2-7: critical Stokes number, R = {} mm", R * 1e3),
               "h0/ha (-)", "St* (-)", true, false,
               {{"Ennis 2-24", csv, "h0/ha (-)", "St_2_24 (-)", "line"},
                {"2-29 (h1 = h0)", csv, "h0/ha (-)", "St_2_29 (-)", "dashed"},
                {"2-30 (h1 = h_rup/2)", csv, "h0/ha (-)", "St_2_30 (-)", "dotted"}}};
    ctx.check_true(std::string(tag) + ": the volume correction lowers St* (2-29 < 2-24 everywhere)", "true", below,
                   below, "needed for 2-24 to overestimate where 2-29 agrees; exact inequality");
    const auto data = ctx.data_dir() / (std::string("barnocky_davis_") + tag + ".csv");
    if (std::filesystem::exists(data)) {
      fig.series.push_back({"Barnocky & Davis", "data_" + std::string(tag) + ".csv", "h0/ha (-)", "St* (-)", "points"});
      const Table t = read_csv(data);
      ctx.write_csv("data_" + std::string(tag) + ".csv",
                    {{"h0/ha (-)", t.columns.at(0).values}, {"St* (-)", t.columns.at(1).values}});
      compare_with_data(ctx, tag, R, data);
    } else {
      ctx.no_data(std::string(tag) + ": models vs Barnocky & Davis (1988) data", "2-24 overestimates; 2-29, 2-30 closer",
                  "the data are not public here; drop a digitization (columns h0/ha, St*) at data/fig2-7/" +
                      data.filename().string());
    }
    ctx.figure(fig);
  }
  ctx.thesis_states("Ennis' 2-24 tends to overestimate Barnocky & Davis's critical Stokes numbers; the volume-corrected "
                    "2-29 and 2-30 agree better (2.3.4.1)");
  ctx.we_got("Curves from Table 2-1 (ha = 5 um, e = 0.9, whole-coating bridge volume) for each radius; the "
             "comparison with the measurements waits for a digitization of Barnocky & Davis (1988).");
}

WP_REGISTER_SCENE(SceneInfo({"fig2-7", "Critical Stokes number vs h0/ha (R = 0.8, 1.0, 2.0 mm)",
                             "Fig. 2-7a-c, section 2.3.4.1"}),
                  run);

}  // namespace
}  // namespace wp::validation

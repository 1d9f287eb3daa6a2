#pragma once
// The sharp-interface limit of a diffuse-interface value, taken in order (shared by the dynamic solver's rung-4
// scenes dyn-static-bridge and dyn-wetting-caps): grid-converged at each of three or more fixed interface widths,
// then the widths extrapolated to eps -> 0, with a check that the exact value lies in that extrapolation's range.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "framework/convergence.hpp"
#include "framework/scene.hpp"
#include "rupture/dynamic/dynamic_bridge.hpp"

namespace wp::validation::ladder {

// The sharp-interface limit taken in order: at each of three or more widths, eps = 1.5 dr of the `coarsest`
// column counts (in a constant ratio), the value on n0, r n0 and r^2 n0 columns (r = grid_ratio) at that fixed eps and
// its grid-converged (Richardson) value, then the finest three widths' values extrapolated to eps -> 0.
struct LimitStudy {
  std::string what;       // the checks' subject, e.g. "pressure, theta 30/30"
  std::string symbol;     // the value's name in the text, e.g. "P"
  std::string reference;  // what gives the exact value, e.g. "Young-Laplace"
  double exact;
  std::vector<int> coarsest;
  double grid_ratio;
  std::function<double(int nr, double cahn)> value;
  std::string csv;
};

struct LimitResult {
  std::string text;
  std::vector<std::vector<double>> values;  // per width, the value on its three grids
  std::vector<double> limits;               // per width, its grid-converged value
  bool exact_in_range;                      // the check's verdict
};

inline LimitResult ordered_limit(SceneContext& ctx, const LimitStudy& s) {
  const double r_out = rupture::dynamic::GridParams{}.r_out, c0 = rupture::dynamic::GridParams{}.cahn, r = s.grid_ratio;
  const double eps_ratio = static_cast<double>(s.coarsest[1]) / s.coarsest[0];
  std::vector<double> widths, limits, grid_gci;
  std::vector<std::vector<double>> values;
  std::string series;
  for (int n0 : s.coarsest) {
    const double eps = c0 * r_out / n0;
    const std::vector<int> grids{n0, static_cast<int>(std::lround(r * n0)), static_cast<int>(std::lround(r * r * n0))};
    std::vector<double> v;
    for (int n : grids) v.push_back(s.value(n, eps * n / r_out));
    const Convergence g = richardson(v[0], v[1], v[2], r);
    ctx.check_true(fmt::format("{}, eps = {:.4f} R fixed: monotone convergence under grid refinement (eps / dr = "
                               "{:.4g}, {:.4g}, {:.4g})",
                               s.what, eps, c0, c0 * r, c0 * r * r),
                   "> 1", g.q, g.monotone, "Richardson extrapolation needs monotone convergence");
    widths.push_back(eps), limits.push_back(g.limit), grid_gci.push_back(g.gci), values.push_back(v);
    series += fmt::format("eps = {:.4f} R: {} = {:.4f} / {:.4f} / {:.4f} on {} / {} / {} columns ({}); ", eps, s.symbol,
                          v[0], v[1], v[2], grids[0], grids[1], grids[2],
                          g.monotone ? fmt::format("observed order {:.2f}, grid-converged {} = {:.4f}, GCI {:.2f} %",
                                                   g.order, s.symbol, g.limit, 100 * g.gci)
                                     : fmt::format("not monotone: the finest grid's {} is taken", s.symbol));
  }
  // eps -> 0: Richardson with the formal orders 1 and 2 bracket the limit; the observed order's value is reported
  // (inside [1, 2] it lies between them, outside it is no bound: order 0.15 took the cap's range to +13 %).
  const std::size_t m = limits.size();
  const Convergence e = richardson(limits[m - 3], limits[m - 2], limits[m - 1], eps_ratio);
  std::vector<double> ends{richardson_limit(limits[m - 2], limits[m - 1], eps_ratio, 1.0),
                           richardson_limit(limits[m - 2], limits[m - 1], eps_ratio, 2.0)};
  const double margin = grid_gci[m - 1] * std::abs(limits[m - 1]);
  const double lo = *std::min_element(ends.begin(), ends.end()) - margin,
               hi = *std::max_element(ends.begin(), ends.end()) + margin;
  const bool inside = s.exact >= lo && s.exact <= hi;
  ctx.check_true(
      s.what + ": sharp-interface limit (grid-converged at each eps, then eps -> 0" +
          (m > 3 ? " over the finest three widths" : "") + ") against " + s.reference,
      fmt::format("{:.4f} ({})", s.exact, s.reference),
      fmt::format("[{:.4f}, {:.4f}]: {:.4f} / {:.4f} with the orders 1 / 2, +- {:.4f}", lo, hi, ends[0], ends[1],
                  margin),
      inside,
      "the exact value must lie in the range of the eps -> 0 extrapolations with the formal orders 1 and 2, widened "
      "by the finest width's grid convergence index (Roache, factor of safety 1.25); until the report at 98c6711 the "
      "range also took in the observed order's extrapolation, and until the report at cde774c this column showed "
      "the observed order's extrapolation, not the range");
  ctx.write_csv(
      s.csv,
      {{"eps (R)", widths}, {fmt::format("grid-converged {} (-)", s.symbol), limits}, {"grid GCI (-)", grid_gci}});
  std::string coarse;
  if (m > 3) {  // what the coarsest three widths alone gave
    const Convergence c = richardson(limits[0], limits[1], limits[2], eps_ratio);
    coarse = fmt::format(
        "; from the coarsest three widths alone it was {} (observed order {:.2f}), {:.4f} / {:.4f} with the orders 1 / "
        "2",
        c.monotone ? fmt::format("{:.4f}", c.limit) : std::string("not monotone"), c.order,
        richardson_limit(limits[1], limits[2], eps_ratio, 1.0), richardson_limit(limits[1], limits[2], eps_ratio, 2.0));
  }
  return {fmt::format("The limits taken in order, {} ({} {} {:.4f}): {}then eps -> 0{}: {} (observed order {:.2f}), "
                      "{:.4f} / {:.4f} with the orders 1 / 2{}. ",
                      s.what, s.reference, s.symbol, s.exact, series, m > 3 ? " from the finest three widths" : "",
                      e.monotone ? fmt::format("{:.4f}", e.limit) : std::string("not monotone"), e.order, ends[0],
                      ends[1], coarse),
          values, limits, inside};
}

}  // namespace wp::validation::ladder

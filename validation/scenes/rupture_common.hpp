#pragma once
#include "framework/grid.hpp"
// Small helpers shared by the Chapter 4 (rupture) scenes.
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "rupture/bridge.hpp"

namespace wp::validation::rupture_scenes {

inline wp::rupture::BridgeParams angles(double V, double ti_deg, double tj_deg, double bond = 0.0) {
  auto p = wp::rupture::symmetric_bridge(V, core::deg_to_rad(ti_deg));
  p.contact_angle_j = core::deg_to_rad(tj_deg);
  p.bond = bond;
  return p;
}

inline std::string f3(double v) { return fmt::format("{:.3f}", v); }
// "0.123 / 0.456 / ...": a series as the scene pages list it.
inline std::string f3_list(const std::vector<double>& v) { return fmt::format("{:.3f}", fmt::join(v, " / ")); }
inline std::string pct(double a, double b) { return fmt::format("{:+.1f} %", 100.0 * (a / b - 1.0)); }

inline bool increasing(const std::vector<double>& v) {
  for (std::size_t k = 1; k < v.size(); ++k)
    if (!(v[k] > v[k - 1])) return false;
  return true;
}
inline bool decreasing(const std::vector<double>& v) {
  for (std::size_t k = 1; k < v.size(); ++k)
    if (!(v[k] < v[k - 1])) return false;
  return true;
}

}  // namespace wp::validation::rupture_scenes

#include <limits>
#include <optional>

#include "core/error.hpp"
#include "rupture/young_laplace_bridge.hpp"

namespace wp::validation::rupture_scenes {
// The exact model, or nullopt (recorded in `failures`) when its continuation fails.
inline std::optional<wp::rupture::YoungLaplaceRupture> try_exact(const wp::rupture::BridgeParams& p, std::vector<std::string>& failures) {
  try {
    return wp::rupture::YoungLaplaceBridge(p).rupture();
  } catch (const core::SolverError& e) {
    failures.push_back(fmt::format("V = {}, theta = {:.0f}/{:.0f} deg", p.volume, p.contact_angle_i * 180 / core::pi,
                                   p.contact_angle_j * 180 / core::pi));
    return std::nullopt;
  }
}
inline constexpr double missing = std::numeric_limits<double>::quiet_NaN();
inline std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : "; ") + x;
  return s.empty() ? "none" : s;
}
}  // namespace wp::validation::rupture_scenes

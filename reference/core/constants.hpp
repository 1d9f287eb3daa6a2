#pragma once
#include <numbers>

namespace wp::core {
inline constexpr double pi = std::numbers::pi;
inline constexpr double gravity = 9.81;  // m/s^2, as in the thesis's MFIX runs
inline double deg_to_rad(double deg) { return deg * pi / 180.0; }
}  // namespace wp::core

#include "coker/agglomerate.hpp"

#include "core/validate.hpp"

namespace wp::coker {

Agglomerate max_agglomerate(double radius, double peak_critical_velocity, double collision_velocity, double porosity) {
  core::require_positive("radius", radius);
  core::require_non_negative("peak critical velocity", peak_critical_velocity);
  core::require_positive("collision velocity", collision_velocity);
  core::require_range("porosity", porosity, 0.0, 1.0, false, true);
  if (!(peak_critical_velocity > collision_velocity)) return {false, radius, 1.0};
  const double r = radius * peak_critical_velocity / collision_velocity;  // 3-9
  const double x = r / radius;
  return {true, r, (1.0 - porosity) * x * x * x};  // solid volume fraction (1 - porosity) of the sphere
}

}  // namespace wp::coker

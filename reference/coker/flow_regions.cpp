#include "coker/flow_regions.hpp"

#include <limits>

#include "core/constants.hpp"
#include "core/validate.hpp"

namespace wp::coker {

std::string to_string(FlowRegion r) {
  switch (r) {
    case FlowRegion::jet:
      return "jet";
    case FlowRegion::intermediate:
      return "intermediate";
    case FlowRegion::well_mixed:
      return "well-mixed";
  }
  return "unknown";
}

std::string to_string(Outcome o) { return o == Outcome::coalesce ? "coalesce" : "rebound"; }

namespace thesis {
FlowRegionRow table_3_1(FlowRegion r) {
  switch (r) {
    case FlowRegion::jet:
      return {r, 1.5, std::numeric_limits<double>::infinity(), 350.0, 400.0};
    case FlowRegion::intermediate:
      return {r, 0.3, 1.5, 400.0, 530.0};
    case FlowRegion::well_mixed:
      return {r, 0.2, 0.3, 530.0, 530.0};
  }
  return {r, 0.0, 0.0, 0.0, 0.0};
}
}  // namespace thesis

std::optional<FlowRegion> region_for_velocity(double u) {
  core::require_non_negative("collision velocity", u);
  if (u > 1.5) return FlowRegion::jet;
  if (u > 0.3) return FlowRegion::intermediate;
  if (u >= 0.2) return FlowRegion::well_mixed;
  return std::nullopt;
}

double granular_temperature(double u) {
  core::require_non_negative("collision velocity", u);
  return 4.0 * u * u / (9.0 * core::pi);  // 3.2.1
}

Outcome collision_outcome(double critical_velocity, double collision_velocity) {
  core::require_non_negative("critical velocity", critical_velocity);
  core::require_positive("collision velocity", collision_velocity);
  return critical_velocity > collision_velocity ? Outcome::coalesce : Outcome::rebound;
}

}  // namespace wp::coker

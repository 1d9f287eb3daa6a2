#pragma once
// Flow regions of a fluid coker (Table 3-1) and the collision outcome of 3.3.3.
#include <optional>
#include <string>

namespace wp::coker {

enum class FlowRegion { jet, intermediate, well_mixed };
std::string to_string(FlowRegion r);

// One row of Table 3-1: characteristic inter-particle collision velocity and temperature.
struct FlowRegionRow {
  FlowRegion region;
  double velocity_min, velocity_max;  // m/s (jet: > 1.5, no upper bound: inf)
  double temperature_min_c, temperature_max_c;
};
namespace thesis {
FlowRegionRow table_3_1(FlowRegion r);
}

// Region whose Table 3-1 velocity range holds u_c (jet > 1.5, intermediate 0.3..1.5,
// well-mixed 0.2..0.3 m/s; boundaries go to the slower region); nullopt below 0.2 m/s.
std::optional<FlowRegion> region_for_velocity(double collision_velocity);

// Granular temperature of a collision velocity (3.2.1, ref. [113]), theta = 4 u_c^2 / (9 pi).
// Reading of the garbled extraction "24 9 c u theta pi =": the "2" is u_c's exponent; this gives the
// stated 0.0057, 0.0127 and 0.318 m^2/s^2 for 0.2, 0.3 and 1.5 m/s.
double granular_temperature(double collision_velocity);

enum class Outcome { coalesce, rebound };
std::string to_string(Outcome o);
// 3.3.3: particles coalesce if the critical velocity exceeds the collision velocity.
Outcome collision_outcome(double critical_velocity, double collision_velocity);

}  // namespace wp::coker

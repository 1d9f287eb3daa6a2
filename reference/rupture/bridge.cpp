#include "rupture/bridge.hpp"

#include "core/constants.hpp"
#include "core/validate.hpp"

namespace wp::rupture {

void validate(const BridgeParams& p) {
  core::require_range("volume", p.volume, 0.0, 1.0, true, false);
  core::require_range("radius_i", p.radius_i, 0.0, 1000.0, true, false);
  core::require_range("radius_j", p.radius_j, 0.0, 1000.0, true, false);
  core::require_range("contact_angle_i", p.contact_angle_i, 0.0, core::pi / 2);
  core::require_range("contact_angle_j", p.contact_angle_j, 0.0, core::pi / 2);
  core::require_range("bond", p.bond, -5.0, 5.0);
}

BridgeParams symmetric_bridge(double volume, double contact_angle) {
  BridgeParams p;
  p.volume = volume;
  p.contact_angle_i = p.contact_angle_j = contact_angle;
  return p;
}

BridgeParams mirrored(const BridgeParams& p) {
  BridgeParams m = p;
  m.radius_i = p.radius_j;
  m.radius_j = p.radius_i;
  m.contact_angle_i = p.contact_angle_j;
  m.contact_angle_j = p.contact_angle_i;
  m.bond = -p.bond;
  return m;
}

namespace thesis {
BridgeParams table_4_1() { return symmetric_bridge(0.1, core::deg_to_rad(30.0)); }

std::vector<BridgeParams> cases_4_6_2() {
  return {symmetric_bridge(0.1, core::deg_to_rad(30.0)), symmetric_bridge(0.2, core::deg_to_rad(20.0)),
          symmetric_bridge(0.3, core::deg_to_rad(10.0))};
}
}  // namespace thesis

}  // namespace wp::rupture

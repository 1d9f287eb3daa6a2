#include "rupture/correlations.hpp"

#include <cmath>

#include "core/validate.hpp"

namespace wp::rupture {
namespace {
void check(double volume, double contact_angle) {
  BridgeParams p = symmetric_bridge(volume, contact_angle);
  validate(p);
}
}  // namespace

// (4-15)
double lian_rupture_distance(double volume, double contact_angle) {
  check(volume, contact_angle);
  return (1.0 + 0.5 * contact_angle) * std::cbrt(volume);
}

// (4-16)
double mikami_rupture_distance(double volume, double contact_angle) {
  check(volume, contact_angle);
  return (0.99 + 0.62 * contact_angle) * std::pow(volume, 0.34);
}

// Willett et al. (2000), their eq. for the rupture distance of unequal spheres.
double willett_rupture_distance(double volume, double contact_angle) {
  check(volume, contact_angle);
  const double v13 = std::cbrt(volume);
  return (1.0 + 0.5 * contact_angle) * (v13 + 0.1 * v13 * v13);
}

double correlation_rupture_distance(Correlation c, const BridgeParams& p) {
  validate(p);
  const double r_eff = 2.0 * p.radius_i * p.radius_j / (p.radius_i + p.radius_j);
  const double theta = 0.5 * (p.contact_angle_i + p.contact_angle_j);
  const double v = p.volume / (r_eff * r_eff * r_eff);
  core::require_range("volume / R*^3", v, 0.0, 1.0, true, false);
  switch (c) {
    case Correlation::lian: return r_eff * lian_rupture_distance(v, theta);
    case Correlation::mikami: return r_eff * mikami_rupture_distance(v, theta);
    case Correlation::willett: return r_eff * willett_rupture_distance(v, theta);
  }
  return 0.0;
}

std::string to_string(Correlation c) {
  switch (c) {
    case Correlation::lian: return "lian";
    case Correlation::mikami: return "mikami";
    case Correlation::willett: return "willett";
  }
  return "?";
}

}  // namespace wp::rupture

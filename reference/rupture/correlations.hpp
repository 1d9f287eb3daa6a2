#pragma once
// Published rupture-distance correlations S* = S_c / R for equal spheres, theta in radians,
// V = V_b / R^3. For unequal spheres or angles (correlation_rupture_distance) we use the
// reading of Willett et al. (2000): the harmonic-mean radius R* = 2 R_i R_j / (R_i + R_j) as the
// length scale and the mean contact angle; this reading is ours for Lian and Mikami.
#include <string>

#include "rupture/bridge.hpp"

namespace wp::rupture {

enum class Correlation { lian, mikami, willett };

// Lian et al. (1993), thesis eq. 4-15: S* = (1 + 0.5 theta) V^(1/3).
double lian_rupture_distance(double volume, double contact_angle);
// Mikami et al. (1998), thesis eq. 4-16: S* = (0.99 + 0.62 theta) V^0.34.
double mikami_rupture_distance(double volume, double contact_angle);
// Willett et al. (2000): S* = (1 + 0.5 theta)(V^(1/3) + 0.1 V^(2/3)).
double willett_rupture_distance(double volume, double contact_angle);

// Any bridge (validated), by the reading above; S* in units of the reference radius R.
double correlation_rupture_distance(Correlation c, const BridgeParams& p);
std::string to_string(Correlation c);

}  // namespace wp::rupture

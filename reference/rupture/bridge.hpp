#pragma once
// Inputs and outputs shared by the quasi-static rupture models of thesis Chapter 4.
// Everything is dimensionless: lengths in units of a reference radius R (the CLI's and the
// thesis's R, so V = V_b / R^3 and S* = S_c / R), pressures in sigma / R, forces in sigma R.
// Sphere i is on the left (tip at z = 0), sphere j on the right (tip at z = S).
#include <vector>

namespace wp::rupture {

struct BridgeParams {
  double volume = 0.1;            // V_b / R^3, (0, 1]
  double radius_i = 1.0;          // R_i / R, (0, 1000]
  double radius_j = 1.0;          // R_j / R, (0, 1000]
  double contact_angle_i = 0.0;   // theta_i (rad), [0, pi/2]
  double contact_angle_j = 0.0;   // theta_j (rad), [0, pi/2]
  double bond = 0.0;              // rho g R^2 / sigma, [-5, 5]; > 0: gravity points from i to j
};

// Throws core::ParameterError naming the field, its value and the allowed range.
void validate(const BridgeParams& p);

// Equal spheres, equal angles, no gravity (the thesis's quasi-static cases).
BridgeParams symmetric_bridge(double volume, double contact_angle);

// The same bridge seen from the other side: i and j swapped and gravity reversed.
BridgeParams mirrored(const BridgeParams& p);

namespace thesis {
// Table 4-1: R = 1 mm, V = 0.1, theta = 30 deg, no gravity.
BridgeParams table_4_1();
// Section 4.6.2 cases 1-3: (V, theta) = (0.1, 30), (0.2, 20), (0.3, 10 deg).
std::vector<BridgeParams> cases_4_6_2();
}  // namespace thesis

// A meridian of the liquid-gas interface, from the contact line on sphere i to the one on j.
// z is the axial coordinate (sphere i's tip at z = 0), r the distance from the axis.
struct Profile {
  std::vector<double> z, r;
};

}  // namespace wp::rupture

#pragma once
// Two equal spheres colliding head-on in the DEM (no gas): the measured restitution
// v_rel,after / v_rel,before, to compare with the contact law's e (dry) or e'(u0) (wet).
#include "bed/dem.hpp"

namespace wp::bed {

struct BinaryCollision {
  double restitution;        // measured: relative velocity after / before
  double contact_restitution; // e' the DEM assigned to the contact (its ImpactStats)
  double momentum_before, momentum_after;  // x momentum of the pair, kg m/s
  double contact_time;       // s, steps in contact x dt
  long steps;                // DEM steps run
};

// Places the two spheres (radius, density) side by side at mid-height of p.box, a gap of
// 1e-3 radius apart, with velocities +-v_rel/2 along x, and steps with dt until the contact has
// ended. Throws core::ParameterError on v_rel <= 0, core::SolverError if the contact has not begun and
// ended within 1e7 steps.
BinaryCollision binary_collision(const DemParams& p, double radius, double density, double v_rel, double dt);

}  // namespace wp::bed

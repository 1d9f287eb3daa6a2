#pragma once
// Maximum possible agglomerate size (3-9) and the number of primary particles in it (3.4.2).

namespace wp::coker {

struct Agglomerate {
  bool grows = false;      // u*_p > u_c: collisions coalesce; otherwise the primary particle stays alone
  double radius = 0.0;     // R_agg, m (the primary radius when it does not grow)
  double particles = 1.0;  // N = (1 - porosity) (R_agg / R)^3; 1 when it does not grow
};

// 3-9: R_agg = R u*_p / u_c, since u* ~ 1/R at fixed St* (3-3). porosity in [0, 1), thesis 0.5.
Agglomerate max_agglomerate(double radius, double peak_critical_velocity, double collision_velocity,
                            double porosity = 0.5);

}  // namespace wp::coker

#pragma once
// The DEM particles of the Chapter 5 bed as a structure of arrays (SI units): spheres whose
// centres move in the x-y plane of the slab and which rotate about z (3D mass and inertia).
#include <cstddef>
#include <vector>

namespace wp::bed {

struct Particles {
  std::vector<double> x, y, vx, vy, omega;    // state: centre (m), velocity (m/s), spin about z (rad/s)
  std::vector<double> radius, mass, inertia;  // properties, fixed once a Dem owns them; I = 0.4 m r^2
  std::vector<double> efx, efy;               // external force (N) set by the caller before each step (drag etc.)
  std::size_t size() const { return x.size(); }
};

// Spheres of one radius (m) and density (kg/m^3) at rest at the given centres:
// m = 4/3 pi r^3 rho (5-8), I = 0.4 m r^2. Throws core::ParameterError on a bad radius or density,
// or on x and y of different lengths.
Particles make_spheres(const std::vector<double>& x, const std::vector<double>& y, double radius,
                       double density);

}  // namespace wp::bed

#include "bed/particles.hpp"

#include <string>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"

namespace wp::bed {

Particles make_spheres(const std::vector<double>& x, const std::vector<double>& y, double radius,
                       double density) {
  core::require_positive("radius", radius);
  core::require_positive("density", density);
  if (x.size() != y.size())
    throw core::ParameterError("y", std::to_string(y.size()) + " values",
                               "as many as x (" + std::to_string(x.size()) + ")");
  const std::size_t n = x.size();
  // m = 4/3 pi r^3 rho (5-8); I = 0.4 m r^2 (solid sphere)
  const double m = 4.0 / 3.0 * core::pi * radius * radius * radius * density;
  Particles p;
  p.x = x;
  p.y = y;
  p.vx.assign(n, 0.0);
  p.vy.assign(n, 0.0);
  p.omega.assign(n, 0.0);
  p.radius.assign(n, radius);
  p.mass.assign(n, m);
  p.inertia.assign(n, 0.4 * m * radius * radius);
  p.efx.assign(n, 0.0);
  p.efy.assign(n, 0.0);
  return p;
}

}  // namespace wp::bed

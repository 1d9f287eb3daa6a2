#include "bed/dem_binary.hpp"

#include "core/error.hpp"
#include "core/validate.hpp"

namespace wp::bed {

BinaryCollision binary_collision(const DemParams& p, double radius, double density, double v_rel, double dt) {
  core::require_positive("v_rel", v_rel);
  const double x0 = 0.5 * p.box.width - radius * 1.0005, y0 = 0.5 * p.box.height;
  Particles q = make_spheres({x0, x0 + 2.0 * radius * 1.0005}, {y0, y0}, radius, density);
  q.vx = {0.5 * v_rel, -0.5 * v_rel};
  Dem dem(p, std::move(q));
  const auto& s = dem.particles();
  BinaryCollision r{};
  r.momentum_before = s.mass[0] * s.vx[0] + s.mass[1] * s.vx[1];
  long in_contact = 0;
  constexpr long max_steps = 10'000'000;
  for (long k = 0; k < max_steps; ++k) {
    dem.step(dt);
    if (dem.contacts() > 0)
      ++in_contact;
    else if (in_contact > 0)
      break;
  }
  if (dem.contacts() > 0 || in_contact == 0)
    throw core::SolverError("binary collision: the contact did not begin and end within 1e7 steps");
  r.restitution = (s.vx[1] - s.vx[0]) / v_rel;
  r.contact_restitution = dem.impact_stats().sum_restitution;
  r.momentum_after = s.mass[0] * s.vx[0] + s.mass[1] * s.vx[1];
  r.contact_time = static_cast<double>(in_contact) * dt;
  r.steps = dem.steps();
  return r;
}

}  // namespace wp::bed

#include "bed/bed_case.hpp"

#include "core/error.hpp"
#include "core/validate.hpp"

namespace wp::bed {

namespace thesis {
BedInputs table_5_2() { return BedInputs{}; }
BedInputs mfix_tutorial() {
  BedInputs b;
  b.dry = true;
  b.restitution = 0.9;
  return b;
}
}  // namespace thesis

Positions seeded_positions(std::uint64_t seed) {
  Lattice l;
  l.seed = seed;
  return lattice_positions(l);
}

BedCase make_bed_case(const BedInputs& in, const Positions& start) {
  core::require_non_negative("viscosity", in.viscosity);
  core::require_finite("viscosity", in.viscosity);
  core::require_range("restitution", in.restitution, 0.0, 1.0, true, false);
  CoatingParams cp = thesis::coating(in.coating, in.viscosity);  // validates the coating name
  if (in.film) cp.thickness = *in.film;
  cp.dry_restitution = in.restitution;
  const Coating coat(cp);

  BedCase c;
  c.dem.contact.restitution = in.restitution;
  if (in.dry) {
    c.particles = make_spheres(start.x, start.y, cp.dry_radius, cp.dry_density);
  } else {
    c.particles = make_spheres(start.x, start.y, coat.wet_radius(), coat.wet_density());
    c.dem.contact.wet = collision::Collision(coat.collision_params());
  }
  c.gas.jet_velocity = in.jet_velocity;
  if (in.uniform_inlet) {
    c.gas.jet_x0 = 0.0;
    c.gas.jet_x1 = c.gas.grid.width;
  }
  c.run.time = in.time;
  c.run.average_from = in.average_from;
  return c;
}

}  // namespace wp::bed

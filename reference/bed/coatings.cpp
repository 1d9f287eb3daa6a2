#include "bed/coatings.hpp"

#include <cmath>
#include <limits>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"

namespace wp::bed {

namespace thesis {
double coating_thickness(int case_number) {
  // Table 5-3: coating thickness 0.01, 0.05, 0.1, 0.2, 0.3 mm
  constexpr std::array<double, 5> h{0.01e-3, 0.05e-3, 0.1e-3, 0.2e-3, 0.3e-3};
  if (case_number < 1 || case_number > 5)
    throw core::ParameterError("coating", "C" + std::to_string(case_number), "C1, C2, C3, C4 or C5");
  return h[static_cast<std::size_t>(case_number - 1)];
}

CoatingParams coating(const std::string& name, double viscosity) {
  for (std::size_t i = 0; i < coating_names.size(); ++i)
    if (name == coating_names[i]) {
      CoatingParams p;
      p.thickness = coating_thickness(static_cast<int>(i) + 1);
      p.viscosity = viscosity;
      return p;
    }
  throw core::ParameterError("coating", name, "C1, C2, C3, C4 or C5");
}
}  // namespace thesis

namespace {
void validate(const CoatingParams& p) {
  core::require_positive("dry_radius", p.dry_radius);
  core::require_positive("dry_density", p.dry_density);
  core::require_range("thickness", p.thickness, 0.0, p.dry_radius, true, false);
  core::require_positive("liquid_density", p.liquid_density);
  core::require_non_negative("viscosity", p.viscosity);
  core::require_finite("viscosity", p.viscosity);
  core::require_non_negative("surface_tension", p.surface_tension);
  core::require_range("contact_angle", p.contact_angle, 0.0, core::pi / 2, false, true);
  core::require_positive("roughness", p.roughness);
  core::require_range("dry_restitution", p.dry_restitution, 0.0, 1.0, true, false);
}

double sphere_volume(double r) { return 4.0 / 3.0 * core::pi * r * r * r; }
}  // namespace

Coating::Coating(const CoatingParams& p) : p_(p) {
  validate(p_);
  // 5-14
  rw_ = p_.dry_radius + p_.thickness;
  // 5-12, 5-13: V_s = 4/3 pi r_d^3, V_l = 4/3 pi (r_w^3 - r_d^3)
  ms_ = p_.dry_density * sphere_volume(p_.dry_radius);
  ml_ = p_.liquid_density * (sphere_volume(rw_) - sphere_volume(p_.dry_radius));
  // 5-15
  rho_w_ = (ms_ + ml_) / sphere_volume(rw_);
}

collision::CollisionParams Coating::collision_params() const {
  collision::CollisionParams c;
  c.radius = rw_;
  c.density = rho_w_;
  c.viscosity = p_.viscosity;
  c.surface_tension = p_.surface_tension;
  c.contact_angle = p_.contact_angle;
  c.roughness = p_.roughness;
  c.film = p_.thickness;
  c.restitution = p_.dry_restitution;
  c.final_separation = collision::FinalSeparation::film;
  return c;
}

}  // namespace wp::bed

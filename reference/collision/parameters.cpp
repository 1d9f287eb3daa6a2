#include "collision/parameters.hpp"

#include <cmath>
#include <limits>

#include "collision/bridge_forces.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"

namespace wp::collision {

std::string to_string(FinalSeparation s) { return s == FinalSeparation::film ? "film" : "half-rupture"; }
std::string to_string(BridgeVolumeRule r) { return r == BridgeVolumeRule::film_cap ? "film-cap" : "whole-coating"; }

namespace thesis {
CollisionParams table_2_1() { return CollisionParams{}; }
CollisionParams table_2_1(double viscosity) {
  CollisionParams p;
  p.viscosity = viscosity;
  return p;
}
}  // namespace thesis

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();

void validate(const CollisionParams& p) {
  core::require_positive("radius", p.radius);
  core::require_positive("density", p.density);
  core::require_non_negative("viscosity", p.viscosity);
  core::require_non_negative("surface_tension", p.surface_tension);
  core::require_range("contact_angle", p.contact_angle, 0.0, core::pi / 2, false, true);
  core::require_positive("roughness", p.roughness);
  core::require_greater("film", p.film, "roughness", p.roughness);
  core::require_range("film", p.film, 0.0, p.radius, true, false);
  core::require_range("restitution", p.restitution, 0.0, 1.0, true, false);
  if (p.bridge_volume) core::require_range("bridge_volume", *p.bridge_volume, 0.0, inf, true, true);
}

double default_volume(const CollisionParams& p) {
  return p.volume_rule == BridgeVolumeRule::film_cap ? 2.0 * core::pi * p.radius * p.film * p.film  // 3-8
                                                     : 4.0 * core::pi * p.radius * p.radius * p.film;
}
}  // namespace

Collision::Collision(const CollisionParams& p) : p_(p) {
  validate(p_);
  m_ = 4.0 / 3.0 * core::pi * std::pow(p_.radius, 3) * p_.density;
  vb_ = p_.bridge_volume ? *p_.bridge_volume : default_volume(p_);
  a_ = bridge_constant(vb_, p_.radius);
  hrup_ = collision::rupture_distance(vb_, p_.contact_angle);
  h1_ = p_.final_separation == FinalSeparation::film ? p_.film : 0.5 * hrup_;
  if (!(h1_ > p_.roughness))  // a bridge too small to reach past the asperities: the model has no rebound stage
    throw core::ParameterError("bridge_volume", core::format_value(vb_),
                               "large enough that h1 = 0.5 h_rup exceeds roughness = " +
                                   core::format_value(p_.roughness) + " m");
  k_ = 3.0 * core::pi * p_.viscosity * p_.radius * p_.radius / (2.0 * m_);
  const double fa = lubrication_f(p_.roughness, a_);
  L0_ = std::log(lubrication_f(p_.film, a_) / fa);
  L1_ = std::log(lubrication_f(h1_, a_) / fa);
  // W_cap,t = 2 pi sigma cos(theta) R [G(h1) - G(h0)]  (2-20)
  wcap_ = 2.0 * core::pi * p_.surface_tension * std::cos(p_.contact_angle) * p_.radius *
          (capillary_potential(h1_, a_) - capillary_potential(p_.film, a_));
  cap2_ = 2.0 * wcap_ / m_;
}

}  // namespace wp::collision

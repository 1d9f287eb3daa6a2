#pragma once
// The five liquid coatings of Chapter 5 (Table 5-3) and the wet particle they make (5-11..5-15).
// Liquid density: Table 5-4 gives rho_l = 1000 kg/m^3; with it 5-11 reproduces Table 5-3's
// 0.6 / 2.8 / 5.5 / 10.9 / 16.2 % and 5-15 its 2675 / 2580 / 2470 / 2280 / 2120 kg/m^3 to the
// printed digits (tests/bed_gas_coatings_test.cpp), so no other reading is needed.
#include <array>
#include <string>

#include "collision/parameters.hpp"

namespace wp::bed {

// A dry sphere with a uniform liquid film (Table 5-4 defaults).
struct CoatingParams {
  double dry_radius = 2e-3;        // r_d, m
  double dry_density = 2700.0;     // rho_s, kg/m^3
  double thickness = 0.1e-3;       // h, m (C3)
  double liquid_density = 1000.0;  // rho_l, kg/m^3
  double viscosity = 0.0;          // mu, Pa s (0..0.1 in the thesis)
  double surface_tension = 0.072;  // sigma, N/m
  double contact_angle = 0.0;      // theta, rad
  double roughness = 5e-6;         // h_a, m
  double dry_restitution = 0.95;   // e
};

namespace thesis {
// Table 5-3's coating thickness of case C1..C5 (1-based), m.
double coating_thickness(int case_number);
// Table 5-4 with the thickness of case "C1".."C5" and viscosity mu (Pa s).
// Throws ParameterError("coating", name, "C1, C2, C3, C4 or C5") for another name.
CoatingParams coating(const std::string& name, double viscosity);
inline constexpr std::array<const char*, 5> coating_names{"C1", "C2", "C3", "C4", "C5"};
}  // namespace thesis

// The validated coating and its derived wet-particle properties.
class Coating {
public:
  explicit Coating(const CoatingParams& p);
  const CoatingParams& params() const { return p_; }
  double wet_radius() const { return rw_; }          // r_w = r_d + h  (5-14)
  double solid_mass() const { return ms_; }          // m_s = rho_s V_s  (5-12)
  double liquid_mass() const { return ml_; }         // m_l = rho_l V_l  (5-13)
  double moisture_content() const { return ml_ / (ml_ + ms_); }  // x_liq = m_l / (m_l + m_s)  (5-11)
  double wet_density() const { return rho_w_; }      // rho_w = (m_s + m_l) / V_w  (5-15)
  double wet_mass() const { return ms_ + ml_; }
  // The Chapter 2 collision of two such wet particles (5.2.3): R and rho are the DEM particle's
  // (wet) radius and density, so the model's mass equals the DEM mass; h0 = h, and h1 = h
  // (the thesis: "the half-separation distance h1 is equal to the thickness of the coating").
  collision::CollisionParams collision_params() const;

private:
  CoatingParams p_;
  double rw_, ms_, ml_, rho_w_;
};

}  // namespace wp::bed

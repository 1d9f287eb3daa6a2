#pragma once
// Inputs of the fluid-coker agglomeration model (Chapter 3) and the thesis's named sets.
#include <array>
#include <optional>

#include "coker/thickness.hpp"

namespace wp::coker {

// Bitumen viscosity linear in normalized reaction time (3-4): mu(t) = mu_0 + s t, in Pa s.
struct LinearViscosity {
  double initial = 1e-3;  // mu_0, Pa s (the "+ 1" mPa.s of 3-4)
  double slope = 30.131;  // s, Pa s per unit normalized time (30131 mPa.s at 503 C)
  double at(double t) const { return initial + slope * t; }
};

// Plain SI inputs; defaults are Table 3-2 with the 503 C viscosity and a 30 um coating.
struct CokerParams {
  double radius = 75e-6;              // R, m
  double density = 1500.0;            // rho_p, kg/m^3
  double restitution = 0.9;           // e, dry
  double film = 30e-6;                // h0, m (15..30 um in Table 3-2)
  double initial_roughness = 6.5e-6;  // h_a before reactions, m (3.3.2)
  std::optional<double> roughness;    // h_a used at all t, m; unset: 3.3.2 rule h_a,0 + h(1)/2
  LinearViscosity viscosity;          // 3-4 at the reaction temperature
  ThicknessCoefficients thickness;    // 3-5
};

namespace thesis {
// The three reaction temperatures of Aminu et al. with their correlations (3-4), C.
inline constexpr std::array<double, 3> reaction_temperatures_c{400.0, 503.0, 530.0};
// Index into reaction_temperatures_c, or nullopt when temperature_c is not one of them exactly.
std::optional<std::size_t> reaction_temperature_index(double temperature_c);
// 3-4 at 400, 503 or 530 C (ParameterError otherwise).
LinearViscosity viscosity_3_4(double temperature_c);
// Dry-out time of a 20 um coating, s (3.3.2): 240, 24, 14.4 s at 400, 503, 530 C.
double dry_out_time(double temperature_c);
// Table 3-2 at 400, 503 or 530 C and initial film h0 (m); roughness from the 3.3.2 rule.
CokerParams table_3_2(double temperature_c, double film);
// The printed Table 3-2 / 3.3.2 roughness for h0 = 15, 20, 30 um: 7.2, 7.5, 8.3 um (nullopt otherwise).
std::optional<double> printed_roughness(double film);
}  // namespace thesis

}  // namespace wp::coker

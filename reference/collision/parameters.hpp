#pragma once
// Inputs of the binary wet collision (Chapter 2) and their validated, derived form.
#include <optional>
#include <string>

namespace wp::collision {

// Final half-separation h1 at which the bridge is taken to rupture (2.2.1): the initial film
// height (Ennis' choice, h1 = h0) or half of Lian's rupture distance (h1 = 0.5 h_rup).
enum class FinalSeparation { film, half_rupture };

// How the bridge volume is set when it is not given. Chapter 2 never says (EQUATIONS.md):
//  film_cap      V_b = 2 pi R h0^2, the thesis's own formula in Chapter 3 (3-8: 2-4 with H(r_w) = 2 h0, D = 0)
//  whole_coating V_b = 4 pi R^2 h0, all the liquid of one particle's coating
enum class BridgeVolumeRule { film_cap, whole_coating };

std::string to_string(FinalSeparation s);
std::string to_string(BridgeVolumeRule r);

// Plain SI inputs; defaults are Table 2-1 (viscosity: the middle of its 0.1..1e4 mPa.s range).
struct CollisionParams {
  double radius = 1e-3;           // R, m
  double density = 2500.0;        // rho, kg/m^3 (glass)
  double viscosity = 0.1;         // mu, Pa s
  double surface_tension = 0.072; // sigma, N/m (water, 25 C)
  double contact_angle = 0.0;     // theta, rad
  double roughness = 5e-6;        // h_a, m
  double film = 10e-6;            // h0, m
  double restitution = 0.9;       // e, dry
  FinalSeparation final_separation = FinalSeparation::half_rupture;
  BridgeVolumeRule volume_rule = BridgeVolumeRule::whole_coating;  // chosen on evidence: see scene bridge-volume-sensitivity
  std::optional<double> bridge_volume;  // V_b, m^3; when set it overrides volume_rule
};

namespace thesis {
CollisionParams table_2_1();  // Table 2-1 with viscosity mu (Pa s)
CollisionParams table_2_1(double viscosity);
}  // namespace thesis

// The validated model: every derived constant of the energy model, computed once.
// Throws core::ParameterError naming the parameter, value and allowed range.
class Collision {
public:
  explicit Collision(const CollisionParams& p);

  const CollisionParams& params() const { return p_; }
  double mass() const { return m_; }               // m = 4/3 pi R^3 rho
  double bridge_volume() const { return vb_; }     // V_b, m^3
  double a() const { return a_; }                  // sqrt(V_b / (2 pi R)), m
  double rupture_distance() const { return hrup_; } // h_rup, full separation, m (2-16)
  double h1() const { return h1_; }                // final half-separation, m
  double k() const { return k_; }                  // u0 / St = 3 pi mu R^2 / (2 m), m/s
  double L0() const { return L0_; }                // ln(f(h0)/f(ha))
  double L1() const { return L1_; }                // ln(f(h1)/f(ha))
  double capillary_work() const { return wcap_; }  // W_cap,t per particle, J (2-20); < 0 if h1 < h0
  double capillary_speed2() const { return cap2_; } // 2 W_cap,t / m, m^2/s^2 (signed)

private:
  CollisionParams p_;
  double m_, vb_, a_, hrup_, h1_, k_, L0_, L1_, wcap_, cap2_;
};

}  // namespace wp::collision

#pragma once
// The thesis's simplified model (section 4.4, eqs. 4-3..4-14): a parabolic meniscus
// y = a x^2 + b x + c from the contact line on sphere i (x = 0) to the one on sphere j (x = d),
// closed by Pepin et al.'s rupture criterion (4-12): the bridge ruptures when its free surface
// equals that of the two droplets it leaves behind.
#include <array>
#include <optional>

#include "rupture/bridge.hpp"

namespace wp::rupture {

// The seven unknowns of the system, in this order.
struct ParabolicUnknowns {
  double a, b, c, d, h_i, h_j, rupture_distance;
  std::array<double, 7> as_array() const { return {a, b, c, d, h_i, h_j, rupture_distance}; }
  static ParabolicUnknowns from_array(const std::array<double, 7>& u);
};

struct ParabolicSolution {
  ParabolicUnknowns unknowns;
  double rupture_distance;    // S* = S_c / R
  double transfer_fraction;   // V_L,i / V: liquid left on sphere i (split at the neck)
  double droplet_height_i, droplet_height_j;  // T_i, T_j of (4-14)
  int iterations;
  Profile profile(int points = 101) const;    // the parabola in the z, r frame of bridge.hpp
};

struct ParabolicOptions {
  // Start value for S_c (default: 0.75 x Willett's correlation); the rest of the start follows
  // from it. If Newton fails from there, fractions of the default are tried before giving up.
  std::optional<double> start_rupture_distance;
  double tolerance = 1e-12;  // on the max-norm of the scaled residuals
  int max_iterations = 100;
};

class ParabolicBridge {
public:
  explicit ParabolicBridge(const BridgeParams& p);  // validates; gravity must be zero
  // Throws core::SolverError when the iteration fails or the root is not physical.
  ParabolicSolution solve(const ParabolicOptions& opt = {}) const;
  // The seven residuals (4-4..4-9, 4-12), scaled to order one, and their Jacobian (automatic
  // differentiation); exposed for the finite-difference check of the Jacobian.
  std::array<double, 7> residuals(const ParabolicUnknowns& u) const;
  std::array<std::array<double, 7>, 7> jacobian(const ParabolicUnknowns& u) const;
  ParabolicUnknowns start_values(double rupture_distance) const;
  const BridgeParams& params() const { return p_; }

private:
  ParabolicSolution solve_from(double start_rupture_distance, const ParabolicOptions& opt) const;
  BridgeParams p_;
};

}  // namespace wp::rupture

#pragma once
// Critical Stokes number and critical velocity of two bitumen-coated coke particles against
// normalized reaction time (3-1..3-3, 3-8), on the thesis's grid and exactly.
#include <vector>

#include "coker/parameters.hpp"
#include "coker/thickness.hpp"

namespace wp::coker {

// The model at one normalized time t. Unless state == wet, the critical Stokes number and
// velocity are 0 (no bridge: every collision rebounds) and `state` says why.
struct CriticalPoint {
  double time = 0.0;  // normalized reaction time t = reaction time / dry-out time
  FilmState state = FilmState::wet;
  double film = 0.0;               // h(t), m (3-5)
  double viscosity = 0.0;          // mu(t), Pa s (3-4)
  double bridge_volume = 0.0;      // V_b = 2 pi R h^2, m^3 (3-8)
  double critical_stokes = 0.0;    // St* (3-1)
  double critical_velocity = 0.0;  // u*, m/s (3-3)
  bool sticky() const { return state == FilmState::wet; }
};

// Peak and end of one critical-velocity curve.
struct CurveSummary {
  bool sticky = false;            // false: the film never exceeds the roughness (all fields below 0)
  double peak_time = 0.0;         // t of the largest u*
  double peak_velocity = 0.0;     // u*_p, m/s
  double last_sticky_time = 0.0;  // grid: last grid t that is wet; exact: t where h(t) = h_a (or 1)
  CriticalPoint at_peak;          // the model at peak_time
};

// Validated on construction (throws core::ParameterError naming parameter, value and range).
class CokerModel {
 public:
  explicit CokerModel(const CokerParams& p);

  const CokerParams& params() const { return p_; }
  const ThicknessCorrelation& thickness() const { return thick_; }
  double roughness() const { return ha_; }  // h_a used at all t, m

  // 3-1..3-5 and 3-8 at normalized time t >= 0; t > 1 is dried_out.
  CriticalPoint at(double t) const;

  // The thesis's way: t = 0, step, 2 step, ... <= 1 (step 0.01 in the thesis).
  std::vector<CriticalPoint> grid_curve(double step) const;
  static CurveSummary summarize(const std::vector<CriticalPoint>& curve);
  CurveSummary grid_summary(double step) const { return summarize(grid_curve(step)); }

  // The end of stickiness where h(t) = h_a (GSL Brent root), or 1 when the film outlasts the
  // dry-out; 0 if the film starts at or below the roughness.
  double sticky_end_time() const;
  // Exact peak (GSL Brent minimizer of -u* after a 64-interval scan of [0, end]) and exact end.
  CurveSummary exact_summary() const;

 private:
  CokerParams p_;
  ThicknessCorrelation thick_;
  double ha_;
};

// Critical velocity 3-3, u* = 9 mu St* / (8 rho_p R).
double critical_velocity_3_3(double critical_stokes, double viscosity, double density, double radius);

}  // namespace wp::coker

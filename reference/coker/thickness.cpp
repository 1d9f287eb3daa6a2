#include "coker/thickness.hpp"

#include <cmath>

#include "core/validate.hpp"

namespace wp::coker {

std::string to_string(FilmState s) {
  switch (s) {
    case FilmState::wet:
      return "wet";
    case FilmState::thinner_than_roughness:
      return "dry: film thinner than roughness";
    case FilmState::bracket_negative:
      return "dry: bracket of 3-5 negative";
    case FilmState::dried_out:
      return "dry: past the dry-out time";
  }
  return "unknown";
}

namespace thesis {
ThicknessCoefficients thickness_3_5() { return ThicknessCoefficients{}; }
ThicknessCoefficients thickness_3_5_linear_inside() {
  ThicknessCoefficients k;
  k.linear = 0.04;
  return k;
}
}  // namespace thesis

namespace {
constexpr double um = 1e-6;
}

ThicknessCorrelation::ThicknessCorrelation(const ThicknessCoefficients& k) : k_(k) {
  core::require_range("thickness exponent p", k_.exponent, 0.0, 1.0, true, false);
  core::require_range("thickness coefficient c", k_.coefficient, 0.0, 100.0, false, false);
  core::require_range("thickness time exponent q", k_.time_exponent, 0.0, 1.0, true, false);
  core::require_finite("thickness linear term l", k_.linear);
}

double ThicknessCorrelation::bracket(double h0, double t) const {
  core::require_positive("initial film h0", h0);
  core::require_non_negative("normalized time", t);
  // 3-5: h0^p - c t^q + l t, h0 in um
  return std::pow(h0 / um, k_.exponent) - k_.coefficient * std::pow(t, k_.time_exponent) + k_.linear * t;
}

Film ThicknessCorrelation::thickness(double h0, double t) const {
  const double b = bracket(h0, t);
  if (!(b > 0.0)) return {FilmState::bracket_negative, 0.0};
  return {FilmState::wet, std::pow(b, 1.0 / k_.exponent) * um};  // 3-5
}

double ThicknessCorrelation::coke_yield(double h0) const { return thickness(h0, 1.0).thickness / h0; }

double final_roughness(const ThicknessCorrelation& k, double h0, double initial_roughness) {
  core::require_positive("initial roughness", initial_roughness);
  return initial_roughness + 0.5 * k.thickness(h0, 1.0).thickness;  // 3.3.2, assumption 4
}

}  // namespace wp::coker

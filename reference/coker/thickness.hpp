#pragma once
// Bitumen film thickness against normalized reaction time, eq. 3-5, and why a film gives no bridge.
#include <string>

namespace wp::coker {

// The state of the bitumen coating at one normalized time. Anything but `wet` means no liquid
// bridge and no critical velocity: the model says so explicitly instead of returning NaN.
enum class FilmState {
  wet,                     // h(t) > h_a: a bridge forms, 3-1 applies
  thinner_than_roughness,  // h(t) <= h_a: "the liquid coating is not effective" (3.4.1)
  bracket_negative,        // the bracket of 3-5 is <= 0: the correlation has no real thickness
  dried_out                // t > 1: past the dry-out time the liquid effects are neglected (3.3.2)
};
std::string to_string(FilmState s);

// Coefficients of 3-5 with h and h0 in micrometres: h(t) = (h0^p - c t^q + l t)^(1/p).
// Reading of the garbled extraction "h0^0.1534 - 0.4708 t^0.3 + 0.04 t": with l = 0 the
// correlation gives h(1) = 0.73, 2.00, 3.54 um for h0 = 10, 20, 30 um (yields 7.3, 10.0, 11.8 %,
// the stated "about 8, 10, 12 %"), the roughness rule of 3.3.2 gives the printed 7.2, 7.5, 8.3 um,
// and every peak and cut-off time of 3.4.1 is reproduced. With l = 0.04 inside the bracket the
// yields become 9.5, 12.7, 14.6 %; outside it (+0.04 t um) the term changes h by < 0.04 um.
// So the default is l = 0; the term is kept as a coefficient so its effect can be shown.
struct ThicknessCoefficients {
  double exponent = 0.1534;     // p
  double coefficient = 0.4708;  // c, um^p
  double time_exponent = 0.3;   // q
  double linear = 0.0;          // l, um^p (the garbled "+0.04 t" when set to 0.04)
};

namespace thesis {
ThicknessCoefficients thickness_3_5();                // the reading above (l = 0)
ThicknessCoefficients thickness_3_5_linear_inside();  // l = 0.04 inside the bracket, for comparison
}  // namespace thesis

struct Film {
  FilmState state;   // wet or bracket_negative here (roughness and dry-out are the model's business)
  double thickness;  // h, m; 0 when the bracket is negative
};

// Validated 3-5 (throws core::ParameterError naming the coefficient, value and range).
class ThicknessCorrelation {
 public:
  explicit ThicknessCorrelation(const ThicknessCoefficients& k);
  const ThicknessCoefficients& coefficients() const { return k_; }

  // The bracket h0^p - c t^q + l t (h0 in um); h0 in m, t >= 0.
  double bracket(double h0, double t) const;
  // h(t) in m for h0 in m (3-5); t >= 0. A bracket <= 0 gives {bracket_negative, 0}.
  Film thickness(double h0, double t) const;
  // Coke yield h(1)/h0 (3.3.2, condition 2); 0 if the bracket is negative at t = 1.
  double coke_yield(double h0) const;

 private:
  ThicknessCoefficients k_;
};

// Final roughness (3.3.2, assumption 4): the asperities grow by half of the bitumen left after
// cracking, h_a = h_a,0 + h(1)/2; with h_a,0 = 6.5 um this gives 7.2, 7.5, 8.3 um for 15, 20, 30 um.
double final_roughness(const ThicknessCorrelation& k, double h0, double initial_roughness);

}  // namespace wp::coker

#pragma once
// The reaction conditions at any temperature in [400, 530] C: the thesis's correlations (3-4, 3.3.2)
// at 400, 503 and 530 C, Arrhenius laws fitted to them in between (a capability the thesis lacks).
#include <string>

#include "coker/arrhenius.hpp"
#include "coker/parameters.hpp"

namespace wp::coker {

enum class ViscositySource { thesis_correlation, fitted_arrhenius, extrapolated_arrhenius };
std::string to_string(ViscositySource s);

struct ReactionConditions {
  double temperature_c = 0.0;
  LinearViscosity viscosity;  // mu(t) = mu_0 + s t, with s = (viscosity growth rate) x t_dry
  double dry_out_time = 0.0;  // t_dry, s (20 um film)
  ViscositySource source = ViscositySource::thesis_correlation;
};

// Data of the Arrhenius fits: 1 / t_dry (1/s) and the viscosity growth rate in real time
// s / t_dry (Pa s / s) at 400, 503, 530 C, from 3-4 and the dry-out times of 3.3.2.
struct ArrheniusData {
  std::vector<double> temperature_k, dry_out_rate, viscosity_rate;
};
namespace thesis {
ArrheniusData arrhenius_data();
}

class TemperatureModel {
 public:
  TemperatureModel(ArrheniusLaw dry_out_rate, ArrheniusLaw viscosity_rate);
  const ArrheniusLaw& dry_out_rate() const { return dry_out_; }
  const ArrheniusLaw& viscosity_rate() const { return visc_; }
  // The conditions from the Arrhenius laws alone (any T > -273.15 C).
  ReactionConditions arrhenius(double temperature_c) const;
  // The thesis correlation at 400, 503, 530 C exactly, the Arrhenius laws strictly between;
  // outside [400, 530] C a ParameterError unless `extrapolate`.
  ReactionConditions at(double temperature_c, bool extrapolate = false) const;

 private:
  ArrheniusLaw dry_out_, visc_;
};

// Fitted once (unit weights, covariance rescaled) to thesis::arrhenius_data().
const TemperatureModel& thesis_temperature_model();
// The two fits behind it, for reporting.
ArrheniusFit fit_dry_out_rate(const ArrheniusData& d);
ArrheniusFit fit_viscosity_rate(const ArrheniusData& d);

}  // namespace wp::coker

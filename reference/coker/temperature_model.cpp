#include "coker/temperature_model.hpp"

#include "core/error.hpp"
#include "core/validate.hpp"

namespace wp::coker {

std::string to_string(ViscositySource s) {
  switch (s) {
    case ViscositySource::thesis_correlation:
      return "thesis correlation (3-4)";
    case ViscositySource::fitted_arrhenius:
      return "fitted Arrhenius";
    case ViscositySource::extrapolated_arrhenius:
      return "extrapolated Arrhenius";
  }
  return "unknown";
}

namespace thesis {
ArrheniusData arrhenius_data() {
  ArrheniusData d;
  for (const double tc : reaction_temperatures_c) {
    const double t_dry = dry_out_time(tc);
    d.temperature_k.push_back(celsius_to_kelvin(tc));
    d.dry_out_rate.push_back(1.0 / t_dry);
    d.viscosity_rate.push_back(viscosity_3_4(tc).slope / t_dry);
  }
  return d;
}
}  // namespace thesis

ArrheniusFit fit_dry_out_rate(const ArrheniusData& d) { return fit_arrhenius(d.temperature_k, d.dry_out_rate); }
ArrheniusFit fit_viscosity_rate(const ArrheniusData& d) { return fit_arrhenius(d.temperature_k, d.viscosity_rate); }

TemperatureModel::TemperatureModel(ArrheniusLaw dry_out_rate, ArrheniusLaw viscosity_rate)
    : dry_out_(dry_out_rate), visc_(viscosity_rate) {
  core::require_positive("dry-out rate reference temperature", dry_out_.reference_temperature);
  core::require_positive("viscosity rate reference temperature", visc_.reference_temperature);
  core::require_finite("dry-out rate activation temperature", dry_out_.activation_temperature);
  core::require_finite("viscosity rate activation temperature", visc_.activation_temperature);
}

ReactionConditions TemperatureModel::arrhenius(double temperature_c) const {
  core::require_range("temperature_c", temperature_c, -273.15, 1e4, true, false);
  const double tk = celsius_to_kelvin(temperature_c);
  ReactionConditions r;
  r.temperature_c = temperature_c;
  r.dry_out_time = 1.0 / dry_out_(tk);
  r.viscosity = LinearViscosity{1e-3, visc_(tk) * r.dry_out_time};  // slope per unit normalized time
  r.source = ViscositySource::fitted_arrhenius;
  return r;
}

ReactionConditions TemperatureModel::at(double temperature_c, bool extrapolate) const {
  if (thesis::reaction_temperature_index(temperature_c))
    return {temperature_c, thesis::viscosity_3_4(temperature_c), thesis::dry_out_time(temperature_c),
            ViscositySource::thesis_correlation};
  const bool inside = temperature_c > 400.0 && temperature_c < 530.0;
  if (!inside && !extrapolate)
    throw core::ParameterError("temperature_c", core::format_value(temperature_c),
                               "[400, 530] C (the thesis's data; extrapolation must be requested)");
  ReactionConditions r = arrhenius(temperature_c);
  if (!inside) r.source = ViscositySource::extrapolated_arrhenius;
  return r;
}

const TemperatureModel& thesis_temperature_model() {
  static const TemperatureModel model = [] {
    const ArrheniusData d = thesis::arrhenius_data();
    return TemperatureModel(fit_dry_out_rate(d).law, fit_viscosity_rate(d).law);
  }();
  return model;
}

}  // namespace wp::coker

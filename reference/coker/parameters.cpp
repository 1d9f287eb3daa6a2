#include "coker/parameters.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/validate.hpp"

namespace wp::coker::thesis {

namespace {
constexpr std::array<double, 3> slope_mpas{26542.0, 30131.0, 21012.0};  // 3-4, mPa.s per unit t
constexpr std::array<double, 3> dry_out_s{240.0, 24.0, 14.4};           // 3.3.2, s

std::size_t require_reaction_temperature(double temperature_c) {
  const auto i = reaction_temperature_index(temperature_c);
  if (!i)
    throw core::ParameterError("temperature_c", core::format_value(temperature_c),
                               "{400, 503, 530} (the thesis's correlations)");
  return *i;
}
}  // namespace

std::optional<std::size_t> reaction_temperature_index(double temperature_c) {
  for (std::size_t i = 0; i < reaction_temperatures_c.size(); ++i)
    if (temperature_c == reaction_temperatures_c[i]) return i;
  return std::nullopt;
}

LinearViscosity viscosity_3_4(double temperature_c) {
  // 3-4: mu(t) = s t + 1 mPa.s
  return LinearViscosity{1e-3, slope_mpas[require_reaction_temperature(temperature_c)] * 1e-3};
}

double dry_out_time(double temperature_c) { return dry_out_s[require_reaction_temperature(temperature_c)]; }

CokerParams table_3_2(double temperature_c, double film) {
  CokerParams p;
  p.film = film;
  p.viscosity = viscosity_3_4(temperature_c);
  return p;
}

std::optional<double> printed_roughness(double film) {
  constexpr std::array<std::array<double, 2>, 3> table{{{15e-6, 7.2e-6}, {20e-6, 7.5e-6}, {30e-6, 8.3e-6}}};
  for (const auto& row : table)
    if (std::abs(film - row[0]) < 1e-12) return row[1];
  return std::nullopt;
}

}  // namespace wp::coker::thesis

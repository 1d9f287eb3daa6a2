// The linearized continuum model of the oscillating drop (linear_drop_modes.hpp): its sharp-interface
// limit is Rayleigh's frequency at first order in eps / a, inviscid, and Lamb's damping, viscous; it is
// converged on its default grid; bad input is refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "rupture/dynamic/capillary_references.hpp"
#include "rupture/dynamic/linear_drop_modes.hpp"
#include "scenes/dynamic_ladder.hpp"

using namespace wp::rupture::dynamic;

namespace {

constexpr double kRadius = 0.35;

LinearDropCase drop(double eps_over_a, double ca) {
  LinearDropCase c;
  c.radius = kRadius;
  c.eps = eps_over_a * kRadius;
  c.flow.ca = ca;
  c.flow.we = 1.0;
  c.nodes = static_cast<int>(std::ceil(16 * c.outer_radius / c.eps));
  return c;
}

// {omega / omega_Rayleigh, gamma / gamma_Lamb} from the scene's fit over the run.
std::pair<double, double> rates(const LinearDropCase& c) {
  const LinearDropSeries s = linear_drop_oscillation(c);
  const double w = drop_oscillation_frequency(c.mode, c.radius, c.flow.we, c.flow.we * c.flow.density_ratio, 1.0);
  const double g = lamb_damping_rate(c.mode, c.radius, c.flow.ca / c.flow.we);
  const auto f = wp::validation::ladder::fit_damped_oscillation(s.t, s.d, w, g);
  return {f.omega / w, f.gamma / g};
}

std::string error_of(const LinearDropCase& c) {
  try {
    linear_drop_oscillation(c);
  } catch (const wp::core::ParameterError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// Ca = 1e-6 (inviscid for the frequency): the diffuse interface's error falls at first order in eps / a
// (the O(eps / a) corrections of the phase field), halving at each halving of eps.
TEST(LinearDropModes, InviscidFrequencyTendsToRayleighsAtFirstOrder) {
  std::vector<double> err;
  for (double e : {0.02, 0.01, 0.005}) err.push_back(1.0 - rates(drop(e, 1e-6)).first);
  for (double x : err) EXPECT_GT(x, 0.0);
  const double order1 = std::log2(err[0] / err[1]), order2 = std::log2(err[1] / err[2]);
  EXPECT_NEAR(order1, 1.0, 0.3);
  EXPECT_NEAR(order2, 1.0, 0.3);
  EXPECT_LT(err[2], 0.0025);  // first order from 0.74 % at eps / a = 0.02
}

// Ca = 0.01 (Oh = 0.01) with the air / water ratios, eps / a = 0.01: Lamb's rate within the boundary-layer
// corrections O((nu / (omega a^2))^(1/2)) = 0.077, doubled for the gas's share (as in the scene).
TEST(LinearDropModes, ViscousSharpLimitDampsAtLambsRate) {
  const auto [w, g] = rates(drop(0.01, 0.01));
  EXPECT_NEAR(g, 1.0, 2 * 0.077);
  EXPECT_NEAR(w, 1.0, 2 * 0.077);
}

// At the scene's widest interface (eps / a = 0.134) the frequency is converged on 800 intervals. 1e-3: under a
// tenth of the narrowest margin (0.016) by which the scene's runs lie inside the model's two base states.
TEST(LinearDropModes, ConvergedOnItsDefaultGrid) {
  for (DropBase base : {DropBase::tanh_layer, DropBase::equilibrium}) {
    LinearDropCase c = drop(0.134, 0.01);
    c.base = base;
    c.nodes = 800;
    const double coarse = rates(c).first;
    c.nodes = 1600;
    EXPECT_NEAR(rates(c).first, coarse, 1e-3);
  }
}

TEST(LinearDropModes, BadInputNamesTheParameter) {
  LinearDropCase c = drop(0.134, 0.01);
  c.eps = 0.2;
  EXPECT_NE(error_of(c).find("eps"), std::string::npos);
  c = drop(0.134, 0.01);
  c.nodes = 100;
  EXPECT_NE(error_of(c).find("nodes"), std::string::npos);
  c = drop(0.134, 0.01);
  c.outer_radius = 0.5;
  EXPECT_NE(error_of(c).find("outer_radius"), std::string::npos);
  c = drop(0.134, 0.01);
  c.flow.ca = -1.0;
  EXPECT_NE(error_of(c).find("ca"), std::string::npos);
}

// The discrete planar interface of the dynamic bridge solver: its energy tends to sigma at second
// order in h / eps, it has the lattice's symmetries (period 1, even in the offset, flat at a cell
// centre and at a face), its slope is the derivative of its energy, and the lattice potential's
// amplitude agrees with an independent SciPy computation.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "rupture/dynamic/discrete_interface_tension.hpp"

using namespace wp::rupture::dynamic;

TEST(DiscreteInterfaceTension, TendsToSigmaAtSecondOrder) {
  // 1 - sigma_h ~ C (h / eps)^2: halving h quarters the deficit (to 5 %, the next term's share at eps = 2 h).
  const double d2 = 1.0 - lattice_potential(2.0).mean, d4 = 1.0 - lattice_potential(4.0).mean;
  EXPECT_GT(d2, 0.0);
  EXPECT_NEAR(d2 / d4, 4.0, 0.2);
}

TEST(DiscreteInterfaceTension, HasTheLatticeSymmetries) {
  for (double o : {0.1, 0.23, 0.4}) {
    const auto a = discrete_interface_tension(1.0, o), b = discrete_interface_tension(1.0, 1.0 - o),
               c = discrete_interface_tension(1.0, o + 3.0);
    EXPECT_NEAR(a.sigma, b.sigma, 1e-8);  // 1e-5 of the potential: the offset is set through a sampled volume
    EXPECT_NEAR(a.slope, -b.slope, 1e-7);
    EXPECT_NEAR(a.sigma, c.sigma, 1e-12);
  }
  EXPECT_NEAR(discrete_interface_tension(1.0, 0.0).slope, 0.0, 1e-7);
  EXPECT_NEAR(discrete_interface_tension(1.0, 0.5).slope, 0.0, 1e-7);
}

TEST(DiscreteInterfaceTension, SlopeIsTheDerivativeOfTheEnergy) {
  // Simpson's rule of the slope from 0 to 0.3 against the energy's change (the integrand is smooth).
  const int n = 30;
  double integral = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    integral += w * discrete_interface_tension(1.0, 0.3 * k / n).slope;
  }
  integral *= 0.3 / n / 3.0;
  const double change = discrete_interface_tension(1.0, 0.3).sigma - discrete_interface_tension(1.0, 0.0).sigma;
  EXPECT_NEAR(integral, change, 1e-3 * std::abs(change));
}

TEST(DiscreteInterfaceTension, LatticePotentialAgreesWithSciPy) {
  // scipy.optimize.minimize (SLSQP) of the same discrete energy at a fixed sum of phi, 24 eps wide,
  // offsets 0, 1/8, ..., 1: half-amplitudes 9.89e-4 / 6.62e-5 / 3.83e-6 at eps / h = 1 / 1.25 / 1.5
  // (printed to 3 digits), and at eps = h the energies 0.98292 at a cell centre and 0.98097 at a face.
  EXPECT_NEAR(lattice_potential(1.0).half_amplitude, 9.89e-4, 0.01e-4);
  EXPECT_NEAR(lattice_potential(1.25).half_amplitude, 6.62e-5, 0.01e-5);
  EXPECT_NEAR(lattice_potential(1.5).half_amplitude, 3.83e-6, 0.01e-6);
  EXPECT_NEAR(discrete_interface_tension(1.0, 0.0).sigma, 0.98292, 0.5e-5);
  EXPECT_NEAR(discrete_interface_tension(1.0, 0.5).sigma, 0.98097, 0.5e-5);
}

TEST(DiscreteInterfaceTension, BadInputNamesTheParameter) {
  try {
    discrete_interface_tension(0.2, 0.0);
    FAIL() << "no exception";
  } catch (const wp::core::ParameterError& e) {
    EXPECT_EQ(e.parameter(), "cahn");
  }
  EXPECT_THROW(lattice_potential(1.0, 1), wp::core::ParameterError);
  EXPECT_THROW(discrete_interface_tension(1.0, 0.0, 2.0), wp::core::ParameterError);  // window below 4 eps
}

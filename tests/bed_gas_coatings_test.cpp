// Coatings C1..C5 against Table 5-3 (to its printed digits) and their inputs to the wet restitution.
#include <gtest/gtest.h>

#include <cmath>

#include "bed/coatings.hpp"
#include "collision/energy_model.hpp"
#include "core/error.hpp"
#include "support.hpp"

namespace {
using wp::bed::Coating;
namespace thesis = wp::bed::thesis;

TEST(BedCoatings, Table5_3ToItsPrintedDigits) {
  // Table 5-3: moisture content (%, one decimal), wet radius (mm), wet density (kg/m^3, 3-4 digits)
  const double moisture[] = {0.6, 2.8, 5.5, 10.9, 16.2};
  const double radius_mm[] = {2.01, 2.05, 2.1, 2.2, 2.3};
  const double density[] = {2675, 2580, 2470, 2280, 2120};
  const double density_half_unit[] = {0.5, 5, 5, 5, 5};  // 2675 has four digits, the others three
  for (int k = 0; k < 5; ++k) {
    const Coating c(thesis::coating(thesis::coating_names[static_cast<std::size_t>(k)], 0.0));
    EXPECT_NEAR(100.0 * c.moisture_content(), moisture[k], 0.05) << "C" << k + 1;
    EXPECT_NEAR(1e3 * c.wet_radius(), radius_mm[k], 1e-12) << "C" << k + 1;
    EXPECT_NEAR(c.wet_density(), density[k], density_half_unit[k]) << "C" << k + 1;
  }
}

TEST(BedCoatings, MassBalanceIdentity) {
  const Coating c(thesis::coating("C4", 0.01));
  const double vw = 4.0 / 3.0 * M_PI * std::pow(c.wet_radius(), 3);
  EXPECT_NEAR(c.wet_density() * vw, c.solid_mass() + c.liquid_mass(), 1e-18);
  // A vanishing film leaves the dry sphere.
  auto p = thesis::coating("C1", 0.0);
  p.thickness = 1e-12;
  const Coating thin(p);
  EXPECT_NEAR(thin.wet_density(), 2700.0, 1e-5);  // r_w^3 - r_d^3 at h = 1e-12 m: cancellation ~1e-9 relative
  EXPECT_LT(thin.moisture_content(), 1e-8);
}

TEST(BedCoatings, CollisionUsesWetParticleAndFilmAsH1) {
  const Coating c(thesis::coating("C3", 0.01));
  const wp::collision::Collision col(c.collision_params());
  EXPECT_DOUBLE_EQ(col.params().radius, c.wet_radius());
  EXPECT_NEAR(col.mass(), c.wet_mass(), 1e-15);
  EXPECT_DOUBLE_EQ(col.h1(), 0.1e-3);
  // h1 = h0: no capillary work, e' = e - (1 + e) L0 / St (EQUATIONS.md, Chapter 5)
  const double u0 = 0.05, st = u0 / col.k();
  EXPECT_NEAR(wp::collision::wet_restitution(col, u0), 0.95 - 1.95 * col.L0() / st, 1e-12);
  // Inviscid coating: the dry restitution.
  const wp::collision::Collision dry(Coating(thesis::coating("C3", 0.0)).collision_params());
  EXPECT_DOUBLE_EQ(wp::collision::wet_restitution(dry, 0.05), 0.95);
}

TEST(BedCoatings, BadInput) {
  EXPECT_THROW(thesis::coating("C6", 0.0), wp::core::ParameterError);
  try {
    thesis::coating("C9", 0.0);
  } catch (const wp::core::ParameterError& e) {
    EXPECT_STREQ(e.what(), "coating = C9 is outside the allowed range C1, C2, C3, C4 or C5");
  }
  EXPECT_THROW(Coating(thesis::coating("C1", -0.001)), wp::core::ParameterError);
}

TEST(BedCoatings, CliBadInput) {
  auto r = wp::test::run_cli("bed --coating C7 --time 0.01 --average-from 0");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("error: coating = C7 is outside the allowed range C1, C2, C3, C4 or C5"), std::string::npos) << r.out;
  r = wp::test::run_cli("bed --viscosity -0.01 --time 0.01 --average-from 0");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("error: viscosity = -0.01 is outside the allowed range [0, inf)"), std::string::npos) << r.out;
  r = wp::test::run_cli("bed --time 2");  // averaging from 5 s in a 2 s run
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("error: average_from = 5 is outside the allowed range [0, 2)"), std::string::npos) << r.out;
  r = wp::test::run_cli("bed-matrix --coatings C1,C8 --time 0.01 --average-from 0");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("error: coating = C8 is outside"), std::string::npos) << r.out;
}

}  // namespace

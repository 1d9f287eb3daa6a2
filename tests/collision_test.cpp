// Chapter 2: identities, limits, convergence order and hard cases of the collision model.
#include <gtest/gtest.h>

#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "collision/bridge_forces.hpp"
#include "collision/energy_model.hpp"
#include "collision/equation_of_motion.hpp"
#include "core/error.hpp"

using namespace wp::collision;

namespace {
CollisionParams viscous_only(double mu) {
  CollisionParams p = thesis::table_2_1(mu);
  p.surface_tension = 0.0;
  return p;
}
}  // namespace

// With no capillary force the ODE must reproduce the analytic speeds u_c = u0 - k L0 (2-11) and
// u(h1) = e u_c - k L1 (2-12) to the integration tolerance.
TEST(CollisionOde, ViscousOnlyMatchesAnalyticVelocities) {
  for (double mu : {1e-3, 0.1, 1.0}) {
    const Collision c(viscous_only(mu));
    const double u0 = 3.0 * critical_velocity_viscous_limit(c);
    const NumericalCollision n = integrate_collision(c, u0);
    ASSERT_EQ(n.outcome, Outcome::rebound);
    EXPECT_NEAR(n.contact_speed / contact_speed(c, u0), 1.0, 1e-8) << mu;
    const double ur = c.params().restitution * contact_speed(c, u0) - c.k() * c.L1();
    EXPECT_NEAR(n.wet_restitution * u0 / ur, 1.0, 1e-8) << mu;
    EXPECT_NEAR(n.wet_restitution, wet_restitution(c, u0), 1e-8) << mu;  // 2-8 is exact without capillarity
  }
}

// Lost kinetic energy = viscous work + net capillary work + contact loss, for every outcome.
TEST(CollisionOde, EnergyBalance) {
  const Collision c(thesis::table_2_1(0.1));
  for (double f : {0.3, 0.9, 1.1, 3.0, 30.0}) {
    const NumericalCollision n = integrate_collision(c, f * critical_velocity(c));
    const double sum = n.viscous_work + n.capillary_work + n.contact_loss;
    const double u0 = f * critical_velocity(c), ke0 = 0.5 * c.mass() * u0 * u0;
    EXPECT_NEAR((sum - n.kinetic_energy_lost) / ke0, 0.0, 1e-8) << f;  // relative to the initial energy
  }
}

TEST(CollisionAnalytic, ClosedFormCriticalVelocityIsTheRootOfRestitution) {
  for (double mu : {1e-4, 1e-2, 1.0, 10.0}) {
    const Collision c(thesis::table_2_1(mu));
    double lo = 0.0, hi = 100.0 * critical_velocity(c);
    for (int i = 0; i < 200; ++i) (wet_restitution(c, 0.5 * (lo + hi)) > 0.0 ? hi : lo) = 0.5 * (lo + hi);
    EXPECT_NEAR(hi / critical_velocity(c), 1.0, 1e-12) << mu;
  }
}

TEST(CollisionAnalytic, ViscousLimitIsStokes230Or229) {
  auto p = thesis::table_2_1(1.0);
  const Collision half(p);
  EXPECT_NEAR(critical_velocity_viscous_limit(half) / half.k(), critical_stokes_2_30(half), 1e-13);
  p.final_separation = FinalSeparation::film;
  const Collision film(p);
  EXPECT_NEAR(critical_velocity_viscous_limit(film) / film.k(), critical_stokes_2_29(film), 1e-13);
}

TEST(CollisionAnalytic, LargeBridgeGivesEnnis224) {
  auto p = thesis::table_2_1(1.0);
  p.bridge_volume = 2.0 * wp::core::pi * p.radius * std::pow(1e6 * p.film, 2);  // a = 1e6 h0
  const Collision c(p);
  EXPECT_NEAR(critical_stokes_2_29(c) / critical_stokes_2_24(c), 1.0, 1e-5);  // error O(h0/a)
}

TEST(CollisionAnalytic, CapillaryWorkVanishesWhenH1IsH0) {
  auto p = thesis::table_2_1(0.1);
  p.final_separation = FinalSeparation::film;
  const Collision c(p);
  EXPECT_EQ(c.capillary_work(), 0.0);
  EXPECT_DOUBLE_EQ(critical_velocity(c), critical_velocity_viscous_limit(c));
}

// The thesis's closed forms as printed (2-14, 2-15) agree with the budget's kinetic-energy form.
TEST(CollisionAnalytic, PrintedViscousWorksAgreeWithBudget) {
  const Collision c(thesis::table_2_1(0.5));
  const double u0 = 2.0 * critical_velocity(c), e = c.params().restitution;
  const double A = 1.5 * wp::core::pi * c.params().viscosity * std::pow(c.params().radius, 2) * u0;
  const double St = stokes_number(c, u0), uc = contact_speed(c, u0);
  const double w1 = A * c.L0() - A * c.L0() * c.L0() / (2 * St);                      // 2-14
  const double w2 = A * (e * uc / u0) * c.L1() - A * c.L1() * c.L1() / (2 * St);       // 2-15
  const EnergyBudget b = energy_budget(c, u0);
  EXPECT_NEAR(b.viscous_work_approach / w1, 1.0, 1e-12);
  EXPECT_NEAR(b.viscous_work_rebound / w2, 1.0, 1e-12);
  EXPECT_NEAR(b.wet_restitution, std::sqrt(1.0 - b.max_dissipation / b.kinetic_energy), 1e-12);  // 2-8
}

// Fixed-step RK4 on the right-hand side: the error in the identity u(D) = u0 - k ln(f(h0)/f(D))
// must fall by 2^4 per halving of the step.
TEST(CollisionOde, Rk4ConvergesAtFourthOrder) {
  const Collision c(viscous_only(1.0));
  const double u0 = 2.0 * critical_velocity_viscous_limit(c);
  const EquationOfMotion rhs(c, u0);
  const double a = c.a() / c.params().film, k = c.k() / u0;
  auto error = [&](int n) {
    MotionState y{1.0, -1.0, 0.0};
    boost::numeric::odeint::runge_kutta4<MotionState> rk4;
    const double t_end = 0.3, dt = t_end / n;
    for (int i = 0; i < n; ++i) rk4.do_step(rhs, y, i * dt, dt);
    const double exact = -(1.0 - k * std::log(lubrication_f(1.0, a) / lubrication_f(y[0], a)));
    return std::abs(y[1] - exact);
  };
  const double ratio1 = error(10) / error(20), ratio2 = error(20) / error(40);  // errors 3e-10..1e-12, above round-off
  EXPECT_NEAR(std::log2(ratio1), 4.0, 0.3);
  EXPECT_NEAR(std::log2(ratio2), 4.0, 0.3);
}

TEST(CollisionNumerical, CriticalVelocityRootIsBracketedAndTight) {
  const Collision c(thesis::table_2_1(0.1));
  const auto r = critical_velocity_numerical(c);
  const auto below = integrate_collision(c, r.velocity * (1 - 1e-7));
  const auto above = integrate_collision(c, r.velocity * (1 + 1e-7));
  EXPECT_NE(below.outcome, Outcome::rebound);
  EXPECT_EQ(above.outcome, Outcome::rebound);
  EXPECT_LT(above.wet_restitution, 1e-2);
}

// ---- hard cases ----

TEST(CollisionHard, HighViscosityThinFilm) {
  auto p = thesis::table_2_1(10.0);
  p.film = 1.01 * p.roughness;
  const Collision c(p);
  const double u_an = critical_velocity(c);
  const double u_num = critical_velocity_numerical(c).velocity;
  EXPECT_GT(u_an, 0.0);
  EXPECT_NEAR(u_num / u_an, 1.0, 0.05);  // viscous-dominated: the analytic model is nearly exact
}

TEST(CollisionHard, VanishingBridgeVolume) {
  auto p = thesis::table_2_1(0.1);
  p.bridge_volume = 1e-20;  // h_rup/2 = 1.1e-7 m < ha: the rebound stage would not exist
  try {
    Collision c(p);
    FAIL();
  } catch (const wp::core::ParameterError& e) {
    EXPECT_EQ(e.parameter(), "bridge_volume");
    EXPECT_NE(std::string(e.what()).find("roughness = 5e-06 m"), std::string::npos);
  }
  p.bridge_volume = std::pow(2.0 * 1.05 * p.roughness, 3);  // h1 just above ha, below h0
  const Collision c(p);
  EXPECT_TRUE(std::isfinite(critical_velocity(c)) && critical_velocity(c) > 0.0);
  EXPECT_LT(c.capillary_work(), 0.0);  // h1 < h0: the bridge does net work on the pair
  // Numerically the approach gains more capillary energy than the rebound to h1 needs: every
  // collision rebounds and the numerical critical velocity is 0.
  EXPECT_EQ(integrate_collision(c, 1e-9).outcome, Outcome::rebound);
  EXPECT_EQ(critical_velocity_numerical(c).velocity, 0.0);
}

TEST(CollisionHard, ContactAngleNear90Degrees) {
  auto p = thesis::table_2_1(0.1);
  p.contact_angle = wp::core::deg_to_rad(89.99);
  const Collision c(p);
  EXPECT_NEAR(critical_velocity(c) / critical_velocity_viscous_limit(c), 1.0, 2e-2);
  EXPECT_NEAR(critical_velocity_numerical(c).velocity / critical_velocity(c), 1.0, 2e-2);
}

TEST(CollisionHard, RestitutionContinuousThroughCriticalAndTendsToDry) {
  const Collision c(thesis::table_2_1(0.1));
  const double u = critical_velocity(c);
  EXPECT_EQ(wet_restitution(c, u * (1 - 1e-12)), 0.0);
  EXPECT_LT(wet_restitution(c, u * (1 + 1e-8)), 1e-3);
  double prev = 0.0;
  for (double f = 1.0; f < 1e5; f *= 1.5) {  // monotone rise towards e
    const double e1 = wet_restitution(c, f * u);
    EXPECT_GE(e1, prev);
    prev = e1;
  }
  EXPECT_NEAR(wet_restitution(c, 1e6 * u), c.params().restitution, 1e-4);
}

TEST(CollisionHard, RadiusFromOneMicronToTenMillimetres) {
  for (double R : {1e-6, 1e-5, 1e-4, 1e-3, 1e-2}) {
    auto p = thesis::table_2_1(0.1);
    p.radius = R;
    p.film = 1e-2 * R;
    p.roughness = 5e-3 * R;
    const Collision c(p);
    const double u_an = critical_velocity(c), u_num = critical_velocity_numerical(c).velocity;
    EXPECT_TRUE(std::isfinite(u_an) && u_an > 0.0) << R;
    EXPECT_NEAR(u_num / u_an, 1.0, 0.1) << R;
  }
}

// ---- bad input ----

TEST(CollisionInput, TypedErrorsNameParameterValueAndRange) {
  auto expect = [](CollisionParams p, const char* msg) {
    try {
      Collision c(p);
      ADD_FAILURE() << "no throw for " << msg;
    } catch (const wp::core::ParameterError& e) {
      EXPECT_STREQ(e.what(), msg);
    }
  };
  auto p = thesis::table_2_1();
  p.radius = 0.0;
  expect(p, "radius = 0 is outside the allowed range (0, inf)");
  p = thesis::table_2_1();
  p.film = 5e-6;
  expect(p, "film = 5e-06 is outside the allowed range (roughness = 5e-06, inf)");
  p = thesis::table_2_1();
  p.restitution = 0.0;
  expect(p, "restitution = 0 is outside the allowed range (0, 1]");
  p = thesis::table_2_1();
  p.contact_angle = wp::core::pi / 2;
  expect(p, "contact_angle = 1.5707963267948966 is outside the allowed range [0, 1.5707963267948966)");
  p = thesis::table_2_1();
  p.viscosity = std::nan("");
  expect(p, "viscosity = nan is outside the allowed range [0, inf)");
}

// Chapter 3 model: 3-4, 3-5, roughness, critical Stokes/velocity on the grid and exactly, hard cases.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "coker/agglomerate.hpp"
#include "coker/critical_velocity.hpp"
#include "coker/flow_regions.hpp"
#include "coker/gaussian_noise.hpp"
#include "coker/temperature_model.hpp"
#include "collision/energy_model.hpp"
#include "core/error.hpp"
#include "core/tolerance.hpp"

using namespace wp::coker;
using wp::core::ParameterError;
using wp::core::Tolerance;

namespace {
constexpr double um = 1e-6;

CokerModel printed(double temperature_c, double film_um) {
  CokerParams p = thesis::table_3_2(temperature_c, film_um * um);
  p.roughness = thesis::printed_roughness(p.film);
  return CokerModel(p);
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "no throw";
}
}  // namespace

TEST(CokerViscosity, Correlation34AtStatedPoints) {
  // 3.4.1: 2110 mPa.s at 503 C and 1472 at 530 C, t = 0.07
  EXPECT_NEAR(thesis::viscosity_3_4(503.0).at(0.07), 2.11017, 1e-12);
  EXPECT_NEAR(thesis::viscosity_3_4(530.0).at(0.07), 1.47184, 1e-12);
  EXPECT_DOUBLE_EQ(thesis::viscosity_3_4(400.0).at(0.0), 1e-3);
  EXPECT_DOUBLE_EQ(thesis::dry_out_time(530.0), 14.4);
  EXPECT_EQ(message_of([] { thesis::viscosity_3_4(450.0); }),
            "temperature_c = 450 is outside the allowed range {400, 503, 530} (the thesis's correlations)");
}

TEST(CokerThickness, StatedFinalThicknessAndRoughness) {
  const ThicknessCorrelation k(thesis::thickness_3_5());
  // independent evaluation of (h0^0.1534 - 0.4708)^(1/0.1534)
  EXPECT_NEAR(k.thickness(10 * um, 1.0).thickness / um, 0.7298464128949922, 1e-12);
  EXPECT_NEAR(k.thickness(20 * um, 1.0).thickness / um, 2.0042995679759628, 1e-12);
  EXPECT_NEAR(k.thickness(30 * um, 1.0).thickness / um, 3.5431863302171225, 1e-12);
  EXPECT_NEAR(final_roughness(k, 15 * um, 6.5 * um) / um, 7.2, 0.05);
  EXPECT_NEAR(final_roughness(k, 20 * um, 6.5 * um) / um, 7.5, 0.05);
  EXPECT_NEAR(final_roughness(k, 30 * um, 6.5 * um) / um, 8.3, 0.05);
  EXPECT_TRUE(Tolerance({0, 1e-14}).accepts(k.thickness(20 * um, 0.0).thickness, 20 * um));
}

TEST(CokerThickness, InfiniteSlopeAtZeroHasOrderMinus07) {
  // h0 - h(t) ~ C t^0.3: the finite-difference slope grows like t^-0.7 as t -> 0
  const ThicknessCorrelation k(thesis::thickness_3_5());
  const auto slope = [&](double t) { return (20 * um - k.thickness(20 * um, t).thickness) / t; };
  const double ratio = slope(1e-10) / slope(1e-8);
  EXPECT_NEAR(ratio, std::pow(100.0, 0.7), 0.01 * std::pow(100.0, 0.7));
  const Film tiny = k.thickness(20 * um, 1e-300);
  EXPECT_EQ(tiny.state, FilmState::wet);
  EXPECT_TRUE(std::isfinite(tiny.thickness));
  EXPECT_LT(tiny.thickness, 20 * um * (1 + 1e-12));
}

TEST(CokerThickness, NegativeBracketIsExplicitNotNaN) {
  ThicknessCoefficients c = thesis::thickness_3_5();
  c.coefficient = 2.0;  // bracket 10^0.1534 - 2 t^0.3 < 0 for t > 0.325
  const ThicknessCorrelation k(c);
  EXPECT_LT(k.bracket(10 * um, 0.5), 0.0);
  const Film f = k.thickness(10 * um, 0.5);
  EXPECT_EQ(f.state, FilmState::bracket_negative);
  EXPECT_EQ(f.thickness, 0.0);
  CokerParams p;
  p.film = 10 * um;
  p.roughness = 6.5 * um;
  p.thickness = c;
  const CokerModel m(p);
  const CriticalPoint cp = m.at(0.5);
  EXPECT_EQ(cp.state, FilmState::bracket_negative);
  EXPECT_FALSE(cp.sticky());
  EXPECT_EQ(cp.critical_velocity, 0.0);
  EXPECT_EQ(to_string(cp.state), "dry: bracket of 3-5 negative");
  const CurveSummary s = m.exact_summary();  // the root finder crosses into the negative-bracket region safely
  EXPECT_TRUE(s.sticky);
  EXPECT_GT(s.last_sticky_time, 0.0);
  EXPECT_LT(s.last_sticky_time, 0.325);
}

TEST(CokerThickness, LinearTermInsideBreaksStatedYields) {
  const ThicknessCorrelation inside(thesis::thickness_3_5_linear_inside());
  EXPECT_GT(inside.coke_yield(20 * um), 0.12);  // stated: about 10 %
  const ThicknessCorrelation reading(thesis::thickness_3_5());
  EXPECT_NEAR(reading.coke_yield(20 * um), 0.10, 0.005);
}

TEST(CokerThickness, BadCoefficientsNameTheParameter) {
  ThicknessCoefficients c;
  c.exponent = 0.0;
  EXPECT_EQ(message_of([&] { ThicknessCorrelation{c}; }),
            "thickness exponent p = 0 is outside the allowed range (0, 1]");
  c = {};
  c.time_exponent = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message_of([&] { ThicknessCorrelation{c}; }),
            "thickness time exponent q = nan is outside the allowed range (0, 1]");
}

TEST(CokerCritical, ThesisNumbersOnTheGrid) {
  // Independent evaluation (Python, same reading) of the 30 um peaks on the 0.01 grid.
  const CurveSummary s503 = printed(503.0, 30.0).grid_summary(0.01);
  EXPECT_NEAR(s503.peak_velocity, 2.5072535422336975, 1e-9);
  EXPECT_EQ(s503.peak_time, 0.07);  // grid times are i / 100, exactly the printed decimals
  EXPECT_EQ(s503.last_sticky_time, 0.22);
  EXPECT_NEAR(printed(530.0, 30.0).grid_summary(0.01).peak_velocity, 1.7488050979784786, 1e-9);
  EXPECT_NEAR(printed(400.0, 30.0).grid_summary(0.01).peak_velocity, 2.208748062857452, 1e-9);
  const CurveSummary s15 = printed(503.0, 15.0).grid_summary(0.01);
  EXPECT_EQ(s15.peak_time, 0.01);
  EXPECT_EQ(s15.last_sticky_time, 0.02);
}

TEST(CokerCritical, Equals229WithAEqualToFilmAndViscousLimit) {
  const CokerModel m = printed(503.0, 20.0);
  const CriticalPoint cp = m.at(0.03);
  ASSERT_TRUE(cp.sticky());
  // EQUATIONS.md: a = h gives f(h) = sqrt(2)/(1+sqrt(2))^2
  const double s2 = std::sqrt(2.0), a = cp.film, ha = m.roughness();
  const double fa = ha * std::sqrt(ha * ha + a * a) / std::pow(ha + std::sqrt(ha * ha + a * a), 2);
  const double st = (1 + 1 / 0.9) * std::log(s2 / std::pow(1 + s2, 2) / fa);
  EXPECT_NEAR(cp.critical_stokes, st, 1e-12 * st);
  EXPECT_NEAR(cp.bridge_volume, 2 * M_PI * 75e-6 * a * a, 1e-25);  // 3-8
  wp::collision::CollisionParams c;
  c.radius = 75e-6, c.density = 1500, c.viscosity = cp.viscosity, c.surface_tension = 0, c.roughness = ha;
  c.film = cp.film, c.final_separation = wp::collision::FinalSeparation::film;
  c.volume_rule = wp::collision::BridgeVolumeRule::film_cap;  // 3-8 (Chapter 2's default differs)
  const double viscous = wp::collision::critical_velocity_viscous_limit(wp::collision::Collision(c));
  EXPECT_NEAR(cp.critical_velocity, viscous, 1e-12 * viscous);  // 3-3 = k (L0 + L1/e) with L1 = L0
}

TEST(CokerCritical, TimeZeroIsFiniteAndContinuous) {
  const CokerModel m = printed(503.0, 30.0);
  const CriticalPoint c0 = m.at(0.0), ctiny = m.at(1e-300), csmall = m.at(1e-14);
  for (const auto& c : {c0, ctiny, csmall}) {
    EXPECT_TRUE(c.sticky());
    EXPECT_TRUE(std::isfinite(c.critical_velocity));
  }
  EXPECT_NEAR(ctiny.critical_velocity, c0.critical_velocity, 1e-12 * c0.critical_velocity);
  EXPECT_NEAR(csmall.critical_velocity, c0.critical_velocity, 1e-3 * c0.critical_velocity);
}

TEST(CokerCritical, FilmJustAboveRoughnessGoesLinearlyToZero) {
  // St* -> 0 like (h - h_a): the ratio St*/(h - h_a) converges as h -> h_a
  const auto stokes = [](double rel) {
    CokerParams p;
    p.film = 10 * um;
    p.roughness = 10 * um / (1 + rel);
    return CokerModel(p).at(0.0).critical_stokes / (10 * um - *p.roughness);
  };
  const double r1 = stokes(1e-4), r2 = stokes(1e-6), r3 = stokes(1e-8);
  EXPECT_GT(r1, 0.0);
  EXPECT_NEAR(r2, r3, 1e-4 * r3);
  EXPECT_NEAR(r1, r3, 1e-2 * r3);
  CokerParams p;
  p.film = 10 * um;
  p.roughness = 10 * um;
  const CriticalPoint dry = CokerModel(p).at(0.0);
  EXPECT_EQ(dry.state, FilmState::thinner_than_roughness);
  EXPECT_EQ(dry.critical_velocity, 0.0);
  EXPECT_FALSE(CokerModel(p).exact_summary().sticky);
}

TEST(CokerCritical, ExactEndIsTheClosedFormRoot) {
  for (double h0 : {15.0, 20.0, 30.0}) {
    const CokerModel m = printed(503.0, h0);
    const double ha = m.roughness() / um;
    const double closed = std::pow((std::pow(h0, 0.1534) - std::pow(ha, 0.1534)) / 0.4708, 1 / 0.3);
    EXPECT_NEAR(m.sticky_end_time(), closed, 1e-11) << h0;
    EXPECT_FALSE(m.at(closed + 1e-9).sticky());
    EXPECT_TRUE(m.at(closed - 1e-9).sticky());
  }
}

TEST(CokerCritical, ExactPeakBeatsAFineGridAndIsStationary) {
  for (double h0 : {15.0, 20.0, 30.0}) {
    const CokerModel m = printed(530.0, h0);
    const CurveSummary e = m.exact_summary();
    const CurveSummary g = m.grid_summary(1e-4);
    EXPECT_GE(e.peak_velocity, g.peak_velocity) << h0;
    EXPECT_NEAR(e.peak_time, g.peak_time, 1e-4) << h0;
    const double d = 1e-5;
    const double slope = (m.at(e.peak_time + d).critical_velocity - m.at(e.peak_time - d).critical_velocity) / (2 * d);
    EXPECT_LT(std::abs(slope), 1e-3 * e.peak_velocity / e.peak_time) << h0;
  }
}

TEST(CokerCritical, DriedOutAndBadTime) {
  const CokerModel m = printed(503.0, 30.0);
  EXPECT_EQ(m.at(1.5).state, FilmState::dried_out);
  EXPECT_EQ(m.at(1.5).critical_velocity, 0.0);
  EXPECT_EQ(message_of([&] { m.at(-0.1); }), "normalized time = -0.1 is outside the allowed range [0, inf)");
  EXPECT_EQ(message_of([&] { m.grid_curve(0.0); }), "time step = 0 is outside the allowed range (0, 1]");
}

TEST(CokerCritical, ParametersValidatedOnConstruction) {
  CokerParams p;
  p.film = 8e-5;
  EXPECT_EQ(message_of([&] { CokerModel{p}; }), "film = 8e-05 is outside the allowed range (0, 7.5e-05)");
  p = {};
  p.restitution = 0.0;
  EXPECT_EQ(message_of([&] { CokerModel{p}; }), "restitution = 0 is outside the allowed range (0, 1]");
  p = {};
  p.viscosity.slope = -1.0;
  EXPECT_EQ(message_of([&] { CokerModel{p}; }), "viscosity.slope = -1 is outside the allowed range [0, inf)");
}

TEST(CokerTemperature, ThesisAtNodesArrheniusBetweenErrorOutside) {
  const TemperatureModel& tm = thesis_temperature_model();
  EXPECT_EQ(tm.at(503.0).source, ViscositySource::thesis_correlation);
  EXPECT_DOUBLE_EQ(tm.at(503.0).viscosity.slope, 30.131);
  EXPECT_EQ(tm.at(450.0).source, ViscositySource::fitted_arrhenius);
  EXPECT_EQ(tm.at(400.0).source, ViscositySource::thesis_correlation);
  EXPECT_EQ(message_of([&] { tm.at(530.5); }),
            "temperature_c = 530.5 is outside the allowed range [400, 530] C (the thesis's data; extrapolation must be "
            "requested)");
  EXPECT_EQ(tm.at(600.0, true).source, ViscositySource::extrapolated_arrhenius);
  // The dry-out law reproduces the three stated times to their printed precision.
  EXPECT_NEAR(tm.arrhenius(400.0).dry_out_time, 240.0, 5.0);
  EXPECT_NEAR(tm.arrhenius(503.0).dry_out_time, 24.0, 0.5);
  EXPECT_NEAR(tm.arrhenius(530.0).dry_out_time, 14.4, 0.05);
}

TEST(CokerAgglomerate, Section342Numbers) {
  const Agglomerate a = max_agglomerate(75e-6, 2.50, 0.5);
  EXPECT_TRUE(a.grows);
  EXPECT_NEAR(a.radius, 375e-6, 1e-15);
  EXPECT_NEAR(a.particles, 62.5, 1e-9);
  EXPECT_NEAR(max_agglomerate(75e-6, 1.75, 0.2).particles, 0.5 * std::pow(8.75, 3), 1e-9);
  const Agglomerate none = max_agglomerate(75e-6, 0.4, 0.5);
  EXPECT_FALSE(none.grows);
  EXPECT_EQ(none.particles, 1.0);
  EXPECT_EQ(none.radius, 75e-6);
  EXPECT_EQ(message_of([] { max_agglomerate(75e-6, 2.5, 0.5, 1.0); }),
            "porosity = 1 is outside the allowed range [0, 1)");
}

TEST(CokerRegions, Table31) {
  EXPECT_EQ(region_for_velocity(1.6), FlowRegion::jet);
  EXPECT_EQ(region_for_velocity(1.5), FlowRegion::intermediate);
  EXPECT_EQ(region_for_velocity(0.3), FlowRegion::well_mixed);
  EXPECT_EQ(region_for_velocity(0.2), FlowRegion::well_mixed);
  EXPECT_FALSE(region_for_velocity(0.19).has_value());
  EXPECT_EQ(collision_outcome(2.5, 0.5), Outcome::coalesce);
  EXPECT_EQ(collision_outcome(0.4, 0.5), Outcome::rebound);
  // 3.2.1: 0.2 -> 0.0057, 1.5 -> 0.318 m2/s2 (printed digits)
  EXPECT_NEAR(granular_temperature(0.2), 0.0057, 0.00005);
  EXPECT_NEAR(granular_temperature(1.5), 0.318, 0.0005);
  EXPECT_DOUBLE_EQ(granular_temperature(3.0) / granular_temperature(1.5), 4.0);
}

TEST(CokerNoise, DeterministicAndStandardNormal) {
  GaussianNoise a(7), b(7);
  double sum = 0, sum2 = 0;
  constexpr int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = a.next();
    ASSERT_EQ(x, b.next());
    sum += x, sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 4.0 / std::sqrt(n));         // 4 sigma of the mean
  EXPECT_NEAR(sum2 / n, 1.0, 4.0 * std::sqrt(2.0 / n));  // 4 sigma of the variance
}

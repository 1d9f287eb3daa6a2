// The parameter-validation mechanism and the tolerance rule, tested once for every model.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/tolerance.hpp"
#include "core/validate.hpp"

using namespace wp::core;

TEST(Validate, MessageNamesParameterValueAndRange) {
  try {
    require_range("restitution", 1.5, 0.0, 1.0, true, false);
    FAIL() << "no throw";
  } catch (const ParameterError& e) {
    EXPECT_STREQ(e.what(), "restitution = 1.5 is outside the allowed range (0, 1]");
    EXPECT_EQ(e.parameter(), "restitution");
    EXPECT_EQ(e.value(), "1.5");
    EXPECT_EQ(e.allowed(), "(0, 1]");
  }
}

TEST(Validate, NanIsRejectedEverywhere) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(require_positive("radius", nan), ParameterError);
  EXPECT_THROW(require_non_negative("x", nan), ParameterError);
  EXPECT_THROW(require_finite("x", nan), ParameterError);
  EXPECT_THROW(require_greater("film", nan, "roughness", 1e-6), ParameterError);
}

TEST(Validate, OpenAndClosedBounds) {
  EXPECT_NO_THROW(require_range("e", 1.0, 0.0, 1.0, true, false));
  EXPECT_THROW(require_range("e", 0.0, 0.0, 1.0, true, false), ParameterError);
  EXPECT_THROW(require_positive("radius", 0.0), ParameterError);
  EXPECT_NO_THROW(require_non_negative("viscosity", 0.0));
  try {
    require_positive("radius", -1e-3);
  } catch (const ParameterError& e) {
    EXPECT_STREQ(e.what(), "radius = -0.001 is outside the allowed range (0, inf)");
  }
  try {
    require_greater("film", 4e-6, "roughness", 5e-6);
  } catch (const ParameterError& e) {
    EXPECT_STREQ(e.what(), "film = 4e-06 is outside the allowed range (roughness = 5e-06, inf)");
  }
}

TEST(Tolerance, CombinedRule) {
  const Tolerance t{1e-12, 1e-3};
  EXPECT_TRUE(t.accepts(1.0, 1.0009));
  EXPECT_FALSE(t.accepts(1.0, 1.0011));
  EXPECT_TRUE(t.accepts(0.0, 1e-13));
  EXPECT_FALSE(t.accepts(std::nan(""), 1.0));
}

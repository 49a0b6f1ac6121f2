// Brent's search against minima known in closed form: a parabola (one
// parabolic step), a smooth function that is not one, a kink (the golden
// steps), a minimum on the bracket's end and a bracket partly not
// admissible. Golden section alone needs ln(2·400)/ln(1/0.618) = 14 steps
// to a 400th of the bracket's half-width; a smooth minimum must take fewer.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/bracketed_minimum.hpp"

using undertow::diagnose::bracketed_minimum;

TEST(BracketedMinimum, AParabolaIsFoundInAFewSteps) {
    int calls = 0;
    auto f = [&](double x) { return ++calls, 2.0 + 3.0 * (x - 0.3) * (x - 0.3); };
    const auto m = bracketed_minimum(f, -1.0, 1.0, 0.0, 2.0 + 3.0 * 0.09, 1e-3);
    EXPECT_NEAR(m.x, 0.3, 1e-3);
    EXPECT_NEAR(m.f, 2.0, 1e-5);
    EXPECT_EQ(m.evaluations, calls);
    EXPECT_LE(m.evaluations, 5);
}

TEST(BracketedMinimum, ASmoothMinimumTakesFewerStepsThanGoldenSection) {
    // d/dx: 3 sinh(3(x - 0.37)) + 0.6 (x - 0.37)^2 vanishes at 0.37 alone here.
    auto f = [](double x) {
        const double d = x - 0.37;
        return std::cosh(3 * d) + 0.2 * d * d * d;
    };
    const double step = 0.5, resolution = step / 400;
    const auto m = bracketed_minimum(f, 0.5 - step, 0.5 + step, 0.5, f(0.5), resolution);
    EXPECT_NEAR(m.x, 0.37, resolution);
    EXPECT_LE(m.evaluations, 8);
}

TEST(BracketedMinimum, AKinkIsFoundByTheGoldenSteps) {
    auto f = [](double x) { return std::fabs(x - 0.41); };
    const auto m = bracketed_minimum(f, 0.0, 1.0, 0.9, f(0.9), 1e-4);
    EXPECT_NEAR(m.x, 0.41, 3e-4);
    EXPECT_LE(m.evaluations, 20);
}

TEST(BracketedMinimum, AMinimumOnTheEndOfTheBracketIsApproached) {
    auto f = [](double x) { return x; };
    const auto m = bracketed_minimum(f, 0.0, 1.0, 0.5, 0.5, 1e-3);
    EXPECT_GE(m.x, 0.0);
    EXPECT_LT(m.x, 4e-3);
}

TEST(BracketedMinimum, PointsThatAreNotAdmissibleAreNeverTheAnswer) {
    // Infinite (not admissible) left of 0.2 and NaN right of 0.8: the
    // minimum of (x - 0.25)^2 in between, and a start that stays when
    // nothing else is admissible.
    auto f = [](double x) {
        if (x < 0.2) return std::numeric_limits<double>::infinity();
        if (x > 0.8) return std::numeric_limits<double>::quiet_NaN();
        return (x - 0.25) * (x - 0.25);
    };
    const auto m = bracketed_minimum(f, -1.0, 1.0, 0.6, f(0.6), 1e-4);
    EXPECT_NEAR(m.x, 0.25, 1e-3);
    EXPECT_TRUE(std::isfinite(m.f));
    auto only_start = [](double x) {
        return x == 0.5 ? 1.0 : std::numeric_limits<double>::infinity();
    };
    const auto s = bracketed_minimum(only_start, 0.0, 1.0, 0.5, 1.0, 1e-3);
    EXPECT_EQ(s.x, 0.5);
    EXPECT_EQ(s.f, 1.0);
}

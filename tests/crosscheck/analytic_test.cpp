// SPDX-License-Identifier: MIT
// The analytic oracle against hand values (F2, linear drag, the bounce sequence) and the expression parser.
#include <gtest/gtest.h>

#include <cmath>

#include "crosscheck/oracle/analytic_engine.h"
#include "crosscheck/scene/expr.h"

namespace pba::crosscheck {
namespace {
constexpr double kG = 9.81;

// Oracle: F2 by hand: x(2) = x0 + v0·2 + ½ g·4.
TEST(Analytic, FreeMotionF2ByHand) {
  Vec3 x, v;
  freeMotion(Vec3(1, 2, 3), Vec3(5, 10, 0), Vec3(0, -kG, 0), 0.0, 1.0, 2.0, &x, &v);
  EXPECT_NEAR((x - Vec3(11.0, 22.0 - 2.0 * kG, 3.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((v - Vec3(5.0, 10.0 - 2.0 * kG, 0.0)).norm(), 0.0, 1e-12);
}

// Oracle: with drag k and g = 0, v = v0 e^{-kt/m} and x = x0 + v0 m/k (1 - e^{-kt/m}); terminal speed m g / k.
TEST(Analytic, LinearDragByHand) {
  Vec3 x, v;
  freeMotion(Vec3::Zero(), Vec3(10, 0, 0), Vec3::Zero(), 0.5, 1.0, 2.0, &x, &v);
  EXPECT_NEAR(v.x(), 10.0 * std::exp(-1.0), 1e-12);
  EXPECT_NEAR(x.x(), 20.0 * (1.0 - std::exp(-1.0)), 1e-12);
  freeMotion(Vec3::Zero(), Vec3::Zero(), Vec3(0, -kG, 0), 0.5, 1.0, 100.0, &x, &v);
  EXPECT_NEAR(v.y(), -kG / 0.5, 1e-9);  // 100 s = 50 time constants
}

// Oracle: a drop from h0 = 10 m: t0 = √(2h0/g) = 1.42784 s, apex_k = ε^(2k) h0, t_rest = t0 (1 + 2ε/(1−ε)).
TEST(Analytic, BounceSequenceByHand) {
  const double h0 = 10.0, e = 0.5, t0 = std::sqrt(2.0 * h0 / kG);
  const BounceSequence b = BounceSequence::build(h0, 0.0, -kG, e, 100.0);
  ASSERT_GE(b.impactTimes.size(), 5u);
  EXPECT_NEAR(b.impactTimes[0], 1.42784, 1e-5);
  EXPECT_NEAR(b.impactTimes[1], t0 + 2.0 * e * t0, 1e-12);
  EXPECT_NEAR(b.restTime, t0 * (1.0 + 2.0 * e / (1.0 - e)), 1e-9);
  EXPECT_NEAR(b.restTime, 4.28352937, 1e-8);
  double s, u;
  b.at(b.impactTimes[0] + e * t0, &s, &u);  // top of the first rebound
  EXPECT_NEAR(s, e * e * h0, 1e-9);
  EXPECT_NEAR(u, 0.0, 1e-9);
  b.at(b.restTime + 1.0, &s, &u);
  EXPECT_EQ(s, 0.0);
}

// Oracle: ε = 1 never rests and every apex is h0.
TEST(Analytic, ElasticBounceNeverRests) {
  const BounceSequence b = BounceSequence::build(10.0, 0.0, -kG, 1.0, 15.0);
  EXPECT_LT(b.restTime, 0.0);
  EXPECT_EQ(b.impactTimes.size(), 5u);  // impacts at 1.43, 4.28, 7.14, 10.0, 12.85 s
}

// Oracle: hand evaluation; precedence, right-associative power, functions; errors name the column.
TEST(Expr, EvaluatesAndReportsColumn) {
  const Expr e = Expr::parse("v_impact * dt + 2^3^0 * 0.002 - -1");
  EXPECT_NEAR(e.eval({{"v_impact", 14.0}, {"dt", 0.001}}), 0.014 + 0.004 + 1.0, 1e-15);
  EXPECT_EQ(e.variables(), (std::vector<std::string>{"dt", "v_impact"}));
  EXPECT_NEAR(Expr::parse("sqrt(2 * g * h0) + max(1, 3) + log(1)").eval({{"g", 9.81}, {"h0", 10}}),
              std::sqrt(196.2) + 3.0, 1e-12);
  try {
    Expr::parse("dt * * 2");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& err) {
    EXPECT_NE(std::string(err.what()).find("column 6"), std::string::npos) << err.what();
  }
  EXPECT_THROW(Expr::parse("foo(1)"), std::invalid_argument);
  EXPECT_THROW(Expr::parse("dt").eval({}), std::invalid_argument);
}

// Oracle: the parser's stated bounds (found by fuzzing: 10^4 nested parentheses overflowed the stack).
TEST(Expr, NestingAndLengthAreBounded) {
  const auto nested = [](int n, const std::string& open, const std::string& close) {
    std::string s;
    for (int i = 0; i < n; ++i) s += open;
    s += "1";
    for (int i = 0; i < n; ++i) s += close;
    return s;
  };
  EXPECT_EQ(Expr::parse(nested(99, "(", ")")).eval({}), 1.0);
  EXPECT_EQ(Expr::parse(nested(98, "-", "")).eval({}), 1.0);
  for (const std::string& deep : {nested(101, "(", ")"), nested(101, "-", "")}) {
    try {
      Expr::parse(deep);
      FAIL() << "parsed " << deep.size() << " characters nested 101 deep";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("nested more than 100 levels deep"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(Expr::parse(std::string(1001, '1')), std::invalid_argument);
  EXPECT_EQ(Expr::parse(std::string(1000, '0')).eval({}), 0.0);
}
}  // namespace
}  // namespace pba::crosscheck

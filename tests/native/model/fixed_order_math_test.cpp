// fixed_order_math.h (internal to the core) against the C library.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "model/fixed_order_math.h"

#include <string>

namespace motionseg::detail {
namespace {

constexpr double kPiForTests = 3.14159265358979323846;

TEST(FixedAtan2, AgreesWithTheCLibraryToAFewUnitsInTheLastPlace) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), scale(-8, 8);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double a = angle(random), r = std::exp2(scale(random));
    const double y = r * std::sin(a), x = r * std::cos(a);
    const double expected = std::atan2(y, x);
    const double error = std::abs(fixedAtan2(y, x) - expected);
    worst = std::max(worst, error / std::max(std::abs(expected), 1e-300) / std::numeric_limits<double>::epsilon());
  }
  EXPECT_LT(worst, 4.0) << "worst relative error in units of epsilon";
}

TEST(FixedSinCos, AgreesWithTheCLibraryWithinAnUlpOrSo) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> angle(-100, 100);
  for (int i = 0; i < 200000; ++i) {
    const double x = angle(random);
    double s, c;
    fixedSinCos(x, s, c);
    ASSERT_NEAR(s, std::sin(x), 4e-16) << x;
    ASSERT_NEAR(c, std::cos(x), 4e-16) << x;
  }
}

TEST(FixedExp, AgreesWithTheCLibraryToAFewUnitsInTheLastPlace) {
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> argument(-700, 700), small(-40, 0);
  double worst = 0;
  for (int i = 0; i < 400000; ++i) {
    const double x = i % 2 ? argument(random) : small(random);
    const double expected = std::exp(x);
    worst = std::max(worst, std::abs(fixedExp(x) - expected) / expected / std::numeric_limits<double>::epsilon());
  }
  EXPECT_LT(worst, 4.0) << "worst relative error in units of epsilon";
  EXPECT_EQ(fixedExp(0.0), 1.0);
  EXPECT_EQ(fixedExp(-1000.0), 0.0);
  EXPECT_TRUE(std::isinf(fixedExp(710.0)));
  EXPECT_TRUE(std::isnan(fixedExp(std::nan(""))));
  EXPECT_NEAR(fixedExp(-744.0), std::exp(-744.0), 1e-323);  // subnormal results
}

TEST(FixedExpFloat, AgreesWithTheCLibraryToAFewUnitsInTheLastPlace) {
  // The frame kernel's range: exp(-d^2 / (2 sigma^2)) clamped at -87.
  std::mt19937_64 random(11);
  std::uniform_real_distribution<float> argument(-87.0f, 0.0f);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const float x = i < 1000 ? -0.001f * float(i) : argument(random);  // near 0 too
    const double expected = std::exp(double(x));
    worst = std::max(worst, std::abs(fixedExpFloat(x) - expected) / expected / std::numeric_limits<float>::epsilon());
  }
  EXPECT_LT(worst, 4.0) << "units in the last place";
  EXPECT_EQ(fixedExpFloat(0.0f), 1.0f);
  EXPECT_GT(fixedExpFloat(-87.0f), 0.0f);
}

TEST(FixedLog, AgreesWithTheCLibraryToAFewUnitsInTheLastPlace) {
  std::mt19937_64 random(6);
  std::uniform_real_distribution<double> exponent(-300, 300);
  double worst = 0;
  for (int i = 0; i < 400000; ++i) {
    const double x = std::pow(10.0, exponent(random));
    const double expected = std::log(x);
    worst = std::max(worst, std::abs(fixedLog(x) - expected) / std::max(std::abs(expected), 1e-300) /
                                std::numeric_limits<double>::epsilon());
  }
  EXPECT_LT(worst, 4.0) << "worst relative error in units of epsilon";
  // Near 1, where log is small, the absolute error is what counts.
  for (double x : {1.0, 1 + 1e-12, 1 - 1e-12, 0.999, 1.001, 0.7071067811865476, 1.414213562373095})
    EXPECT_NEAR(fixedLog(x), std::log(x),
                4 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(std::log(x))))
        << x;
  EXPECT_EQ(fixedLog(1.0), 0.0);
  EXPECT_TRUE(std::isinf(fixedLog(0.0)) && fixedLog(0.0) < 0);
  EXPECT_TRUE(std::isnan(fixedLog(-1.0)));
  EXPECT_NEAR(fixedLog(1e-3), std::log(1e-3), 1e-15);  // CFSFDP's weight floor
}

TEST(FixedAtan2, HandlesAxesSignsAndSpecialValues) {
  const double inf = std::numeric_limits<double>::infinity();
  for (double y : {0.0, -0.0, 1.0, -1.0, 1e-300, -3.5, inf, -inf})
    for (double x : {0.0, -0.0, 1.0, -1.0, 1e-300, -2.0, inf, -inf}) {
      const double expected = std::atan2(y, x), got = fixedAtan2(y, x);
      EXPECT_NEAR(got, expected, 4e-16 * std::max(1.0, std::abs(expected))) << y << " " << x;
      EXPECT_EQ(std::signbit(got), std::signbit(expected)) << y << " " << x;
    }
  EXPECT_TRUE(std::isnan(fixedAtan2(std::nan(""), 1.0)));
  EXPECT_TRUE(std::isnan(fixedAtan2(1.0, std::nan(""))));
  // The reduction's seams (t = tan(k pi/24) for odd k) meet without a step.
  for (double t : {0.13165249758739585, 0.41421356237309503, 0.76732698797895998})
    for (double d : {-1e-16, 0.0, 1e-16})
      EXPECT_NEAR(fixedAtan2(t + d, 1.0), std::atan2(t + d, 1.0), 4 * std::numeric_limits<double>::epsilon() * t);
}

// The same rotation, q or -q.
double rotationDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}

TEST(FixedEulerAngles, RecomposesEveryOrderIncludingTheGimbal) {
  std::mt19937_64 random(7);
  std::normal_distribution<double> normal;
  const int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& o : orders) {
    SCOPED_TRACE(std::to_string(o[0]) + std::to_string(o[1]) + std::to_string(o[2]));
    auto compose = [&](const Eigen::Vector3d& a) {
      return fixedProduct(fixedProduct(fixedAxisRotation(o[0], a[0]), fixedAxisRotation(o[1], a[1])),
                          fixedAxisRotation(o[2], a[2]));
    };
    for (int n = 0; n < 2000; ++n) {
      const Eigen::Quaterniond q =
          Eigen::Quaterniond(normal(random), normal(random), normal(random), normal(random)).normalized();
      const Eigen::Vector3d a = fixedEulerAngles(q, o[0], o[1], o[2]);
      ASSERT_LE(std::abs(a[1]), kPiForTests / 2 + 1e-15);
      ASSERT_LT(rotationDistance(compose(a), q), 1e-13) << n;
    }
    // Exactly at the gimbal: the middle angle is +-90 degrees and the last is set to 0.
    for (double middle : {kPiForTests / 2, -kPiForTests / 2}) {
      const Eigen::Quaterniond q = compose(Eigen::Vector3d(0.3, middle, -0.2));
      const Eigen::Vector3d a = fixedEulerAngles(q, o[0], o[1], o[2]);
      EXPECT_EQ(a[2], 0.0);
      EXPECT_LT(rotationDistance(compose(a), q), 1e-7);
    }
  }
}

}  // namespace
}  // namespace motionseg::detail

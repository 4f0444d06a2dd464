// Internal to the core: quaternion arithmetic written out with a fixed order of IEEE operations,
// and sine/cosine, atan2, exp and log built only from +, -, *, / (and sqrt and scaling by powers
// of two, which IEEE also rounds exactly).
//
// Why: the native build and the WebAssembly build must give the same bits. Eigen picks SSE
// kernels natively (its double quaternion product groups the terms differently from its
// scalar code, which is what WebAssembly gets), and glibc's and musl's sin/cos differ in the
// last bit for some arguments. Basic IEEE operations in a fixed order (with no FMA
// contraction, see CMakeLists.txt) are the same everywhere.
#pragma once
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace motionseg::detail {

// sin and cos of x (radians), within about 1 ulp for |x| up to ~1e5 and deterministic for
// any finite x. Cody-Waite reduction by pi/2, then minimax polynomials on [-pi/4, pi/4]
// (coefficients as published with fdlibm, Sun Microsystems 1993).
inline void fixedSinCos(double x, double& sine, double& cosine) {
  // Beyond ~1e5 the reduction below loses every bit (k * kPiOver2Hi is no longer exact) and
  // beyond ~1e40 r * r overflows, so 1e300 degrees gave a NaN quaternion. fmod is exact (the
  // same bits everywhere); inputs up to 1e5 are unchanged.
  if (std::abs(x) > 1e5) x = std::fmod(x, 6.28318530717958647692);
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPiOver2Hi = 1.57079632673412561417e+00;  // first 33 bits of pi/2
  constexpr double kPiOver2Lo = 6.07710050650619224932e-11;  // pi/2 - kPiOver2Hi
  const double k = std::nearbyint(x * kTwoOverPi);           // exact, rounding mode is to-nearest
  const double r = (x - k * kPiOver2Hi) - k * kPiOver2Lo;
  const double z = r * r;
  const double s = r + r * z *
                           (-1.66666666666666324348e-01 +
                            z * (8.33333333332248946124e-03 +
                                 z * (-1.98412698298579493134e-04 +
                                      z * (2.75573137070700676789e-06 +
                                           z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
  const double c = 1.0 - 0.5 * z +
                   z * z *
                       (4.16666666666666019037e-02 +
                        z * (-1.38888888888741095749e-03 +
                             z * (2.48015872894767294178e-05 +
                                  z * (-2.75573143513906633035e-07 +
                                       z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
  // Quadrant: k mod 4, computed on the double so huge k cannot overflow an integer.
  const double quadrant = k - 4.0 * std::floor(k * 0.25);
  if (quadrant == 0.0)
    sine = s, cosine = c;
  else if (quadrant == 1.0)
    sine = c, cosine = -s;
  else if (quadrant == 2.0)
    sine = -s, cosine = -c;
  else
    sine = -c, cosine = s;
}

// 1/(2n + 1), n = 0..12, each the double nearest the exact fraction: the series of atan and atanh.
inline constexpr double kInverseOdd[13] = {1.0,
                                           0.3333333333333333,
                                           0.2,
                                           0.14285714285714285,
                                           0.1111111111111111,
                                           0.09090909090909091,
                                           0.07692307692307693,
                                           0.06666666666666667,
                                           0.058823529411764705,
                                           0.05263157894736842,
                                           0.047619047619047616,
                                           0.043478260869565216,
                                           0.04};

// std::atan2(y, x), the same bits natively and in WebAssembly (the features' rotation angles,
// the BVH writer's Euler angles). (With std::atan2 CMU 86_01's clips differed in dozens of values: AMC angles,
// given to 6 decimals, often sit on the boundary of the writer's 4-decimal rounding, where one
// last bit decides.) Accuracy: a few units in the last place (tests/native/fixed_order_math_test.cpp).
// Method: t = min/max in [0, 1]; atan(t) = k*pi/12 + atan((t - c) / (1 + t c)) with
// c = tan(k*pi/12), k the nearest of 0..3, so the residual u has |u| <= tan(pi/24) ~ 0.132;
// atan(u) = u (1 - u^2/3 + u^4/5 - ...) to 12 terms (the 13th is below 1e-21 of u); then the
// octant and quadrant are restored.
inline double fixedAtan2(double y, double x) {
  constexpr double kPi = 3.14159265358979323846;
  if (std::isnan(x) || std::isnan(y)) return x + y;
  const double ax = std::abs(x), ay = std::abs(y);
  if (std::isinf(ax) && std::isinf(ay)) return std::copysign(std::signbit(x) ? 3 * kPi / 4 : kPi / 4, y);
  if (!(ax > 0) && !(ay > 0)) return std::signbit(x) ? std::copysign(kPi, y) : std::copysign(0.0, y);
  const double t = std::min(ax, ay) / std::max(ax, ay);
  static const double kTan[4] = {0.0, 0.26794919243112270, 0.57735026918962576, 1.0};  // tan(k pi/12)
  const int k = t < 0.13165249758739585 ? 0 : t < 0.41421356237309503 ? 1 : t < 0.76732698797895998 ? 2 : 3;
  const double u = (t - kTan[k]) / (1.0 + t * kTan[k]);
  const double u2 = u * u;
  double series = -kInverseOdd[11];
  for (int n = 10; n >= 0; --n) series = (n % 2 ? -kInverseOdd[n] : kInverseOdd[n]) + u2 * series;
  double angle = k * (kPi / 12) + u * series;
  if (ay > ax) angle = kPi / 2 - angle;
  if (std::signbit(x)) angle = kPi - angle;
  return std::signbit(y) ? -angle : angle;
}

// std::exp(x) for |x| <= 708 (normal results only), with no branch and no library call, so that
// loops over it vectorise. The same bits natively and in WebAssembly: glibc's and musl's exp
// differ in the last bit for about 0.07 % of arguments (measured on a million in [-40, 0]), and
// CFSFDP's densities (Eq. 2) and the Gaussian frame kernel (Eq. 9) are sums of exps. Accuracy: a
// few units in the last place (tests/native/fixed_order_math_test.cpp).
// Method: x = k ln2 + r with |r| <= ln2/2 (Cody-Waite, ln2 split in two), exp(r) by its Taylor
// series to r^14/14! (the next term is below 2e-18 of the sum), times 2^k built from its bits.
// k is rounded by adding 1.5 * 2^52, which leaves it, in two's complement, in the low bits.
inline double fixedExpNormal(double x) {
  constexpr double kInverseLn2 = 1.44269504088896338700e+00;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // first 32 bits of ln 2
  constexpr double kLn2Lo = 1.90821492927058770002e-10;  // ln 2 - kLn2Hi
  constexpr double kRoundingShift = 6755399441055744.0;  // 1.5 * 2^52
  const double shifted = x * kInverseLn2 + kRoundingShift;
  const double k = shifted - kRoundingShift;  // nearest integer to x / ln2
  const double r = (x - k * kLn2Hi) - k * kLn2Lo;
  // Horner on 1/n!, n = 14 down to 0 (each the double nearest the exact fraction), written out:
  // a loop here would be an inner loop, and compilers vectorise only the innermost one.
  double series = 1.1470745597729725e-11;
  series = 1.6059043836821613e-10 + r * series;
  series = 2.08767569878681e-09 + r * series;
  series = 2.505210838544172e-08 + r * series;
  series = 2.755731922398589e-07 + r * series;
  series = 2.7557319223985893e-06 + r * series;
  series = 2.48015873015873e-05 + r * series;
  series = 0.0001984126984126984 + r * series;
  series = 0.001388888888888889 + r * series;
  series = 0.008333333333333333 + r * series;
  series = 0.041666666666666664 + r * series;
  series = 0.16666666666666666 + r * series;
  series = 0.5 + r * series;
  series = 1.0 + r * series;
  series = 1.0 + r * series;
  std::uint64_t bits;
  std::memcpy(&bits, &shifted, sizeof bits);
  const std::uint64_t powerBits = (bits + 1023) << 52;  // exponent field k + 1023, mantissa 0
  double power;
  std::memcpy(&power, &powerBits, sizeof power);
  return series * power;
}

// exp(x) in float for x in [-87, 0] (a normal result), branch-free so that loops over it
// vectorise: fixedExpNormal's method at float's width, the Taylor series to r^7/7! (the next term
// is below 6e-9 of the sum, a tenth of a float's unit). For the frame kernel on demand (dtak.cpp),
// which is float anyway: in WebAssembly a float lane is twice as wide as a double's.
inline float fixedExpFloat(float x) {
  constexpr float kInverseLn2 = 1.44269504f;
  constexpr float kLn2Hi = 0.693145751953125f;   // 15 significant bits: k * kLn2Hi is exact
  constexpr float kLn2Lo = 1.42860677e-06f;      // ln 2 - kLn2Hi
  constexpr float kRoundingShift = 12582912.0f;  // 1.5 * 2^23
  const float shifted = x * kInverseLn2 + kRoundingShift;
  const float k = shifted - kRoundingShift;  // nearest integer to x / ln2
  const float r = (x - k * kLn2Hi) - k * kLn2Lo;
  float series = 1.0f / 5040;
  series = 1.0f / 720 + r * series;
  series = 1.0f / 120 + r * series;
  series = 1.0f / 24 + r * series;
  series = 1.0f / 6 + r * series;
  series = 0.5f + r * series;
  series = 1.0f + r * series;
  series = 1.0f + r * series;
  std::uint32_t bits;
  std::memcpy(&bits, &shifted, sizeof bits);
  const std::uint32_t powerBits = (bits + 127) << 23;  // exponent field k + 127, mantissa 0
  float power;
  std::memcpy(&power, &powerBits, sizeof power);
  return series * power;
}

// std::exp(x) for any x: fixedExpNormal where the result is normal, else 0, a subnormal (by
// exact scaling), infinity or NaN.
inline double fixedExp(double x) {
  if (x >= -708.0 && x <= 708.0) return fixedExpNormal(x);
  if (std::isnan(x)) return x;
  if (x > 709.782712893384) return HUGE_VAL;
  if (x < -745.2) return 0.0;
  return std::ldexp(fixedExpNormal(x > 0 ? x - 64 * 0.69314718055994530942 : x + 64 * 0.69314718055994530942),
                    x > 0 ? 64 : -64);
}

// std::log(x), the same bits natively and in WebAssembly (glibc and musl differ for about
// 0.01 % of arguments; Eq. 7 compares log weights). Accuracy: a few units in the last place.
// Method: x = m 2^e with m in [sqrt(1/2), sqrt(2)); log m = 2 atanh(s), s = (m - 1) / (m + 1),
// |s| <= 0.172, by its series to s^25/25; then e ln2 + log m.
inline double fixedLog(double x) {
  if (std::isnan(x) || x < 0) return std::nan("");
  if (x == 0) return -HUGE_VAL;
  if (std::isinf(x)) return x;
  int e = 0;
  double m = std::frexp(x, &e);  // m in [0.5, 1)
  if (m < 0.70710678118654752440) {
    m *= 2;
    --e;
  }
  const double s = (m - 1) / (m + 1), s2 = s * s;
  double series = kInverseOdd[12];
  for (int n = 11; n >= 0; --n) series = kInverseOdd[n] + s2 * series;
  constexpr double kLn2Hi = 6.93147180369123816490e-01, kLn2Lo = 1.90821492927058770002e-10;
  return e * kLn2Hi + (e * kLn2Lo + 2 * s * series);
}

// Rotation by `radians` about the x (0), y (1) or z (2) axis.
inline Eigen::Quaterniond fixedAxisRotation(int axis, double radians) {
  double s, c;
  fixedSinCos(0.5 * radians, s, c);
  Eigen::Quaterniond q(c, 0.0, 0.0, 0.0);
  q.coeffs()[axis] = s;  // coeffs() is (x, y, z, w)
  return q;
}

// a * b (apply b, then a).
inline Eigen::Quaterniond fixedProduct(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return Eigen::Quaterniond(a.w() * b.w() - a.x() * b.x() - a.y() * b.y() - a.z() * b.z(),
                            a.w() * b.x() + a.x() * b.w() + a.y() * b.z() - a.z() * b.y(),
                            a.w() * b.y() + a.y() * b.w() + a.z() * b.x() - a.x() * b.z(),
                            a.w() * b.z() + a.z() * b.w() + a.x() * b.y() - a.y() * b.x());
}

inline Eigen::Quaterniond fixedNormalized(const Eigen::Quaterniond& q) {
  const double n = std::sqrt(q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  return Eigen::Quaterniond(q.w() / n, q.x() / n, q.y() / n, q.z() / n);
}

// q v q^-1 for a unit q: v + 2w (u x v) + 2 u x (u x v), u = q's vector part.
inline Eigen::Vector3d fixedRotate(const Eigen::Quaterniond& q, const Eigen::Vector3d& v) {
  const double tx = 2.0 * (q.y() * v.z() - q.z() * v.y());
  const double ty = 2.0 * (q.z() * v.x() - q.x() * v.z());
  const double tz = 2.0 * (q.x() * v.y() - q.y() * v.x());
  return Eigen::Vector3d(v.x() + q.w() * tx + (q.y() * tz - q.z() * ty), v.y() + q.w() * ty + (q.z() * tx - q.x() * tz),
                         v.z() + q.w() * tz + (q.x() * ty - q.y() * tx));
}

// Euler angles (radians) of a rotation about three distinct axes i, j, k (0 = x, 1 = y, 2 = z):
// (a, b, c) with q = R_i(a) * R_j(b) * R_k(c), b within [-pi/2, pi/2]. Away from the gimbal
// (cos b > 0) a comes from column k of the matrix and c from row i; at b = +-pi/2 only a +- c
// is defined, so c is 0 and a comes from column j, which stays exact there. b uses atan2
// rather than asin so it keeps full precision next to +-pi/2.
inline Eigen::Vector3d fixedEulerAngles(const Eigen::Quaterniond& q, int i, int j, int k) {
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  // +1 when (i, j, k) is a cyclic order of (x, y, z), -1 otherwise.
  const double s = (j - i + 3) % 3 == 1 ? 1.0 : -1.0;
  const double cosB = std::sqrt(r(k, k) * r(k, k) + r(j, k) * r(j, k));
  const double b = fixedAtan2(s * r(i, k), cosB);
  if (cosB > 1e-12) return Eigen::Vector3d(fixedAtan2(-s * r(j, k), r(k, k)), b, fixedAtan2(-s * r(i, j), r(i, i)));
  return Eigen::Vector3d(fixedAtan2(s * r(k, j), r(j, j)), b, 0.0);
}

inline double fixedNorm(const Eigen::Vector3d& v) { return std::sqrt(v.x() * v.x() + v.y() * v.y() + v.z() * v.z()); }

inline Eigen::Vector3d fixedAdd(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return Eigen::Vector3d(a.x() + b.x(), a.y() + b.y(), a.z() + b.z());
}

}  // namespace motionseg::detail

// The loaders' number parsing and line scanning (wasm/src/text_scan.h): the fast paths must
// give exactly what strtod gives, and the noexcept functions must handle every input without
// throwing (they run under noexcept, where a throw would terminate).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

#include "io/text_scan.h"

using motionseg::detail::LineScanner;
using motionseg::detail::parseDouble;
using motionseg::detail::parseInteger;

namespace {

double viaStrtod(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

}  // namespace

TEST(TextScan, ParseDoubleEqualsStrtodBitForBit) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 20000; ++trial) {
    // Shapes the motion files use: up to 8 integer digits, up to 9 fraction digits, some
    // with exponents, signs and leading zeros.
    std::string text;
    if (rng() % 3 == 0) text += (rng() % 2) ? '-' : '+';
    const int whole = int(rng() % 9), fraction = int(rng() % 10);
    for (int i = 0; i < whole; ++i) text += char('0' + rng() % 10);
    if (fraction > 0 || whole == 0) {
      text += '.';
      for (int i = 0; i < std::max(fraction, whole == 0 ? 1 : 0); ++i) text += char('0' + rng() % 10);
    }
    if (rng() % 5 == 0) text += "e" + std::to_string(int(rng() % 61) - 30);
    double value = -1;
    ASSERT_TRUE(parseDouble(text, value)) << text;
    const double expected = viaStrtod(text);
    EXPECT_EQ(std::signbit(value), std::signbit(expected)) << text;
    EXPECT_EQ(value, expected) << text;
  }
}

TEST(TextScan, ParseDoubleLongTokensTakeTheSlowPathCorrectly) {
  // Longer than the 63-byte stack buffer: the heap copy for strtod.
  const std::string longZeros = "0." + std::string(200, '0') + "15";
  double value = 0;
  ASSERT_TRUE(parseDouble(longZeros, value));
  EXPECT_EQ(value, viaStrtod(longZeros));
  const std::string manyDigits = "3." + std::string(100, '1') + "e-3";
  ASSERT_TRUE(parseDouble(manyDigits, value));
  EXPECT_EQ(value, viaStrtod(manyDigits));
  // 20 significant digits: beyond the exact fast path, still correctly rounded.
  ASSERT_TRUE(parseDouble("12345678901234567890.5", value));
  EXPECT_EQ(value, viaStrtod("12345678901234567890.5"));
  // A long token that is not a number is still rejected after the syntax check.
  EXPECT_FALSE(parseDouble(std::string(100, '1') + "x", value));
  // Overflow to infinity is not a finite number.
  EXPECT_FALSE(parseDouble("1e400", value));
  EXPECT_FALSE(parseDouble("-" + std::string(400, '9'), value));
}

TEST(TextScan, ParseDoubleRejectsWhatIsNotADecimalNumber) {
  double value = 7;
  for (const char* bad : {"", "-", "+", ".", "e5", "1e", "1e+", "0x10", "nan", "inf", "1.2.3", "1,5", "--1", "1 "})
    EXPECT_FALSE(parseDouble(bad, value)) << "'" << bad << "'";
  EXPECT_EQ(value, 7);  // untouched on failure
  ASSERT_TRUE(parseDouble(".5", value));
  EXPECT_EQ(value, 0.5);
  ASSERT_TRUE(parseDouble("5.", value));
  EXPECT_EQ(value, 5.0);
  ASSERT_TRUE(parseDouble("-0", value));
  EXPECT_TRUE(std::signbit(value));
}

TEST(TextScan, ParseIntegerRangeAndSaturation) {
  long long value = 0;
  EXPECT_TRUE(parseInteger("-12", -100, 100, value));
  EXPECT_EQ(value, -12);
  EXPECT_FALSE(parseInteger("101", -100, 100, value));
  EXPECT_FALSE(parseInteger("99999999999999999999999999", 0, 1'000'000'000'000LL, value));
  EXPECT_FALSE(parseInteger("12a", 0, 100, value));
  EXPECT_FALSE(parseInteger("-", 0, 100, value));
  EXPECT_FALSE(parseInteger("", 0, 100, value));
}

TEST(TextScan, LineScannerLineEndingsTokensAndComments) {
  const std::string text = "a b\r\n\tc # d\re  \n\nlast";
  LineScanner s(text, "memory", '#');
  ASSERT_TRUE(s.nextLine());
  EXPECT_EQ(s.line(), 1);
  EXPECT_EQ(s.token(), "a");
  EXPECT_EQ(s.token(), "b");
  EXPECT_TRUE(s.token().empty());
  ASSERT_TRUE(s.nextLine());
  EXPECT_EQ(s.token(), "c");
  EXPECT_TRUE(s.lineDone());  // only a comment left
  EXPECT_EQ(s.lineText(), "\tc # d");
  ASSERT_TRUE(s.nextLine());  // a lone '\r' ended line 2
  EXPECT_EQ(s.line(), 3);
  EXPECT_EQ(s.restOfLine(), "e");
  ASSERT_TRUE(s.nextLine());
  EXPECT_TRUE(s.lineDone());
  ASSERT_TRUE(s.nextLine());
  EXPECT_EQ(s.line(), 5);
  EXPECT_EQ(s.bytesLeft(), 4u);
  EXPECT_EQ(s.token(), "last");
  EXPECT_FALSE(s.nextLine());
}

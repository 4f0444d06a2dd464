#include "io/text_scan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace motionseg::detail {

namespace {

inline bool isDigit(char c) { return c >= '0' && c <= '9'; }

// Powers of ten exactly representable as doubles (10^22 is the largest).
constexpr double kExactPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                  1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

}  // namespace

std::string quoteToken(std::string_view token) {
  std::string out = "'";
  const std::size_t shown = token.size() > 40 ? 40 : token.size();
  for (std::size_t i = 0; i < shown; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += char(c);
    } else {
      static const char* hex = "0123456789ABCDEF";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (shown < token.size()) out += "...";
  out += "'";
  return out;
}

namespace {

// Length of the valid UTF-8 sequence starting at text[i], 0 when there is none (overlong
// forms, surrogates and code points beyond U+10FFFF are invalid).
std::size_t utf8SequenceLength(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return 1;
  std::size_t length;
  unsigned int codePoint;
  if (c >= 0xC2 && c <= 0xDF)
    length = 2, codePoint = c & 0x1Fu;
  else if (c >= 0xE0 && c <= 0xEF)
    length = 3, codePoint = c & 0x0Fu;
  else if (c >= 0xF0 && c <= 0xF4)
    length = 4, codePoint = c & 0x07u;
  else
    return 0;
  if (i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    codePoint = (codePoint << 6) | (byte(i + k) & 0x3Fu);
  }
  if ((length == 3 && codePoint < 0x800) || (length == 4 && (codePoint < 0x10000 || codePoint > 0x10FFFF)) ||
      (codePoint >= 0xD800 && codePoint <= 0xDFFF))
    return 0;
  return length;
}

}  // namespace

std::string utf8Name(std::string_view name) {
  bool valid = true;
  for (std::size_t i = 0; i < name.size() && valid;) {
    const std::size_t n = utf8SequenceLength(name, i);
    valid = n > 0;
    i += n;
  }
  if (valid) return std::string(name);
  std::string out;
  for (char ch : name) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c < 0x80) {
      out += ch;
    } else {
      out += char(0xC0 | (c >> 6));
      out += char(0x80 | (c & 0x3F));
    }
  }
  return out;
}

std::string printableMessage(std::string_view message) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  out.reserve(message.size());
  for (std::size_t i = 0; i < message.size();) {
    const unsigned char c = static_cast<unsigned char>(message[i]);
    const std::size_t n = c < 0x80 ? 1 : utf8SequenceLength(message, i);
    if (n == 1 && c >= 0x20 && c != 0x7f) {
      out += char(c);
    } else if (n > 1) {
      out.append(message.substr(i, n));
      i += n;
      continue;
    } else {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
    ++i;
  }
  return out;
}

bool equalsIgnoreCase(std::string_view a, std::string_view b) noexcept {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = char(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = char(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

void appendFixed(std::string& out, double value, int decimals) {
  // %f of the largest double needs 309 digits, plus sign, point and the decimals.
  char buffer[360];
  decimals = std::clamp(decimals, 0, 17);
  int length = std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  const char* text = buffer;
  if (buffer[0] == '-' && std::strspn(buffer + 1, "0.") == std::size_t(length - 1)) {
    ++text;
    --length;
  }
  out.append(text, std::size_t(length));
}

bool parseDouble(std::string_view token, double& value) noexcept {
  // Validate the whole syntax first, collecting the significant digits as we go, so that
  // the common short values ("-10.2994", ".0083333") take Clinger's exact fast path: a
  // mantissa below 2^53 times an exactly representable power of ten is one correctly
  // rounded IEEE operation, i.e. the same double strtod would give. Others use strtod.
  std::size_t i = 0;
  const std::size_t n = token.size();
  bool negative = false;
  if (i < n && (token[i] == '+' || token[i] == '-')) negative = token[i++] == '-';
  std::uint64_t mantissa = 0;
  int significant = 0;  // digits accumulated into mantissa (leading zeros excluded)
  int dropped = 0;      // significant digits beyond what mantissa holds
  int fractionDigits = 0;
  int digits = 0;
  while (i < n && isDigit(token[i])) {
    ++digits;
    if (mantissa == 0 && token[i] == '0') {
      ++i;
      continue;
    }
    if (significant < 19) {
      mantissa = mantissa * 10 + std::uint64_t(token[i] - '0');
      ++significant;
    } else {
      ++dropped;
    }
    ++i;
  }
  if (i < n && token[i] == '.') {
    ++i;
    while (i < n && isDigit(token[i])) {
      ++digits;
      if (mantissa == 0 && token[i] == '0') {
        ++fractionDigits;
        ++i;
        continue;
      }
      if (significant < 19) {
        mantissa = mantissa * 10 + std::uint64_t(token[i] - '0');
        ++significant;
        ++fractionDigits;
      } else {
        ++dropped;  // beyond what the mantissa holds: strtod decides
      }
      ++i;
    }
  }
  if (digits == 0) return false;
  long exponent = 0;
  if (i < n && (token[i] == 'e' || token[i] == 'E')) {
    ++i;
    bool expNegative = false;
    if (i < n && (token[i] == '+' || token[i] == '-')) expNegative = token[i++] == '-';
    if (i >= n || !isDigit(token[i])) return false;
    while (i < n && isDigit(token[i])) {
      if (exponent < 100000) exponent = exponent * 10 + (token[i] - '0');
      ++i;
    }
    if (expNegative) exponent = -exponent;
  }
  if (i != n) return false;

  if (dropped == 0 && significant <= 15) {
    const long scale = exponent - fractionDigits;
    if (mantissa == 0) {
      value = negative ? -0.0 : 0.0;
      return true;
    }
    if (scale >= -22 && scale <= 22) {
      double result = double(mantissa);
      result = scale < 0 ? result / kExactPow10[-scale] : result * kExactPow10[scale];
      value = negative ? -result : result;
      return true;
    }
  }
  // Slow path: strtod needs a terminated buffer; the syntax is already known to be valid.
  // malloc rather than std::string for long tokens, which cannot throw here: should a
  // (megabyte-long) number not fit in memory it is reported as not a number.
  char small[64];
  char* large = nullptr;
  const char* begin;
  if (n < sizeof small) {
    std::memcpy(small, token.data(), n);
    small[n] = '\0';
    begin = small;
  } else {
    large = static_cast<char*>(std::malloc(n + 1));
    if (!large) return false;
    std::memcpy(large, token.data(), n);
    large[n] = '\0';
    begin = large;
  }
  char* end = nullptr;
  const double result = std::strtod(begin, &end);
  const bool whole = end == begin + n;
  std::free(large);
  if (!whole || !std::isfinite(result)) return false;
  value = result;
  return true;
}

bool parseInteger(std::string_view token, long long minValue, long long maxValue, long long& value) noexcept {
  std::size_t i = 0;
  bool negative = false;
  if (i < token.size() && (token[i] == '+' || token[i] == '-')) negative = token[i++] == '-';
  if (i >= token.size()) return false;
  long long result = 0;
  for (; i < token.size(); ++i) {
    if (!isDigit(token[i])) return false;
    // Saturate instead of overflowing; the range check below rejects the value. (Below 10^17,
    // result * 10 + 9 stays below 10^18, well inside long long; at 10^18 it would not.)
    if (result < 100'000'000'000'000'000LL) result = result * 10 + (token[i] - '0');
  }
  if (negative) result = -result;
  if (result < minValue || result > maxValue) return false;
  value = result;
  return true;
}

bool LineScanner::nextLine() noexcept {
  if (next_ >= text_.size() && line_ > 0) return false;
  if (line_ == 0 && text_.empty()) return false;
  lineStart_ = next_;
  std::size_t end = lineStart_;
  const char* data = text_.data();
  const std::size_t size = text_.size();
  // memchr finds '\n' fast; a lone '\r' also ends a line, so look for it within that span.
  // The '\n' found is remembered until the scan passes it: in a file whose lines end in a lone
  // '\r' it lies far ahead (or nowhere), and searching for it again on every line made reading
  // such a file quadratic (2 MB in a million lines: 12 s instead of 0.1 s).
  if (newline_ == std::string_view::npos || newline_ < end) {
    const void* nl = std::memchr(data + end, '\n', size - end);
    newline_ = nl ? std::size_t(static_cast<const char*>(nl) - data) : size;
  }
  const std::size_t nlPos = newline_;
  const void* cr = std::memchr(data + end, '\r', nlPos - end);
  if (cr) {
    end = std::size_t(static_cast<const char*>(cr) - data);
    next_ = (end + 1 < size && data[end + 1] == '\n') ? end + 2 : end + 1;
  } else {
    end = nlPos;
    next_ = nlPos < size ? nlPos + 1 : size;
  }
  lineEnd_ = end;
  cursor_ = lineStart_;
  ++line_;
  return true;
}

std::string_view LineScanner::token() noexcept {
  while (cursor_ < lineEnd_ && isTokenSeparator(text_[cursor_])) ++cursor_;
  if (cursor_ >= lineEnd_ || (comment_ && text_[cursor_] == comment_)) {
    cursor_ = lineEnd_;
    return {};
  }
  const std::size_t begin = cursor_;
  while (cursor_ < lineEnd_ && !isTokenSeparator(text_[cursor_])) ++cursor_;
  return {text_.data() + begin, cursor_ - begin};
}

bool LineScanner::lineDone() noexcept {
  while (cursor_ < lineEnd_ && isTokenSeparator(text_[cursor_])) ++cursor_;
  return cursor_ >= lineEnd_ || (comment_ && text_[cursor_] == comment_);
}

std::string_view LineScanner::restOfLine() noexcept {
  while (cursor_ < lineEnd_ && isTokenSeparator(text_[cursor_])) ++cursor_;
  std::size_t end = lineEnd_;
  while (end > cursor_ && isTokenSeparator(text_[end - 1])) --end;
  const std::string_view rest(text_.data() + cursor_, end - cursor_);
  cursor_ = lineEnd_;
  return rest;
}

double LineScanner::number(const char* what) {
  const std::string_view t = token();
  if (t.empty()) fail(std::string("expected ") + what + " (a number), found the end of the line");
  double value;
  if (!parseChannelValue(t, value))
    fail(std::string("expected ") + what + " (" + kChannelValueExpected + "), found " + quoteToken(t));
  return value;
}

long long LineScanner::integer(const char* what, long long minValue, long long maxValue) {
  const std::string_view t = token();
  if (t.empty()) fail(std::string("expected ") + what + " (an integer), found the end of the line");
  long long value;
  if (!parseInteger(t, minValue, maxValue, value))
    fail(std::string("expected ") + what + " (an integer from " + std::to_string(minValue) + " to " +
         std::to_string(maxValue) + "), found " + quoteToken(t));
  return value;
}

void LineScanner::expectLineEnd(const char* after) {
  const std::string_view t = token();
  if (!t.empty()) fail(std::string("unexpected ") + quoteToken(t) + " after " + after);
}

}  // namespace motionseg::detail

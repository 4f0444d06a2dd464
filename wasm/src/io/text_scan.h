// Internal to the loaders: a byte-level line and token scanner over a whole file held in
// memory, and strict number parsing. Hand-rolled because motion files run to megabytes of
// numbers and iostreams per token are an order of magnitude too slow; strict because a
// silently misread value shifts every later channel.
//
// Lines are 1-based. "\n", "\r\n" and a lone "\r" all end a line. Tokens are separated by
// spaces, tabs, vertical tabs and form feeds; any other byte (Latin-1, NUL, ...) is part of a
// token, so garbage reaches the format check and is reported rather than skipped.
//
// The scanning and number functions are noexcept: they run once per token of files with
// millions of tokens, and in WebAssembly every call that may throw, made from a function with
// objects to destroy, goes through a JavaScript exception trampoline (Emscripten's invoke_*),
// about as costly as the parse itself.
#pragma once
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "motionseg/error.h"

namespace motionseg::detail {

// What separates tokens (see above): the loaders' rule, which every reader of their text shares.
inline bool isTokenSeparator(char c) noexcept { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }

// The text after a UTF-8 byte-order mark, if it starts with one: editors hide the mark and
// spreadsheet programs write it, so every reader skips it (its offsets then start after it).
inline std::string_view withoutByteOrderMark(std::string_view text) noexcept {
  return text.substr(0, 3) == "\xEF\xBB\xBF" ? text.substr(3) : text;
}

// Printable rendering of a token for messages: at most 40 bytes, non-ASCII as \xNN.
std::string quoteToken(std::string_view token);

// Strict decimal number: [+-]digits[.digits][(e|E)[+-]digits], at least one mantissa digit
// (".5" and "5." are accepted), result finite. No hex, no "nan"/"inf", no trailing bytes.
// Returns false instead of throwing so callers can word the message.
bool parseDouble(std::string_view token, double& value) noexcept;

// Appends value with `decimals` digits after the point ("%.*f" in the C locale: the same text on
// every platform), a rounded negative zero ("-0.0000") without its sign.
void appendFixed(std::string& out, double value, int decimals);

// What parseChannelValue accepts, for messages (it states kMaxChannelMagnitude).
constexpr const char* kChannelValueExpected = "a decimal number from -1e9 to 1e9";
static_assert(kMaxChannelMagnitude == 1e9, "kChannelValueExpected states the limit");

// A motion channel's value (BVH channel, AMC dof): parseDouble within +-kMaxChannelMagnitude.
inline bool parseChannelValue(std::string_view token, double& value) noexcept {
  return parseDouble(token, value) && std::abs(value) <= kMaxChannelMagnitude;
}

// Strict decimal integer with optional sign, within [minValue, maxValue].
bool parseInteger(std::string_view token, long long minValue, long long maxValue, long long& value) noexcept;

// A name from a file as UTF-8: returned unchanged when it is valid UTF-8, otherwise every
// byte >= 0x80 is read as Latin-1 (older exporters and HDM05's files write Latin-1), so names
// always survive JSON output.
std::string utf8Name(std::string_view name);

// Message text safe for one line of a terminal and for JSON: control bytes and bytes that
// are not valid UTF-8 become \xNN.
std::string printableMessage(std::string_view message);

// ASCII case-insensitive equality.
bool equalsIgnoreCase(std::string_view a, std::string_view b) noexcept;

class LineScanner {
 public:
  // commentChar: a byte that starts a comment running to the end of the line (0: none).
  LineScanner(std::string_view text, const std::string& fileName, char commentChar = 0)
      : text_(text), file_(fileName), comment_(commentChar) {}

  // Moves to the next line; false at the end of the text. The first call moves to line 1.
  bool nextLine() noexcept;
  // Next token on the current line, empty when the line (or its comment) ends.
  std::string_view token() noexcept;
  // True when the current line holds no more tokens (only spaces or a comment).
  bool lineDone() noexcept;
  // The remainder of the current line without surrounding spaces (comments are not cut:
  // names may contain any byte).
  std::string_view restOfLine() noexcept;
  // Restarts tokenising the current line from its first byte.
  void rewindLine() noexcept { cursor_ = lineStart_; }
  // The whole current line as written (without its line break).
  std::string_view lineText() const noexcept { return {text_.data() + lineStart_, lineEnd_ - lineStart_}; }
  // The number of the current line (1-based; 0 before the first nextLine()).
  int line() const noexcept { return line_; }
  const std::string& file() const { return file_; }
  // Byte offsets in the text: where the current line starts, and where the next one does
  // (just after the current line's break, or the end of the text).
  std::size_t lineOffset() const noexcept { return lineStart_; }
  std::size_t nextLineOffset() const noexcept { return next_; }
  // The current line's break as written ("\n", "\r\n", "\r", or empty at the end of the text).
  std::string_view lineBreak() const noexcept { return {text_.data() + lineEnd_, next_ - lineEnd_}; }
  // Bytes from the start of the current line to the end of the text (for size checks).
  std::size_t bytesLeft() const noexcept { return text_.size() - lineStart_; }

  [[noreturn]] void fail(const std::string& message) const { throw InputError(file_, line_, message); }

  // The next token on this line as a number within +-kMaxChannelMagnitude (parseChannelValue);
  // what names it in the error message.
  double number(const char* what);
  // The next token on this line as an integer in [minValue, maxValue].
  long long integer(const char* what, long long minValue, long long maxValue);
  // Fails unless the line holds nothing more.
  void expectLineEnd(const char* after);

 private:
  std::string_view text_;
  std::string file_;
  char comment_;
  std::size_t lineStart_ = 0;                     // start of the current line
  std::size_t lineEnd_ = 0;                       // end of the current line's content (before the line break)
  std::size_t next_ = 0;                          // start of the following line
  std::size_t cursor_ = 0;                        // scan position within the current line
  std::size_t newline_ = std::string_view::npos;  // the first '\n' at or after the current line
                                                  // (size when none; npos before the first search)
  int line_ = 0;
};

}  // namespace motionseg::detail

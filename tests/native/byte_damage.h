// Fixed-seed damage to a file's bytes, for tests that check that damaged input is accepted or
// refused cleanly: the same damage on every run and platform.
#pragma once
#include <cstdint>
#include <string>

namespace motionseg::test {

class ByteDamage {
 public:
  explicit ByteDamage(std::uint64_t seed = 0x9E3779B97F4A7C15ull) : state_(seed) {}

  // 1 to 4 edits, each replacing, erasing (1-8 bytes) or inserting a byte that matters to the
  // readers (separators, signs, digits, braces, NUL, a non-ASCII byte). Never returns "".
  std::string damaged(std::string text) {
    static constexpr char kInteresting[] = {'\0', '\n', '\r', ' ', '{', '}', '(',   ')',
                                            '-',  '.',  'e',  '9', ':', '#', '\xFF'};
    if (text.empty()) text = "x";
    const int edits = 1 + int(next() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = std::size_t(next() % text.size());
      switch (next() % 3) {
        case 0:
          text[at] = kInteresting[next() % sizeof kInteresting];
          break;
        case 1:
          text.erase(at, 1 + next() % 8);
          break;
        default:
          text.insert(at, 1, kInteresting[next() % sizeof kInteresting]);
          break;
      }
      if (text.empty()) text = "x";
    }
    return text;
  }

 private:
  std::uint64_t next() {  // xorshift64
    state_ ^= state_ << 13;
    state_ ^= state_ >> 7;
    state_ ^= state_ << 17;
    return state_;
  }
  std::uint64_t state_;
};

}  // namespace motionseg::test

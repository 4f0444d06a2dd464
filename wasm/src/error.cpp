#include "motionseg/error.h"

#include <cstdio>

#include "io/text_scan.h"

namespace motionseg {

// Messages quote bytes from arbitrary files (and file names may hold any byte but '/'); escaping control bytes and
// invalid UTF-8 here keeps every message one printable line and valid in JSON, whoever built it.
InputError::InputError(std::string file, int line, const std::string& message)
    : std::runtime_error(detail::printableMessage(file) + ":" + std::to_string(line) + ": " +
                         detail::printableMessage(message)),
      file_(std::move(file)),
      line_(line),
      message_(detail::printableMessage(message)) {}

std::string frameRateLimits() {
  char text[64];
  std::snprintf(text, sizeof text, "%g to %g frames per second", kMinFrameRate, kMaxFrameRate);
  return text;
}

}  // namespace motionseg

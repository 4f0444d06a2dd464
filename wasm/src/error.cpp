#include "motionseg/error.h"

namespace motionseg {

InputError::InputError(std::string file, int line, const std::string& message)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + message),
      file_(std::move(file)),
      line_(line),
      message_(message) {}

}  // namespace motionseg

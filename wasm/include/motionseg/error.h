// Errors for bad input: every one names the file, the 1-based line (0 when no line applies)
// and what was expected. what() is "file:line: message", the exact text the CLI prints.
#pragma once
#include <stdexcept>
#include <string>

namespace motionseg {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

// Hard limits on what the loaders accept, so absurd headers cannot exhaust memory.
// (Stated in docs/limits.md.)
constexpr int kMaxJoints = 1024;
constexpr long kMaxFrames = 2'000'000;
constexpr long long kMaxMotionValues = 200'000'000;          // frames x channels
constexpr std::size_t kMaxFileBytes = std::size_t(1) << 30;  // 1 GiB
// Frames x joints: every joint of every frame costs a rotation and a translation (56 bytes),
// whether or not the file gives it values (BVH joints without channels, AMC frames that list
// no bones), so this bounds the memory a small file can claim: ~0.9 GB. (Found by fuzzing: 309
// bytes of BVH, 10 joints without channels and "Frames: 2000000", took 1.1 GB.)
constexpr long long kMaxJointFrames = 16'000'000;
// Frame rates a capture can have (frames per second): outside them every time-based step
// (smoothing, downsampling, velocities) stops meaning anything, and at the extremes overflows.
constexpr double kMinFrameRate = 0.1;
constexpr double kMaxFrameRate = 10000;
// "0.1 to 10000 frames per second", for messages.
std::string frameRateLimits();
// fps within those limits (false for NaN).
inline bool frameRateWithinLimits(double fps) { return fps >= kMinFrameRate && fps <= kMaxFrameRate; }
// Largest magnitude of any number in a motion file (a channel value, a BVH OFFSET, an ASF length,
// position or axis angle; in file units, degrees or radians): 1e9 is beyond any capture, and
// larger ones overflow the velocity features (found by fuzzing: an angle of 1e300 degrees, a
// position of 1e308) or, as an OFFSET, come back from the BVH writer as an unreadable channel.
constexpr double kMaxChannelMagnitude = 1e9;

}  // namespace motionseg

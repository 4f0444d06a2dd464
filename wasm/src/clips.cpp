// Cutting a take into clips, see clips.h.
#include "motionseg/clips.h"

#include <algorithm>
#include <cmath>

#include "motionseg/error.h"
#include "motionseg/features.h"
#include "motionseg/key_joints.h"

namespace motionseg {
namespace {

// The ground plane's axes: `forward` follows the vertical cyclically and `side` follows
// forward, so turning about the vertical by t takes forward to cos(t) forward + sin(t) side.
struct GroundAxes {
  int vertical, forward, side;
  explicit GroundAxes(int verticalAxis)
      : vertical(verticalAxis), forward((verticalAxis + 1) % 3), side((verticalAxis + 2) % 3) {}
};

bool isNameCharacter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '-';
}

std::string fileNamePart(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (isNameCharacter(c)) out += c;
    else if (out.empty() || out.back() != '_') out += '_';
  }
  return out;
}

}  // namespace

double rootHeading(const Eigen::Quaterniond& rotation, int verticalAxis) {
  const GroundAxes axes(verticalAxis);
  Eigen::Vector3d forward = rotation * Eigen::Vector3d::Unit(axes.forward);
  if (std::hypot(forward[axes.forward], forward[axes.side]) < 1e-6)
    forward = rotation * Eigen::Vector3d::Unit(axes.side);
  return std::atan2(forward[axes.side], forward[axes.forward]);
}

void placeRoot(Motion& motion, int start, int end, const Eigen::Vector3d& ground, double heading,
               int verticalAxis) {
  if (start < 0 || end > motion.frameCount || start >= end) return;
  const GroundAxes axes(verticalAxis);
  const std::size_t joints = motion.joints.size();
  const Eigen::Vector3d pivot = motion.translations[std::size_t(start) * joints];
  Eigen::Vector3d target = ground;
  target[axes.vertical] = pivot[axes.vertical];
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(
      heading - rootHeading(motion.rotations[std::size_t(start) * joints], verticalAxis),
      Eigen::Vector3d::Unit(axes.vertical)));
  for (int f = start; f < end; ++f) {
    Eigen::Quaterniond& rotation = motion.rotations[std::size_t(f) * joints];
    Eigen::Vector3d& translation = motion.translations[std::size_t(f) * joints];
    rotation = (turn * rotation).normalized();
    translation = turn * (translation - pivot) + target;
  }
}

Motion extractClip(const Motion& motion, int start, int end, bool inPlace) {
  const std::string file = motion.sourceName.empty() ? "motion" : motion.sourceName;
  if (start < 0 || end > motion.frameCount || start >= end)
    throw InputError(file, 0,
                     "a clip must be a non-empty range of frames [start, end) within [0, " +
                         std::to_string(motion.frameCount) + "), got [" + std::to_string(start) +
                         ", " + std::to_string(end) + ")");
  Motion clip;
  clip.format = motion.format;
  clip.sourceName = motion.sourceName;
  clip.joints = motion.joints;
  clip.fps = motion.fps;
  clip.lengthUnit = motion.lengthUnit;
  clip.frameCount = end - start;
  const std::size_t joints = motion.joints.size();
  clip.rotations.assign(motion.rotations.begin() + std::ptrdiff_t(start * joints),
                        motion.rotations.begin() + std::ptrdiff_t(end * joints));
  clip.translations.assign(motion.translations.begin() + std::ptrdiff_t(start * joints),
                           motion.translations.begin() + std::ptrdiff_t(end * joints));
  if (inPlace) {
    const int vertical = restVerticalAxis(motion, resolveKeyJoints(motion));
    placeRoot(clip, 0, clip.frameCount, Eigen::Vector3d::Zero(), 0.0, vertical);
  }
  return clip;
}

std::string clipFileName(const std::string& takeName, int index, int count, const std::string& label) {
  std::string stem = takeName.substr(takeName.find_last_of("/\\") + 1);
  const std::size_t dot = stem.find_last_of('.');
  if (dot != std::string::npos && dot > 0) stem.resize(dot);
  stem = fileNamePart(stem);
  if (stem.empty()) stem = "motion";
  std::string name = fileNamePart(label);
  while (!name.empty() && name.front() == '_') name.erase(name.begin());
  while (!name.empty() && name.back() == '_') name.pop_back();
  if (name.empty()) name = "clip";
  const int width = std::max<int>(2, int(std::to_string(std::max(count, 1)).size()));
  std::string number = std::to_string(index + 1);
  number.insert(0, std::size_t(std::max(0, width - int(number.size()))), '0');
  return stem + "_" + number + "_" + name + ".bvh";
}

}  // namespace motionseg

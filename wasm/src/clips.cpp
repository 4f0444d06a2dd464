// Cutting a take into clips, see clips.h.
#include "motionseg/clips.h"

#include <algorithm>
#include <cmath>

#include "fixed_order_math.h"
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

// v with its vertical component dropped.
Eigen::Vector3d onGround(Eigen::Vector3d v, int vertical) {
  v[vertical] = 0;
  return v;
}

// v / |v| in fixed-order arithmetic (fixed_order_math.h); v must not be zero.
Eigen::Vector3d unit(const Eigen::Vector3d& v) {
  const double length = detail::fixedNorm(v);
  return Eigen::Vector3d(v.x() / length, v.y() / length, v.z() / length);
}

bool isNameCharacter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '-';
}

// At most `limit` characters, so that a whole name stays far below the 255 bytes file systems allow.
std::string fileNamePart(const std::string& text, std::size_t limit) {
  std::string out;
  for (char c : text) {
    if (out.size() == limit) break;
    if (isNameCharacter(c)) out += c;
    else if (out.empty() || out.back() != '_') out += '_';
  }
  return out;
}

void requireClipRange(const Motion& motion, int start, int end) {
  if (start < 0 || end > motion.frameCount || start >= end)
    throw InputError(motion.sourceName.empty() ? "motion" : motion.sourceName, 0,
                     "a clip must be a non-empty range of frames [start, end) within [0, " +
                         std::to_string(motion.frameCount) + "), got [" + std::to_string(start) +
                         ", " + std::to_string(end) + ")");
}

}  // namespace

Eigen::Vector3d rootFacing(const Eigen::Quaterniond& rotation, int verticalAxis) {
  const GroundAxes axes(verticalAxis);
  Eigen::Vector3d facing = onGround(detail::fixedRotate(rotation, Eigen::Vector3d::Unit(axes.forward)), axes.vertical);
  if (detail::fixedNorm(facing) < 1e-6)
    facing = onGround(detail::fixedRotate(rotation, Eigen::Vector3d::Unit(axes.side)), axes.vertical);
  return unit(facing);
}

void placeRoot(Motion& motion, int start, int end, const Eigen::Vector3d& ground,
               const Eigen::Vector3d& facing, int verticalAxis) {
  if (start < 0 || end > motion.frameCount || start >= end) return;
  const GroundAxes axes(verticalAxis);
  const std::size_t joints = motion.joints.size();
  const Eigen::Vector3d pivot = motion.translations[std::size_t(start) * joints];
  Eigen::Vector3d target = ground;
  target[axes.vertical] = pivot[axes.vertical];
  Eigen::Vector3d to = onGround(facing, axes.vertical);
  to = detail::fixedNorm(to) > 0 ? unit(to) : Eigen::Vector3d::Unit(axes.forward);
  // The turn about the vertical from the current facing to `to`, from the cosine and sine of its
  // angle by the half-angle formulas (sqrt only); a half turn has sine 0 and takes +vertical.
  const Eigen::Vector3d from = rootFacing(motion.rotations[std::size_t(start) * joints], verticalAxis);
  const double cosine = std::clamp(from[axes.forward] * to[axes.forward] + from[axes.side] * to[axes.side], -1.0, 1.0);
  const double sine = from[axes.forward] * to[axes.side] - from[axes.side] * to[axes.forward];
  Eigen::Quaterniond turn(std::sqrt((1 + cosine) / 2), 0, 0, 0);
  turn.coeffs()[axes.vertical] = std::copysign(std::sqrt((1 - cosine) / 2), sine);  // coeffs(): x, y, z, w
  for (int f = start; f < end; ++f) {
    Eigen::Quaterniond& rotation = motion.rotations[std::size_t(f) * joints];
    Eigen::Vector3d& translation = motion.translations[std::size_t(f) * joints];
    rotation = detail::fixedNormalized(detail::fixedProduct(turn, rotation));
    const Eigen::Vector3d offset(translation.x() - pivot.x(), translation.y() - pivot.y(),
                                 translation.z() - pivot.z());
    translation = detail::fixedAdd(detail::fixedRotate(turn, offset), target);
  }
}

Motion extractClip(const Motion& motion, int start, int end, bool inPlace) {
  requireClipRange(motion, start, end);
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
    placeRoot(clip, 0, clip.frameCount, Eigen::Vector3d::Zero(),
              Eigen::Vector3d::Unit(GroundAxes(vertical).forward), vertical);
  }
  return clip;
}

std::string cutSourceText(const Motion& motion, std::string_view text, int start, int end) {
  requireClipRange(motion, start, end);
  const std::string file = motion.sourceName.empty() ? "motion" : motion.sourceName;
  const SourceLayout& layout = motion.source;
  const bool bvh = motion.format == "bvh";
  // The BVH loader reads past a UTF-8 byte order mark, and its offsets start after it.
  if (bvh && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  if (layout.textBytes == 0 || layout.frameStart.size() != std::size_t(motion.frameCount) + 1)
    throw InputError(file, 0, "this motion was not read from a file, so it has no text to cut clips from");
  if (text.size() != layout.textBytes)
    throw InputError(file, 0, "the text given is not the one the motion was read from (" +
                                  std::to_string(text.size()) + " bytes, not " +
                                  std::to_string(layout.textBytes) + ")");
  auto span = [&](std::size_t from, std::size_t to) { return text.substr(from, to - from); };
  std::string out;
  if (bvh) {
    const std::size_t frames = layout.frameStart[std::size_t(end)] - layout.frameStart[std::size_t(start)];
    out.reserve(layout.headerEnd + frames + 64);
    out += span(0, layout.headerEnd);
    out += "Frames: " + std::to_string(end - start) + layout.lineBreak;
    out += span(layout.timeLineStart, layout.timeLineEnd);
    out += span(layout.frameStart[std::size_t(start)], layout.frameStart[std::size_t(end)]);
    return out;
  }
  if (layout.frameBody.size() != std::size_t(motion.frameCount))
    throw InputError(file, 0, "this motion has no AMC frame layout to cut clips from");
  out += span(0, layout.headerEnd);
  for (int f = start; f < end; ++f) {
    out += std::to_string(f - start + 1) + layout.lineBreak;
    out += span(layout.frameBody[std::size_t(f)], layout.frameStart[std::size_t(f) + 1]);
  }
  return out;
}

std::string clipExtension(const Motion& motion, bool keepFormat) {
  return keepFormat && motion.format == "asf/amc" ? ".amc" : ".bvh";
}

std::string clipFileName(const std::string& takeName, int index, int count, const std::string& label,
                         const std::string& extension) {
  std::string stem = takeName.substr(takeName.find_last_of("/\\") + 1);
  const std::size_t dot = stem.find_last_of('.');
  if (dot != std::string::npos && dot > 0) stem.resize(dot);
  stem = fileNamePart(stem, 100);
  if (stem.empty()) stem = "motion";
  std::string name = fileNamePart(label, 100);
  while (!name.empty() && name.front() == '_') name.erase(name.begin());
  while (!name.empty() && name.back() == '_') name.pop_back();
  if (name.empty()) name = "clip";
  const int width = std::max<int>(2, int(std::to_string(std::max(count, 1)).size()));
  std::string number = std::to_string(index + 1);
  number.insert(0, std::size_t(std::max(0, width - int(number.size()))), '0');
  return stem + "_" + number + "_" + name + extension;
}

}  // namespace motionseg

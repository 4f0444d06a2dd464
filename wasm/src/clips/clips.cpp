// Cutting a take into clips, see clips.h.
#include "motionseg/clips/clips.h"

#include <algorithm>
#include <cmath>

#include "io/text_scan.h"
#include "model/fixed_order_math.h"
#include "motionseg/error.h"
#include "motionseg/model/key_joints.h"
#include "motionseg/segmentation/features.h"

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
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
}

// At most `limit` characters, so that a whole name stays far below the 255 bytes file systems allow.
std::string fileNamePart(const std::string& text, std::size_t limit) {
  std::string out;
  for (char c : text) {
    if (out.size() == limit) break;
    if (isNameCharacter(c))
      out += c;
    else if (out.empty() || out.back() != '_')
      out += '_';
  }
  return out;
}

void requireClipRange(const Motion& motion, int start, int end) {
  if (start < 0 || end > motion.frameCount || start >= end)
    throw InputError(motion.messageName(), 0,
                     "a clip must be a non-empty range of frames [start, end) within [0, " +
                         std::to_string(motion.frameCount) + "), got [" + std::to_string(start) + ", " +
                         std::to_string(end) + ")");
}

// Where the line starting at `from` ends (before its line break).
std::size_t lineEnd(std::string_view text, std::size_t from) {
  const std::size_t end = text.find_first_of("\r\n", from);
  return end == std::string_view::npos ? text.size() : end;
}

// The root's values for one placed frame, in the order of its channels (SourceLayout), angles
// in the file's unit. Of the two Euler solutions of the rotation, and of the whole turns that
// may be added to each angle, the one nearest `previous` (the frame before, or the take's own
// values for the first frame) is taken, so that the channels stay continuous as the performer
// turns past the middle angle's +-90 degrees.
std::vector<double> rootValues(const SourceLayout& layout, const Eigen::Quaterniond& rotation,
                               const Eigen::Vector3d& translation, const std::vector<double>& previous) {
  const std::vector<int>& channels = layout.rootChannels;
  int axes[3], r = 0;
  for (int kind : channels)
    if (kind >= 3) axes[r++] = kind - 3;
  // Angles about axes[0], axes[1], axes[2] (the order written).
  Eigen::Vector3d angles;
  if (layout.firstRotationOutermost) {
    angles = detail::fixedEulerAngles(rotation, axes[0], axes[1], axes[2]);
  } else {
    const Eigen::Quaterniond m =
        detail::fixedProduct(detail::fixedProduct(layout.rootAxis.conjugate(), rotation), layout.rootAxis);
    const Eigen::Vector3d reversed = detail::fixedEulerAngles(m, axes[2], axes[1], axes[0]);
    angles = Eigen::Vector3d(reversed[2], reversed[1], reversed[0]);
  }
  constexpr double kPi = 3.14159265358979323846;
  // R_a(x) R_b(y) R_c(z) = R_a(x + pi) R_b(pi - y) R_c(z + pi) for distinct axes a, b, c.
  const Eigen::Vector3d other(angles[0] + kPi, kPi - angles[1], angles[2] + kPi);
  const double turn = 2 * kPi * layout.anglesPerRadian;
  std::vector<double> best;
  double bestDistance = 0;
  for (const Eigen::Vector3d& candidate : {angles, other}) {
    std::vector<double> values(channels.size());
    double distance = 0;
    for (std::size_t c = 0, a = 0; c < channels.size(); ++c) {
      if (channels[c] < 3) {
        values[c] = translation[channels[c]] - layout.rootPosition[channels[c]];
        continue;
      }
      const double angle = candidate[Eigen::Index(a++)] * layout.anglesPerRadian;
      values[c] = angle + turn * std::floor((previous[c] - angle) / turn + 0.5);
      distance += std::abs(values[c] - previous[c]);
    }
    if (best.empty() || distance < bestDistance) {
      best = std::move(values);
      bestDistance = distance;
    }
  }
  return best;
}

// Where the `count` values after the first `skip` tokens of `line` are: [begin, end) each.
std::vector<std::pair<std::size_t, std::size_t>> valueSpans(std::string_view line, int skip, std::size_t count) {
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  std::size_t at = 0;
  for (std::size_t t = 0; t < std::size_t(skip) + count; ++t) {
    while (at < line.size() && detail::isTokenSeparator(line[at])) ++at;
    const std::size_t begin = at;
    while (at < line.size() && !detail::isTokenSeparator(line[at])) ++at;
    if (t >= std::size_t(skip)) spans.emplace_back(begin, at);
  }
  return spans;
}

// The values after the first `skip` tokens of `line` (which the loader has read already).
std::vector<double> readValues(std::string_view line, int skip, std::size_t count) {
  std::vector<double> values;
  for (const auto& [begin, end] : valueSpans(line, skip, count)) {
    double v = 0;
    detail::parseDouble(line.substr(begin, end - begin), v);
    values.push_back(v);
  }
  return values;
}

// Appends `line` with the values after its first `skip` tokens replaced by `values` (six
// decimals, one space apart); the bytes before and after them are kept.
void appendReplacingValues(std::string& out, std::string_view line, int skip, const std::vector<double>& values) {
  const auto spans = valueSpans(line, skip, values.size());
  out += line.substr(0, spans.front().first);
  for (std::size_t c = 0; c < values.size(); ++c) {
    if (c > 0) out += ' ';
    detail::appendFixed(out, values[c], 6);
  }
  out += line.substr(spans.back().second);
}

// Fails unless the root has what in-place placement rewrites: three rotations about distinct
// axes, and positions along both ground axes (from the key joints, as extractClip finds them).
void requirePlaceableRoot(const Motion& motion) {
  const std::vector<int>& channels = motion.source.rootChannels;
  int rotations = 0, rotationAxes = 0;
  bool position[3] = {false, false, false};
  for (int kind : channels) {
    if (kind < 3) {
      position[kind] = true;
    } else {
      ++rotations;
      rotationAxes |= 1 << (kind - 3);
    }
  }
  // Cheap checks first: the vertical needs the key joints.
  bool placeable = rotations == 3 && rotationAxes == 7 && position[0] + position[1] + position[2] >= 2;
  if (placeable) {
    const GroundAxes axes(restVerticalAxis(motion, resolveKeyJoints(motion)));
    placeable = position[axes.forward] && position[axes.side];
  }
  if (!placeable)
    throw InputError(motion.messageName(), 0,
                     "the root's channels cannot turn and move it on the ground (it needs three "
                     "rotations about x, y and z and positions along both ground axes), so its clips "
                     "cannot be placed in place in the take's own format; write them as BVH instead");
}

}  // namespace

Eigen::Vector3d rootFacing(const Eigen::Quaterniond& rotation, int verticalAxis) {
  const GroundAxes axes(verticalAxis);
  Eigen::Vector3d facing = onGround(detail::fixedRotate(rotation, Eigen::Vector3d::Unit(axes.forward)), axes.vertical);
  if (detail::fixedNorm(facing) < 1e-6)
    facing = onGround(detail::fixedRotate(rotation, Eigen::Vector3d::Unit(axes.side)), axes.vertical);
  return unit(facing);
}

void placeRoot(Motion& motion, int start, int end, const Eigen::Vector3d& ground, const Eigen::Vector3d& facing,
               int verticalAxis) {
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
    const Eigen::Vector3d offset(translation.x() - pivot.x(), translation.y() - pivot.y(), translation.z() - pivot.z());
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
    placeRoot(clip, 0, clip.frameCount, Eigen::Vector3d::Zero(), Eigen::Vector3d::Unit(GroundAxes(vertical).forward),
              vertical);
  }
  return clip;
}

std::string cutSourceText(const Motion& motion, std::string_view text, int start, int end, bool inPlace) {
  requireClipRange(motion, start, end);
  const std::string file = motion.messageName();
  const SourceLayout& layout = motion.source;
  const bool bvh = motion.format == "bvh";
  text = detail::withoutByteOrderMark(text);  // as the loaders read it: offsets start after the mark
  if (layout.textBytes == 0 || layout.frameStart.size() != std::size_t(motion.frameCount) + 1 ||
      (!bvh && layout.frameBody.size() != std::size_t(motion.frameCount)))
    throw InputError(file, 0, "this motion was not read from a file, so it has no text to cut clips from");
  if (text.size() != layout.textBytes)
    throw InputError(file, 0,
                     "the text given is not the one the motion was read from (" + std::to_string(text.size()) +
                         " bytes, not " + std::to_string(layout.textBytes) + ")");
  auto span = [&](std::size_t from, std::size_t to) { return text.substr(from, to - from); };

  // In place: each frame's root as extractClip places it, written over the root's values;
  // every other byte is the take's.
  Motion placed;
  if (inPlace) {
    requirePlaceableRoot(motion);
    placed = extractClip(motion, start, end, true);
  }
  std::vector<double> previous;  // the root's values in the frame before
  std::string out;
  // Appends frame `frame`'s root line, starting at `from`, with its values (after the first
  // `skip` tokens) placed; returns where the line ends (before its break).
  auto appendPlacedRootLine = [&](std::size_t from, int skip, int frame) {
    const std::size_t to = lineEnd(text, from);
    const std::string_view line = span(from, to);
    if (previous.empty()) previous = readValues(line, skip, layout.rootChannels.size());
    previous = rootValues(layout, placed.rotation(frame - start, 0), placed.translation(frame - start, 0), previous);
    appendReplacingValues(out, line, skip, previous);
    return to;
  };

  if (bvh) {
    out.reserve(layout.headerEnd + layout.frameStart[std::size_t(end)] - layout.frameStart[std::size_t(start)] + 64);
    out += span(0, layout.headerEnd);
    out += "Frames: " + std::to_string(end - start) + layout.lineBreak;
    out += span(layout.timeLineStart, layout.timeLineEnd);
    if (!inPlace) {
      out += span(layout.frameStart[std::size_t(start)], layout.frameStart[std::size_t(end)]);
      return out;
    }
    for (int f = start; f < end; ++f) {
      const std::size_t to = appendPlacedRootLine(layout.frameStart[std::size_t(f)], 0, f);
      out += span(to, layout.frameStart[std::size_t(f) + 1]);
    }
    return out;
  }
  const std::string& rootName = motion.joints[0].name;
  out += span(0, layout.headerEnd);
  for (int f = start; f < end; ++f) {
    out += std::to_string(f - start + 1) + layout.lineBreak;
    const std::size_t frameEnd = layout.frameStart[std::size_t(f) + 1];
    if (!inPlace) {
      out += span(layout.frameBody[std::size_t(f)], frameEnd);
      continue;
    }
    bool rootSeen = false;  // an AMC may list its bones in any order
    for (std::size_t at = layout.frameBody[std::size_t(f)]; at < frameEnd;) {
      const std::size_t to = lineEnd(text, at);
      const std::size_t next = std::min(frameEnd, to + (text.substr(to, 2) == "\r\n" ? 2 : 1));
      std::size_t name = at;
      while (name < to && detail::isTokenSeparator(text[name])) ++name;
      std::size_t nameEnd = name;
      while (nameEnd < to && !detail::isTokenSeparator(text[nameEnd])) ++nameEnd;
      if (!rootSeen && span(name, nameEnd) == rootName) {
        appendPlacedRootLine(at, 1, f);
        out += span(to, next);
        rootSeen = true;
      } else {
        out += span(at, next);
      }
      at = next;
    }
    if (!rootSeen)
      throw InputError(
          file, 0, "frame " + std::to_string(f + 1) + " has no '" + rootName + "' line to place the clip's root with");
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

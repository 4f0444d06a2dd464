// BVH writer, in the layout of the CMU BVH conversions: the root, and any other joint that
// moves away from its rest offset in some frame (files with position channels on every joint
// come from several exporters), "Xposition Yposition Zposition Zrotation Yrotation Xrotation";
// every other joint "Zrotation Yrotation Xrotation"; angles in degrees. Position channels
// replace the joint's OFFSET when read back (bvh.h), so a written file reads back to the same
// translations.
//
// Rotations are written as ZYX Euler angles, R = Rz(z) * Ry(y) * Rx(x), which is how the
// BVH loader (and three.js) composes those channels, so a written file reads back to the
// same rotations. Values are printed with four decimals ("%.4f" in the C locale), so the
// text is the same on every platform, and a rounded "-0.0000" is printed as "0.0000".
// Rounding costs at most 5e-5 degrees per angle, i.e. under 1e-6 of a bone's length each.
#include "motionseg/io/bvh_writer.h"
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "io/text_scan.h"
#include "model/fixed_order_math.h"
#include "motionseg/error.h"
#include "motionseg/io/motion_io.h"

namespace motionseg {
namespace {

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

void appendNumber(std::string& out, double value) { detail::appendFixed(out, value, 4); }

void appendVector(std::string& out, const Eigen::Vector3d& v) {
  appendNumber(out, v.x());
  out += ' ';
  appendNumber(out, v.y());
  out += ' ';
  appendNumber(out, v.z());
}

// Angles (x, y, z) in degrees with q = Rz(z) * Ry(y) * Rx(x), y in [-90, 90].
Eigen::Vector3d eulerZYXDegrees(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d zyx = detail::fixedEulerAngles(q, 2, 1, 0);
  return Eigen::Vector3d(zyx[2], zyx[1], zyx[0]) * kDegreesPerRadian;
}

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

// A name the loader reads back unchanged: the rest of its line, so spaces inside are fine,
// but no line breaks, control bytes or braces, and nothing to trim at either end.
bool writableName(const std::string& name) {
  if (name.empty() || name.front() == ' ' || name.back() == ' ') return false;
  for (char c : name) {
    const unsigned char byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7F || c == '{' || c == '}') return false;
  }
  return true;
}

void validate(const Motion& motion, const std::string& file) {
  const std::size_t n = motion.joints.size();
  auto fail = [&](const std::string& message) { throw InputError(file, 0, "cannot write as BVH: " + message); };
  if (n == 0) fail("the motion has no joints");
  if (n > std::size_t(kMaxJoints)) fail("more than " + std::to_string(kMaxJoints) + " joints");
  if (motion.joints[0].parent != -1) fail("joint 0 ('" + motion.joints[0].name + "') is not a root");
  for (std::size_t j = 0; j < n; ++j) {
    const Joint& joint = motion.joints[j];
    if (!writableName(joint.name))
      fail("joint " + std::to_string(j) + " has a name a BVH file cannot hold ('" + joint.name + "')");
    if (j > 0 && (joint.parent < 0 || std::size_t(joint.parent) >= j))
      fail("joint '" + joint.name + "' does not follow its parent (one root, parents first)");
    if (!finite(joint.offset) || !finite(joint.tip)) fail("joint '" + joint.name + "' has a non-finite offset or tip");
  }
  if (!frameRateWithinLimits(motion.fps)) fail("the frame rate must be " + frameRateLimits());
  if (motion.frameCount < 0 || motion.frameCount > kMaxFrames)
    fail("frame count " + std::to_string(motion.frameCount) + " out of range");
  const std::size_t values = std::size_t(motion.frameCount) * n;
  if (motion.rotations.size() != values || motion.translations.size() != values)
    fail("rotations/translations do not hold frames x joints values");
  for (int f = 0; f < motion.frameCount; ++f) {
    for (std::size_t j = 0; j < n; ++j) {
      const Joint& joint = motion.joints[j];
      const Eigen::Quaterniond& q = motion.rotation(f, int(j));
      const Eigen::Vector3d& t = motion.translation(f, int(j));
      const double norm = q.norm();
      if (!std::isfinite(norm) || norm < 1e-9)
        fail("joint '" + joint.name + "' has an invalid rotation at frame " + std::to_string(f + 1));
      if (!finite(t)) fail("joint '" + joint.name + "' has a non-finite position at frame " + std::to_string(f + 1));
    }
  }
}

void appendIndent(std::string& out, int depth) { out.append(std::size_t(depth), '\t'); }

// Per joint: whether it gets position channels (the root always; another joint when it leaves
// its rest offset in some frame, by more than the writer's rounding).
std::vector<char> jointsThatTranslate(const Motion& motion) {
  const int n = motion.jointCount();
  std::vector<char> translates(std::size_t(n), 0);
  if (n > 0) translates[0] = 1;
  for (int j = 1; j < n; ++j) {
    const Eigen::Vector3d& offset = motion.joints[j].offset;
    for (int f = 0; f < motion.frameCount && !translates[j]; ++f)
      translates[j] = (motion.translation(f, j) - offset).cwiseAbs().maxCoeff() > 5e-5;
  }
  return translates;
}

}  // namespace

std::string writeBvh(const Motion& motion) {
  const std::string file = motion.messageName();
  validate(motion, file);
  const int n = motion.jointCount();
  std::vector<std::vector<int>> children(static_cast<std::size_t>(n));
  for (int j = 1; j < n; ++j) children[std::size_t(motion.joints[j].parent)].push_back(j);
  const std::vector<char> translates = jointsThatTranslate(motion);

  std::string out = "HIERARCHY\n";
  // Depth-first in index order, with an explicit stack: a 1024-deep chain must not recurse.
  // Each entry is (joint, next child to visit); -1 marks a joint whose header is not written.
  std::vector<std::pair<int, int>> stack{{0, -1}};
  while (!stack.empty()) {
    auto& [joint, next] = stack.back();
    const int depth = int(stack.size()) - 1;
    if (next < 0) {
      appendIndent(out, depth);
      out += joint == 0 ? "ROOT " : "JOINT ";
      out += motion.joints[joint].name + '\n';
      appendIndent(out, depth);
      out += "{\n";
      appendIndent(out, depth + 1);
      out += "OFFSET ";
      appendVector(out, motion.joints[joint].offset);
      out += '\n';
      appendIndent(out, depth + 1);
      out += translates[joint] ? "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
                               : "CHANNELS 3 Zrotation Yrotation Xrotation\n";
      if (children[joint].empty()) {
        // A leaf's bone ends at its tip (zero when it has none).
        appendIndent(out, depth + 1);
        out += "End Site\n";
        appendIndent(out, depth + 1);
        out += "{\n";
        appendIndent(out, depth + 2);
        out += "OFFSET ";
        appendVector(out, motion.joints[joint].hasTip ? motion.joints[joint].tip : Eigen::Vector3d::Zero());
        out += '\n';
        appendIndent(out, depth + 1);
        out += "}\n";
      }
      next = 0;
    }
    if (next < int(children[joint].size())) {
      const int child = children[joint][next++];
      stack.push_back({child, -1});  // invalidates joint/next; the loop rebinds them
      continue;
    }
    appendIndent(out, depth);
    out += "}\n";
    stack.pop_back();
  }

  out += "MOTION\nFrames: " + std::to_string(motion.frameCount) + "\nFrame Time: ";
  // Ten significant digits: 1/120 prints as 0.008333333333, which the loader snaps to 120.
  char frameTime[64];
  std::snprintf(frameTime, sizeof frameTime, "%.10g", 1.0 / motion.fps);
  out += frameTime;
  out += '\n';

  // Channel values are written in hierarchy order, which is index order only when the
  // joints are listed depth-first; follow the hierarchy to be safe.
  std::vector<int> order;
  order.reserve(std::size_t(n));
  std::vector<int> pending{0};
  while (!pending.empty()) {
    const int joint = pending.back();
    pending.pop_back();
    order.push_back(joint);
    for (auto it = children[joint].rbegin(); it != children[joint].rend(); ++it) pending.push_back(*it);
  }

  out.reserve(out.size() + std::size_t(motion.frameCount) * std::size_t(3 * n + 3) * 9);
  // Every value is followed by a space; the line's last one by the line break instead.
  for (int f = 0; f < motion.frameCount; ++f) {
    for (int joint : order) {
      if (translates[joint]) {
        appendVector(out, motion.translation(f, joint));
        out += ' ';
      }
      const Eigen::Vector3d angles = eulerZYXDegrees(motion.rotation(f, joint));
      appendNumber(out, angles.z());
      out += ' ';
      appendNumber(out, angles.y());
      out += ' ';
      appendNumber(out, angles.x());
      out += ' ';
    }
    out.back() = '\n';
  }
  return out;
}

}  // namespace motionseg

// Hand-made motions for the feature, reduction and pipeline tests: a 13-joint skeleton named
// like CMU ASF (so resolveKeyJoints finds the 12 key joints by name), Y up, facing +Z,
// lengths in centimetres, with behaviours written as functions of time.
#pragma once
#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <string>

#include "motionseg/model/motion.h"

namespace motionseg::test {

constexpr double kPi = 3.14159265358979323846;

inline Eigen::Quaterniond aroundAxis(const Eigen::Vector3d& axis, double radians) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(radians, axis.normalized()));
}

// Joint indices of the fixture skeleton.
enum FixtureJoint {
  kRoot,
  kLFemur,
  kLTibia,
  kLFoot,
  kRFemur,
  kRTibia,
  kRFoot,
  kThorax,
  kLHumerus,
  kLRadius,
  kLWrist,
  kRHumerus,
  kRRadius,
  kRWrist,
  kFixtureJoints
};

// armLength scales the arm bones (a long-armed T-pose is wider than it is tall).
inline Motion fixtureSkeleton(double fps, int frames, double armLength = 1.0) {
  Motion m;
  m.format = "bvh";
  m.sourceName = "fixture";
  m.fps = fps;
  m.frameCount = frames;
  auto add = [&](const char* name, int parent, Eigen::Vector3d offset, Eigen::Vector3d tip) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    j.tip = tip;
    j.hasTip = tip.norm() > 0;
    m.joints.push_back(j);
  };
  using V = Eigen::Vector3d;
  const double a = armLength;
  add("root", -1, V(0, 0, 0), V(0, 0, 0));
  add("lfemur", kRoot, V(9, 0, 0), V(0, -42, 0));
  add("ltibia", kLFemur, V(0, -42, 0), V(0, -40, 0));
  add("lfoot", kLTibia, V(0, -40, 0), V(0, -4, 12));
  add("rfemur", kRoot, V(-9, 0, 0), V(0, -42, 0));
  add("rtibia", kRFemur, V(0, -42, 0), V(0, -40, 0));
  add("rfoot", kRTibia, V(0, -40, 0), V(0, -4, 12));
  add("thorax", kRoot, V(0, 0, 0), V(0, 48, 0));
  add("lhumerus", kThorax, V(16, 46, 0), V(28 * a, 0, 0));
  add("lradius", kLHumerus, V(28 * a, 0, 0), V(25 * a, 0, 0));
  add("lwrist", kLRadius, V(25 * a, 0, 0), V(8 * a, 0, 0));
  add("rhumerus", kThorax, V(-16, 46, 0), V(-28 * a, 0, 0));
  add("rradius", kRHumerus, V(-28 * a, 0, 0), V(-25 * a, 0, 0));
  add("rwrist", kRRadius, V(-25 * a, 0, 0), V(-8 * a, 0, 0));
  const std::size_t n = std::size_t(frames) * m.joints.size();
  m.rotations.assign(n, Eigen::Quaterniond::Identity());
  m.translations.resize(n);
  for (int f = 0; f < frames; ++f)
    for (int j = 0; j < m.jointCount(); ++j)
      m.translations[std::size_t(f) * m.joints.size() + j] =
          j == kRoot ? Eigen::Vector3d(0, 86, 0) : m.joints[j].offset;
  return m;
}

inline Eigen::Quaterniond& rotationAt(Motion& m, int f, int j) {
  return m.rotations[std::size_t(f) * m.joints.size() + j];
}
inline Eigen::Vector3d& translationAt(Motion& m, int f, int j) {
  return m.translations[std::size_t(f) * m.joints.size() + j];
}

// Behaviours, posing frame f at time t (seconds) since the behaviour began.
using Behaviour = std::function<void(Motion&, int f, double t)>;

// Legs and arms swinging in opposition, the root moving forward at 100 cm/s along +Z.
inline void walk(Motion& m, int f, double t) {
  const double s = std::sin(2 * kPi * 1.0 * t);
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  rotationAt(m, f, kLFemur) = aroundAxis(x, 0.45 * s);
  rotationAt(m, f, kRFemur) = aroundAxis(x, -0.45 * s);
  rotationAt(m, f, kLTibia) = aroundAxis(x, -0.3 * (1 + s));
  rotationAt(m, f, kRTibia) = aroundAxis(x, -0.3 * (1 - s));
  rotationAt(m, f, kLHumerus) = aroundAxis(Eigen::Vector3d::UnitZ(), -1.2) * aroundAxis(x, -0.4 * s);
  rotationAt(m, f, kRHumerus) = aroundAxis(Eigen::Vector3d::UnitZ(), 1.2) * aroundAxis(x, 0.4 * s);
  translationAt(m, f, kRoot) = Eigen::Vector3d(0, 86 + 2 * std::abs(s), 100.0 * t);
}

// Standing, the arms punching forward in turn at 1.5 Hz.
inline void punch(Motion& m, int f, double t) {
  const double s = std::sin(2 * kPi * 1.5 * t);
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  rotationAt(m, f, kLHumerus) = aroundAxis(y, -1.4 + 0.2 * s);
  rotationAt(m, f, kRHumerus) = aroundAxis(y, 1.4 + 0.2 * s);
  rotationAt(m, f, kLRadius) = aroundAxis(y, -1.2 * (0.5 + 0.5 * s));
  rotationAt(m, f, kRRadius) = aroundAxis(y, 1.2 * (0.5 - 0.5 * s));
}

// Knees bending at 0.6 Hz, the root going down and up with them.
inline void squat(Motion& m, int f, double t) {
  const double d = 0.5 - 0.5 * std::cos(2 * kPi * 0.6 * t);
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  rotationAt(m, f, kLFemur) = rotationAt(m, f, kRFemur) = aroundAxis(x, 1.1 * d);
  rotationAt(m, f, kLTibia) = rotationAt(m, f, kRTibia) = aroundAxis(x, -1.6 * d);
  rotationAt(m, f, kLFoot) = rotationAt(m, f, kRFoot) = aroundAxis(x, 0.5 * d);
  rotationAt(m, f, kLHumerus) = aroundAxis(Eigen::Vector3d::UnitY(), -1.3);
  rotationAt(m, f, kRHumerus) = aroundAxis(Eigen::Vector3d::UnitY(), 1.3);
  translationAt(m, f, kRoot) = Eigen::Vector3d(0, 86 - 30 * d, 0);
}

inline void stand(Motion&, int, double) {}

// A motion made of behaviours of the given lengths (frames) in order.
inline Motion sequence(double fps, const std::vector<std::pair<Behaviour, int>>& parts) {
  int frames = 0;
  for (const auto& p : parts) frames += p.second;
  Motion m = fixtureSkeleton(fps, frames);
  int f = 0;
  for (const auto& [behaviour, length] : parts)
    for (int i = 0; i < length; ++i, ++f) behaviour(m, f, i / fps);
  return m;
}

}  // namespace motionseg::test

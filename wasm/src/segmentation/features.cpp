// Frame features (paper Section 5): centre distances and velocity, see features.h.
#include "motionseg/segmentation/features.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "model/fixed_order_math.h"
#include "motionseg/model/kinematics.h"
#include "motionseg/segmentation/reduction.h"
#include "motionseg/segmentation/splices.h"

namespace motionseg {
namespace {

// Angle-axis vector (radians) of a unit quaternion, taking the shorter way round so that q
// and -q (the same rotation) give the same answer. fixedAtan2: the C library's atan2 is not the
// same bits natively and in WebAssembly.
Eigen::Vector3d logMap(Eigen::Quaterniond q) {
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  Eigen::Vector3d v = q.vec();
  double s = v.norm();
  if (s < 1e-12) return 2.0 * v;  // small angle: log(q) ~ 2 * vec(q)
  double angle = 2.0 * detail::fixedAtan2(s, q.w());
  return v * (angle / s);
}

// Box filter of half-width h (frames) along each row, clamped at the ends and at the splices
// (increasing frames where a new piece begins): the mean of the samples of the frame's own
// piece inside the window.
Eigen::MatrixXd boxFilter(const Eigen::MatrixXd& x, int h, const std::vector<int>& splices) {
  const Eigen::Index n = x.cols();
  if (h <= 0 || n == 0) return x;
  Eigen::MatrixXd prefix(x.rows(), n + 1);
  prefix.col(0).setZero();
  for (Eigen::Index f = 0; f < n; ++f) prefix.col(f + 1) = prefix.col(f) + x.col(f);
  Eigen::MatrixXd out(x.rows(), n);
  Eigen::Index pieceStart = 0;
  auto next = splices.begin();
  for (Eigen::Index f = 0; f < n; ++f) {
    if (next != splices.end() && *next == f) pieceStart = *next++;
    const Eigen::Index pieceEnd = next != splices.end() ? *next : n;
    Eigen::Index a = std::max<Eigen::Index>(pieceStart, f - h);
    Eigen::Index b = std::min<Eigen::Index>(pieceEnd, f + h + 1);
    out.col(f) = (prefix.col(b) - prefix.col(a)) / double(b - a);
  }
  return out;
}

// Root-mean-square distance of the columns from their mean.
double rmsDeviation(const Eigen::MatrixXd& x) {
  if (x.cols() == 0) return 0;
  Eigen::VectorXd mean = x.rowwise().mean();
  return std::sqrt((x.colwise() - mean).squaredNorm() / double(x.cols()));
}

}  // namespace

int restVerticalAxis(const Motion& motion, const KeyJoints& keys) {
  const int joints = motion.jointCount();
  if (joints == 0) return 1;
  // Rest frames are world-aligned, so rest positions are sums of offsets.
  std::vector<Eigen::Vector3d> origin(joints);
  for (int j = 0; j < joints; ++j) {
    const Joint& joint = motion.joints[j];
    origin[j] =
        joint.parent >= 0 ? Eigen::Vector3d(origin[joint.parent] + joint.offset) : Eigen::Vector3d::Zero().eval();
  }
  Eigen::Vector3d legs = Eigen::Vector3d::Zero();
  for (int k : {8, 11}) {  // lfoot, rfoot (kKeyJointNames)
    const int j = keys.joint[k];
    if (j >= 0 && j < joints) legs += origin[j] + motion.joints[j].tip - origin[0];
  }
  Eigen::Vector3d extent = legs.cwiseAbs();
  int axis = 1;  // prefer Y (the common convention) on ties, e.g. a degenerate skeleton
  for (int a : {0, 2})
    if (extent[a] > extent[axis]) axis = a;
  return axis;
}

RawFeatures extractRawFeatures(const Motion& motion, const KeyJoints& keys, const FeatureOptions& options,
                               const std::function<void(double)>& progress) {
  const int frames = motion.frameCount;
  RawFeatures raw;
  raw.verticalAxis = restVerticalAxis(motion, keys);
  raw.bodyHeight = restHeight(motion);
  if (!(raw.bodyHeight > 0) || !std::isfinite(raw.bodyHeight)) raw.bodyHeight = 1;
  const double invHeight = 1.0 / raw.bodyHeight;
  const double fps = motion.fps > 0 ? motion.fps : 120.0;

  raw.centre.resize(kCentreRows, frames);
  raw.rootVelocity.setZero(kRootVelocityRows, frames);
  raw.jointVelocity.setZero(kJointVelocityRows, frames);
  raw.bodyPosition.resize(kBodyPositionRows, frames);
  Eigen::Vector3d upward = Eigen::Vector3d::Zero();
  upward[raw.verticalAxis] = 1;

  Eigen::MatrixXd rootPosition(3, frames);
  raw.poseStep.assign(std::size_t(frames), 0.0);
  raw.upright.assign(std::size_t(frames), 1.0);
  std::array<Eigen::Vector3d, kKeyJointCount> relative, previous;
  Pose pose;
  for (int f = 0; f < frames; ++f) {
    forwardKinematics(motion, f, pose);
    const Eigen::Vector3d& root = pose.origins[0];
    rootPosition.col(f) = root * invHeight;
    double step = f > 0 ? (rootPosition.col(f) - rootPosition.col(f - 1)).norm() : 0.0;
    for (int k = 0; k < kKeyJointCount; ++k) {
      relative[k] = (pose.tips[keys.joint[k]] - root) * invHeight;
      raw.centre(k, f) = relative[k].norm();
      if (f > 0) step = std::max(step, (relative[k] - previous[k]).norm());
    }
    raw.poseStep[std::size_t(f)] = step;
    const Eigen::Vector3d trunk =
        0.5 * (pose.origins[keys.joint[0]] + pose.origins[keys.joint[3]]) - root;  // lhumerus, rhumerus
    if (trunk.norm() > 0) raw.upright[std::size_t(f)] = trunk[raw.verticalAxis] / trunk.norm();
    // lhumerus + lfemur - rhumerus - rfemur: the left side, whichever way the root joint's axes point.
    Eigen::Vector3d left = pose.origins[keys.joint[0]] + pose.origins[keys.joint[6]] - pose.origins[keys.joint[3]] -
                           pose.origins[keys.joint[9]];
    left[raw.verticalAxis] = 0;
    if (left.norm() > 0) left.normalize();
    const Eigen::Vector3d forward = left.cross(upward);
    for (int k = 0; k < kKeyJointCount; ++k) {
      raw.bodyPosition(3 * k, f) = relative[k].dot(forward);
      raw.bodyPosition(3 * k + 1, f) = std::abs(relative[k].dot(left));
      raw.bodyPosition(3 * k + 2, f) = relative[k][raw.verticalAxis];
    }
    previous = relative;
    if (progress && (f & 511) == 511) progress(double(f + 1) / frames);
  }
  if (frames < 2) return raw;
  if (options.splices) raw.splices = detectSplices(raw.poseStep, fps, *options.splices);

  // Per-frame finite differences (Eq. 1), placed at the later frame; frame 0 copies frame 1,
  // and so does the first frame of each piece after a splice the frame after it (the jump is
  // no motion of the body's).
  // They are per second (times fps) so the frame rate does not change the feature.
  Eigen::MatrixXd rootStep(3, frames), jointStep(kJointVelocityRows, frames);
  for (int f = 1; f < frames; ++f) {
    rootStep.col(f) = (rootPosition.col(f) - rootPosition.col(f - 1)) * fps;
    for (int k = 0; k < kKeyJointCount; ++k) {
      const int j = keys.joint[k];
      Eigen::Quaterniond displacement = motion.rotation(f, j) * motion.rotation(f - 1, j).inverse();
      jointStep.block<3, 1>(3 * k, f) = logMap(displacement.normalized()) * fps;
    }
  }
  rootStep.col(0) = rootStep.col(1);
  jointStep.col(0) = jointStep.col(1);
  for (int f : raw.splices) {
    const int from = f + 1 < frames ? f + 1 : f - 1;
    rootStep.col(f) = rootStep.col(from);
    jointStep.col(f) = jointStep.col(from);
  }

  // Differencing amplifies marker jitter by the frame rate (a 1 mm wobble at 120 fps reads as
  // 0.12 m/s), and the velocity of one frame says little about the behaviour anyway; averaging
  // over about +-0.1 s (less than a step or a punch) keeps the motion and drops the noise.
  // Filtering the displacement vectors before taking the horizontal speed keeps the speed of
  // a still root near zero instead of summing noise magnitudes.
  const int h = std::max(0, int(std::lround(options.smoothingSeconds * fps)));
  rootStep = boxFilter(rootStep, h, raw.splices);
  raw.jointVelocity = boxFilter(jointStep, h, raw.splices);
  const int up = raw.verticalAxis;
  for (int f = 0; f < frames; ++f) {
    Eigen::Vector3d v = rootStep.col(f);
    const double vertical = v[up];
    v[up] = 0;
    raw.rootVelocity(0, f) = v.norm();  // speed only: the heading must not matter
    raw.rootVelocity(1, f) = vertical;
  }
  return raw;
}

Eigen::MatrixXd combineFeatures(const RawFeatures& raw, double velocityWeight) {
  const Eigen::Index frames = raw.centre.cols();
  const double weight = velocityWeight < 0 ? 1.0 : velocityWeight;
  auto scaleOf = [](const Eigen::MatrixXd& x) {
    double s = rmsDeviation(x);
    return s > 1e-12 ? 1.0 / s : 1.0;
  };
  Eigen::MatrixXd out(kFeatureRows, frames);
  out.topRows(kCentreRows) = raw.centre * scaleOf(raw.centre);
  // The two velocity groups share the velocity weight: each has unit RMS deviation, so
  // dividing by sqrt(2) gives the velocity block as a whole unit RMS deviation too.
  const double half = weight / std::sqrt(2.0);
  out.middleRows(kCentreRows, kRootVelocityRows) = raw.rootVelocity * (scaleOf(raw.rootVelocity) * half);
  out.bottomRows(kJointVelocityRows) = raw.jointVelocity * (scaleOf(raw.jointVelocity) * half);
  return out;
}

namespace {

// Row `row` of the context at frame f, before its window's mean (contextFeatures).
double contextValue(const RawFeatures& raw, int row, Eigen::Index f) {
  if (row < kCentreRows) return raw.centre(row, f);
  if (row < kCentreRows + kKeyJointCount) return raw.jointVelocity.block<3, 1>(3 * (row - kCentreRows), f).norm();
  if (row == kContextRows - 3) return raw.rootVelocity(0, f);
  if (row == kContextRows - 2) return std::abs(raw.rootVelocity(1, f));
  if (row == kContextRows - 1) return raw.upright[std::size_t(f)];
  return raw.bodyPosition(row - kContextRows, f);
}

int contextHalfWidth(double fps, double windowSeconds) {
  return std::max(0, int(std::lround(windowSeconds * (fps > 0 ? fps : 120.0))));
}

}  // namespace

Eigen::MatrixXd contextFeatures(const RawFeatures& raw, double fps, double windowSeconds, bool positions) {
  const Eigen::Index frames = raw.centre.cols();
  Eigen::MatrixXd x(positions ? kPositionContextRows : kContextRows, frames);
  for (Eigen::Index f = 0; f < frames; ++f)
    for (int row = 0; row < int(x.rows()); ++row) x(row, f) = contextValue(raw, row, f);
  return boxFilter(x, contextHalfWidth(fps, windowSeconds), raw.splices);
}

Eigen::MatrixXd reducedContextFeatures(const RawFeatures& raw, const TimingReduction& reduction, double fps,
                                       double windowSeconds, bool positions) {
  const Eigen::Index frames = raw.centre.cols();
  const int rows = positions ? kPositionContextRows : kContextRows;
  Eigen::MatrixXd out(rows, reduction.reducedCount());
  Eigen::MatrixXd values(1, frames);
  for (int row = 0; row < rows; ++row) {
    for (Eigen::Index f = 0; f < frames; ++f) values(0, f) = contextValue(raw, row, f);
    out.row(row) = reduceColumns(reduction, boxFilter(values, contextHalfWidth(fps, windowSeconds), raw.splices));
  }
  return out;
}

std::vector<std::string> contextRowNames(bool positions) {
  std::vector<std::string> names;
  for (const char* joint : kKeyJointNames) names.push_back(std::string(joint) + " centre distance");
  for (const char* joint : kKeyJointNames) names.push_back(std::string(joint) + " speed");
  names.push_back("root speed");
  names.push_back("root vertical speed");
  names.push_back("trunk uprightness");
  if (positions)
    for (const char* joint : kKeyJointNames)
      for (const char* axis : {" forward", " sideways", " up"}) names.push_back(std::string(joint) + axis);
  return names;
}

std::vector<std::string> featureRowNames() {
  std::vector<std::string> names;
  for (const char* joint : kKeyJointNames) names.push_back(std::string(joint) + " centre distance");
  names.push_back("root horizontal speed");
  names.push_back("root vertical velocity");
  for (const char* joint : kKeyJointNames)
    for (const char* axis : {"x", "y", "z"}) names.push_back(std::string(joint) + " angular velocity " + axis);
  return names;
}

std::vector<int> contextMirrorRows(bool positions) {
  // A key joint's mirror is the one whose name differs only in its l/r prefix.
  std::array<int, kKeyJointCount> mirrorJoint{};
  for (int k = 0; k < kKeyJointCount; ++k) {
    std::string name = kKeyJointNames[std::size_t(k)];
    name[0] = name[0] == 'l' ? 'r' : 'l';
    for (int m = 0; m < kKeyJointCount; ++m)
      if (name == kKeyJointNames[std::size_t(m)]) mirrorJoint[std::size_t(k)] = m;
  }
  std::vector<int> rows(positions ? kPositionContextRows : kContextRows);
  for (int r = 0; r < int(rows.size()); ++r) rows[r] = r;
  for (int k = 0; k < kKeyJointCount; ++k) {
    rows[k] = mirrorJoint[std::size_t(k)];                              // centre distance
    rows[kCentreRows + k] = kCentreRows + mirrorJoint[std::size_t(k)];  // angular speed
    if (positions)                                                      // forward, sideways, up
      for (int axis = 0; axis < 3; ++axis)
        rows[kContextRows + 3 * k + axis] = kContextRows + 3 * mirrorJoint[std::size_t(k)] + axis;
  }
  return rows;
}

FrameDistances::FrameDistances(const Eigen::MatrixXd& features, const std::vector<int>& order)
    : frames_(order.empty() ? int(features.cols()) : int(order.size())),
      rows_(int(features.rows())),
      byFeature_(std::size_t(rows_) * std::size_t(frames_)) {
  for (int j = 0; j < frames_; ++j) {
    const int column = order.empty() ? j : order[j];
    for (int r = 0; r < rows_; ++r) byFeature_[std::size_t(r) * frames_ + j] = features(r, column);
  }
}

namespace {
// out[j] = sum over rows r of (y(r) - x_r[first + j])^2 for j < count, in row order.
template <typename Feature>
void squaredDistances(const std::vector<double>& byFeature, int rows, int frames, Feature y, int first, int count,
                      double* out) {
  std::fill(out, out + count, 0.0);
  for (int r = 0; r < rows; ++r) {
    const double a = y(r);
    const double* b = byFeature.data() + std::size_t(r) * frames + first;
    for (int j = 0; j < count; ++j) {
      const double diff = a - b[j];
      out[j] += diff * diff;
    }
  }
}
}  // namespace

void FrameDistances::squared(int i, int first, int last, double* out) const {
  squaredDistances(
      byFeature_, rows_, frames_, [&](int r) { return byFeature_[std::size_t(r) * frames_ + i]; }, first, last - first,
      out);
}

void FrameDistances::euclidean(int i, int first, int last, double* out) const {
  squared(i, first, last, out);
  for (int j = 0; j < last - first; ++j) out[j] = std::sqrt(out[j]);
}

void FrameDistances::euclideanFrom(const double* y, double* out) const {
  squaredDistances(
      byFeature_, rows_, frames_, [&](int r) { return y[r]; }, 0, frames_, out);
  for (int j = 0; j < frames_; ++j) out[j] = std::sqrt(out[j]);
}

double frameDistance(const Eigen::MatrixXd& features, int i, int j) {
  double sum = 0;
  const double* a = features.col(i).data();
  const double* b = features.col(j).data();
  for (Eigen::Index r = 0; r < features.rows(); ++r) {
    double d = a[r] - b[r];
    sum += d * d;
  }
  return std::sqrt(sum);
}

}  // namespace motionseg

// Frame features and the distance between two frames (paper Section 5).
//
// Conventions
// - Frames: 0-based ORIGINAL frames of the Motion; one column per frame.
// - Lengths are divided by the rest skeleton's height (restHeight), so features are free of
//   the file's length unit; times are in seconds, so they are free of the frame rate.
// - The vertical axis is the axis along which the rest skeleton's legs point (root to the foot
//   key joints' tips): Y for CMU ASF/BVH. (Not the axis of largest extent: in a T-pose the
//   arm span can exceed the height.)
// - Every feature is invariant to where the performer stands and which way they face: only
//   distances to the root, the root's horizontal speed and vertical velocity, the trunk's tilt
//   from the vertical and the key joints' LOCAL rotations enter; the heading never does.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "motionseg/model/key_joints.h"
#include "motionseg/model/motion.h"
#include "motionseg/segmentation/splices.h"

namespace motionseg {

// Row layout of RawFeatures/combined features.
constexpr int kCentreRows = kKeyJointCount;             // |tip_j - root| / height
constexpr int kRootVelocityRows = 2;                    // horizontal speed, vertical velocity
constexpr int kJointVelocityRows = 3 * kKeyJointCount;  // log(r' r^-1) per second, per key joint
constexpr int kFeatureRows = kCentreRows + kRootVelocityRows + kJointVelocityRows;
constexpr int kBodyPositionRows = 3 * kKeyJointCount;  // forward, sideways, up per key joint

struct RawFeatures {
  // kCentreRows x frames: distance from the root (joint 0 origin) to each key joint's tip
  // (Table 1), in rest-skeleton heights.
  Eigen::MatrixXd centre;
  // Per frame: how upright the trunk is, the vertical component of the unit vector from the root
  // to the midpoint of the shoulders (the humerus key joints' origins): 1 standing, 0 lying,
  // negative upside down. Distances from the root alone do not tell lying from standing.
  std::vector<double> upright;
  // kBodyPositionRows x frames: each key joint's tip relative to the root in the body's own
  // frame, in rest-skeleton heights: forward, sideways (the distance to either side, so that
  // left and right are each other's mirror image) and up. The body's frame: up is the vertical
  // axis, sideways the horizontal direction from the right hip and shoulder to the left ones
  // (the femur and humerus origins), forward the third. A centre distance says how far a hand is
  // from the root, not whether it is raised or held out in front.
  Eigen::MatrixXd bodyPosition;
  // kRootVelocityRows x frames: root horizontal speed and signed vertical velocity, in
  // heights per second (Eq. 1's root displacement, heading removed).
  Eigen::MatrixXd rootVelocity;
  // kJointVelocityRows x frames: angular velocity of each key joint's local rotation, the
  // angle-axis vector of the displacement quaternion r' r^-1 (Eq. 1) in radians per second,
  // expressed in the parent's frame.
  Eigen::MatrixXd jointVelocity;
  // Per frame: how far the pose moved since the previous frame, the largest displacement of the
  // root or of a key joint's tip relative to the root, in rest-skeleton heights (0 at frame 0).
  // Unsmoothed: a splice (splices.h) is one frame's jump.
  std::vector<double> poseStep;
  // Frames where a new piece of recording begins (splices.h), when FeatureOptions asked for
  // them: no difference or mean above reaches across one.
  std::vector<int> splices;
  double bodyHeight = 1;  // file units, the divisor of every length above
  int verticalAxis = 1;   // 0 = x, 1 = y, 2 = z
};

struct FeatureOptions {
  // Half-width of the box filter applied to the per-frame finite differences, in seconds.
  double smoothingSeconds = 0.1;
  // Splices are found with these options (splices.h); none: the motion is one piece.
  std::optional<SpliceOptions> splices;
};

// Vertical axis (0..2) of the rest skeleton: the largest component of root-to-feet.
int restVerticalAxis(const Motion& motion, const KeyJoints& keys);

// Per-frame features of every original frame; progress(fraction in [0, 1]) is called now
// and then during the forward kinematics, which is most of the work.
RawFeatures extractRawFeatures(const Motion& motion, const KeyJoints& keys, const FeatureOptions& options = {},
                               const std::function<void(double)>& progress = {});

// The combined feature (kFeatureRows x frames): each group (centre distances, root velocity,
// joint velocities) is divided by its RMS deviation over the sequence so that none swamps
// another whatever the motion; the velocity groups together are then scaled by
// velocityWeight relative to the centre distances (< 0: balanced, i.e. 1). A group that never
// changes is left unscaled (it contributes nothing to any distance).
Eigen::MatrixXd combineFeatures(const RawFeatures& raw, double velocityWeight = -1);

// Behaviour context of each frame, for the density-peak clustering (cfsfdp.h): the means over
// +-windowSeconds of the centre distances (12 rows), the key joints' angular speeds |omega|
// (12 rows, rad/s), the root's horizontal speed and the magnitude of its vertical velocity
// (heights/s) and the trunk's uprightness (RawFeatures::upright): kContextRows x frames; with
// `positions`, the means of the key joints' body-frame positions (RawFeatures::bodyPosition)
// follow: kPositionContextRows. The window never reaches across a splice (RawFeatures::splices);
// a window of 0 s gives each frame's own values.
// Why not the frame features themselves: density peaks need each behaviour to be ONE compact
// cloud. The frames of a cyclic behaviour (walking, clapping) lie on a loop in frame-feature
// space, whose density has several arbitrary maxima, so one behaviour gets several centres
// and a walk blends into a punch through shared poses. A window longer than one cycle
// (about a second) collapses the loop to its centre; speeds replace signed velocities because
// the signed mean over a cycle is about zero. ACA still works on the frame features.
constexpr int kContextRows = 2 * kKeyJointCount + 3;
constexpr int kPositionContextRows = kContextRows + kBodyPositionRows;
Eigen::MatrixXd contextFeatures(const RawFeatures& raw, double fps, double windowSeconds, bool positions = false);

// The same context averaged over each reduced frame of `reduction` (reduction.h reduceColumns:
// column r the mean of its original frames), computed a row at a time: the same values, without
// the take at the original rate (a 60-minute take's 63 rows would hold 218 MB, three times over
// while they are filtered).
struct TimingReduction;
Eigen::MatrixXd reducedContextFeatures(const RawFeatures& raw, const TimingReduction& reduction, double fps,
                                       double windowSeconds, bool positions = false);

// What each row stands for, for display: "<joint> centre distance", "<joint> speed", "root speed",
// "root vertical speed", "trunk uprightness" (kContextRows names), with `positions` then
// "<joint> forward|sideways|up" (kPositionContextRows names); and of the combined feature (kFeatureRows names):
// "<joint> centre distance", "root horizontal speed", "root vertical velocity", "<joint> angular
// velocity x|y|z".
std::vector<std::string> contextRowNames(bool positions = false);
std::vector<std::string> featureRowNames();

// The performer's mirror image in context rows: mirror[r] is the row that row r becomes when
// left and right swap (lhumerus <-> rhumerus, ...); the root's rows stay. kContextRows entries,
// or kPositionContextRows with `positions`.
std::vector<int> contextMirrorRows(bool positions = false);

// Euclidean distance between columns i and j: the paper's frame distance.
double frameDistance(const Eigen::MatrixXd& features, int i, int j);

// The same distances from one frame to a run of frames at once, for the loops over pairs of
// frames (kernel, bandwidth, CFSFDP). A feature-major copy lets the compiler take many frames per SIMD
// instruction, while each distance still sums its features in order 0..d-1, so every value has
// the bits of frameDistance (or of its square), natively and in WebAssembly alike.
class FrameDistances {
 public:
  // Frame j here is column order[j] of features (all columns in turn when order is empty).
  explicit FrameDistances(const Eigen::MatrixXd& features, const std::vector<int>& order = {});
  int frames() const { return frames_; }
  // out[j - first] = |x_i - x_j|^2 for j in [first, last).
  void squared(int i, int first, int last, double* out) const;
  // out[j - first] = |x_i - x_j| for j in [first, last).
  void euclidean(int i, int first, int last, double* out) const;
  // out[j] = |y - x_j| for every frame j here, y given by its features (as many as the rows).
  void euclideanFrom(const double* y, double* out) const;

 private:
  int frames_ = 0, rows_ = 0;
  std::vector<double> byFeature_;  // row r holds feature r of every frame
};

}  // namespace motionseg

// The built-in synthetic sample (see synth.h for skeleton, units and axes).
//
// How a frame is made:
//  1. Each behaviour is one small function from time to a BodyPose: Euler angles per joint
//     (degrees, composed Rz * Ry * Rx exactly like the BVH "Zrotation Yrotation Xrotation"
//     channels, so the written file reads like the authored angles) plus a vertical lift
//     for flight phases.
//  2. Within half a blend of a cut both neighbouring behaviours are evaluated and their
//     joint rotations interpolated; the ground-truth cut is the middle of that blend.
//  3. Smooth noise is added to every joint and the heading turns at the behaviour's rate.
//  4. The root height puts the lowest foot point on the ground (plus the lift), and the
//     root's horizontal position keeps the foot points in contact where they were on the
//     previous frame. Walking speed, turning about the stance foot, the vertical bob and
//     the backward shift of a squat therefore come out of the leg motion instead of being
//     scripted separately, and feet do not skate.
#include "motionseg/synth/synth.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <string>

#include "io/text_scan.h"
#include "model/fixed_order_math.h"
#include "motionseg/error.h"

namespace motionseg {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerDegree = kPi / 180.0;

// The C library's sin and cos are not the same bits everywhere (fixed_order_math.h).
double sine(double x) {
  double s, c;
  detail::fixedSinCos(x, s, c);
  return s;
}
double cosine(double x) {
  double s, c;
  detail::fixedSinCos(x, s, c);
  return c;
}
// Gravity in CMU units (1 unit = 1/0.45 inch = 0.05644 m), so flights last as long as
// their height says.
constexpr double kGravity = 9.81 / (0.0254 / 0.45);
constexpr int kBlendFrames = 36;      // 0.3 s at 120 fps, centred on each cut
constexpr double kContactBand = 0.3;  // a foot point this close to the ground (units) bears weight

// ---------------------------------------------------------------------------------------
// Deterministic randomness: xoshiro256** seeded through splitmix64. The standard library's
// distributions are implementation-defined, so they would give other numbers elsewhere.
class Random {
 public:
  explicit Random(uint64_t seed) {
    // splitmix64 spreads nearby seeds (1, 2, 3...) into unrelated, never all-zero states.
    for (uint64_t& word : state_) {
      seed += 0x9E3779B97F4A7C15ull;
      uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      word = z ^ (z >> 31);
    }
  }

  uint64_t next() {
    const uint64_t result = rotateLeft(state_[1] * 5, 7) * 9;
    const uint64_t shifted = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= shifted;
    state_[3] = rotateLeft(state_[3], 45);
    return result;
  }

  // [0, 1) with 53 random bits: exact in double, so identical everywhere.
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  // [0, n) without modulo bias.
  int below(int n) {
    const uint64_t bound = uint64_t(n);
    const uint64_t limit = UINT64_MAX - UINT64_MAX % bound;
    uint64_t x;
    do x = next();
    while (x >= limit);
    return int(x % bound);
  }

  // Approximately standard normal (Irwin-Hall: the sum of 12 uniforms, minus 6; variance
  // exactly 1, tails cut at +-6). Needs no log, so every platform gets the same bits, and
  // the shape is more than close enough for sensor-like noise.
  double normal() {
    double sum = 0;
    for (int i = 0; i < 12; ++i) sum += uniform();
    return sum - 6.0;
  }

 private:
  static uint64_t rotateLeft(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t state_[4];
};

// ---------------------------------------------------------------------------------------
// Skeleton: CMU BVH joint names, order and nesting; lengths close to a CMU subject's.

enum JointId : int {
  Hips,
  LHipJoint,
  LeftUpLeg,
  LeftLeg,
  LeftFoot,
  LeftToeBase,
  RHipJoint,
  RightUpLeg,
  RightLeg,
  RightFoot,
  RightToeBase,
  LowerBack,
  Spine,
  Spine1,
  Neck,
  Neck1,
  Head,
  LeftShoulder,
  LeftArm,
  LeftForeArm,
  LeftHand,
  LeftFingerBase,
  LeftHandIndex1,
  LThumb,
  RightShoulder,
  RightArm,
  RightForeArm,
  RightHand,
  RightFingerBase,
  RightHandIndex1,
  RThumb,
  kJointCount
};

struct JointSpec {
  const char* name;
  int parent;
  double offset[3];   // from the parent's origin, rest pose
  double endSite[3];  // leaf joints only: the bone's distal end
};

// Zero offsets (LHipJoint, LowerBack, Neck, LeftShoulder, FingerBase, Thumb) are as in the
// CMU conversions: joints that rotate a bone starting where their parent's ends.
constexpr JointSpec kSkeleton[kJointCount] = {
    {"Hips", -1, {0, 0, 0}, {0, 0, 0}},
    {"LHipJoint", Hips, {0, 0, 0}, {0, 0, 0}},
    {"LeftUpLeg", LHipJoint, {1.6, -1.8, 0}, {0, 0, 0}},
    {"LeftLeg", LeftUpLeg, {0, -7.2, 0}, {0, 0, 0}},
    {"LeftFoot", LeftLeg, {0, -7.5, 0}, {0, 0, 0}},
    {"LeftToeBase", LeftFoot, {0, -1.2, 2.1}, {0, 0, 1.2}},
    {"RHipJoint", Hips, {0, 0, 0}, {0, 0, 0}},
    {"RightUpLeg", RHipJoint, {-1.6, -1.8, 0}, {0, 0, 0}},
    {"RightLeg", RightUpLeg, {0, -7.2, 0}, {0, 0, 0}},
    {"RightFoot", RightLeg, {0, -7.5, 0}, {0, 0, 0}},
    {"RightToeBase", RightFoot, {0, -1.2, 2.1}, {0, 0, 1.2}},
    {"LowerBack", Hips, {0, 0, 0}, {0, 0, 0}},
    {"Spine", LowerBack, {0, 2.05, -0.1}, {0, 0, 0}},
    {"Spine1", Spine, {0, 2.05, 0}, {0, 0, 0}},
    {"Neck", Spine1, {0, 0, 0}, {0, 0, 0}},
    {"Neck1", Neck, {0, 1.75, 0.15}, {0, 0, 0}},
    {"Head", Neck1, {0, 1.75, -0.1}, {0, 0, 0}},
    {"LeftShoulder", Spine1, {0, 0, 0}, {0, 0, 0}},
    {"LeftArm", LeftShoulder, {3.3, 1.2, -0.3}, {0, 0, 0}},
    {"LeftForeArm", LeftArm, {5.0, 0, 0}, {0, 0, 0}},
    {"LeftHand", LeftForeArm, {3.5, 0, 0}, {0, 0, 0}},
    {"LeftFingerBase", LeftHand, {0, 0, 0}, {0, 0, 0}},
    {"LeftHandIndex1", LeftFingerBase, {0.7, 0, 0}, {0.55, 0, 0}},
    {"LThumb", LeftHand, {0, 0, 0}, {0.4, 0, 0.4}},
    {"RightShoulder", Spine1, {0, 0, 0}, {0, 0, 0}},
    {"RightArm", RightShoulder, {-3.3, 1.2, -0.3}, {0, 0, 0}},
    {"RightForeArm", RightArm, {-5.0, 0, 0}, {0, 0, 0}},
    {"RightHand", RightForeArm, {-3.5, 0, 0}, {0, 0, 0}},
    {"RightFingerBase", RightHand, {0, 0, 0}, {0, 0, 0}},
    {"RightHandIndex1", RightFingerBase, {-0.7, 0, 0}, {-0.55, 0, 0}},
    {"RThumb", RightHand, {0, 0, 0}, {-0.4, 0, 0.4}},
};

// The Head's top, written as its End Site.
const Eigen::Vector3d kHeadTop(0, 1.9, 0.1);
// A heel point in the foot's frame: the skeleton has no heel joint, but a heel strike and a
// flat foot need one for ground contact.
const Eigen::Vector3d kHeelInFoot(0, -1.2, -0.5);

Eigen::Vector3d specOffset(int joint) {
  const double* o = kSkeleton[joint].offset;
  return {o[0], o[1], o[2]};
}

Eigen::Vector3d specEndSite(int joint) {
  if (joint == Head) return kHeadTop;
  const double* e = kSkeleton[joint].endSite;
  return {e[0], e[1], e[2]};
}

bool isLeaf(int joint) {
  for (int j = 0; j < kJointCount; ++j)
    if (kSkeleton[j].parent == joint) return false;
  return true;
}

// ---------------------------------------------------------------------------------------
// Poses.

struct BodyPose {
  std::array<Eigen::Vector3d, kJointCount> euler;  // degrees (x, y, z), applied Rz * Ry * Rx
  double lift = 0;                                 // root height above ground contact (flight), units
  BodyPose() {
    for (auto& angles : euler) angles.setZero();
  }
};

Eigen::Quaterniond eulerZYX(const Eigen::Vector3d& degrees) {
  using detail::fixedAxisRotation;
  return detail::fixedProduct(detail::fixedProduct(fixedAxisRotation(2, degrees.z() * kRadPerDegree),
                                                   fixedAxisRotation(1, degrees.y() * kRadPerDegree)),
                              fixedAxisRotation(0, degrees.x() * kRadPerDegree));
}

enum class Side { Left, Right };
Side opposite(Side side) { return side == Side::Left ? Side::Right : Side::Left; }

// Angles are authored for the left side; the right side is their mirror image in the body's
// sagittal (YZ) plane, which keeps X rotations and negates Y and Z ones.
void setSided(BodyPose& pose, Side side, JointId left, JointId right, double x, double y, double z) {
  if (side == Side::Left)
    pose.euler[left] = {x, y, z};
  else
    pose.euler[right] = {x, -y, -z};
}

struct LegAngles {
  double flex = 0;       // hip flexion: thigh forward (degrees)
  double knee = 0;       // knee flexion
  double plantar = 0;    // foot pitch relative to flat on the ground, + = toes down
  double abduction = 0;  // thigh outward
  double toe = 0;        // toe bend, + = toes up (push-off)
};

// With the rest pose facing +Z and +X to the left, thigh forward is a negative X rotation
// and knee flexion a positive one. The foot's pitch in the world is the sum of the X
// rotations above it, so the ankle angle below keeps it flat (plantar 0) whatever the
// pelvis, hip and knee do: set the pelvis (Hips) before the legs.
void setLeg(BodyPose& pose, Side side, const LegAngles& leg) {
  const double pelvisPitch = pose.euler[Hips].x();
  setSided(pose, side, LeftUpLeg, RightUpLeg, -leg.flex, 0, leg.abduction);
  setSided(pose, side, LeftLeg, RightLeg, leg.knee, 0, 0);
  setSided(pose, side, LeftFoot, RightFoot, leg.flex - leg.knee - pelvisPitch + leg.plantar, 0, -leg.abduction);
  setSided(pose, side, LeftToeBase, RightToeBase, -leg.toe, 0, 0);
}

struct ArmAngles {
  double elevation = 0;    // upper arm raised from hanging (0) to sideways horizontal (90)
  double forward = 0;      // swing forward: sagittal when hanging, horizontal when raised
  double twist = 0;        // about the upper arm's own axis
  double elbow = 0;        // elbow flexion, bringing the forearm forward
  double protraction = 0;  // shoulder girdle forward (punch reach)
};

// The rest arm points along +-X, so the ZYX order reads naturally: Y swings it in the
// horizontal plane, then Z lowers it; the elbow bends about the upper arm's Y axis.
void setArm(BodyPose& pose, Side side, const ArmAngles& arm) {
  setSided(pose, side, LeftShoulder, RightShoulder, 0, -arm.protraction, 0);
  setSided(pose, side, LeftArm, RightArm, arm.twist, -arm.forward, arm.elevation - 90);
  setSided(pose, side, LeftForeArm, RightForeArm, 0, -arm.elbow, 0);
}

// Forward lean (+), twist toward the left (+) and lean to the right (+), spread over the
// three spine joints the way a real spine bends mostly low and twists mostly high.
void setTrunk(BodyPose& pose, double lean, double twist, double sideLean) {
  pose.euler[LowerBack] = {0.45 * lean, 0.2 * twist, 0.4 * sideLean};
  pose.euler[Spine] = {0.35 * lean, 0.35 * twist, 0.35 * sideLean};
  pose.euler[Spine1] = {0.2 * lean, 0.45 * twist, 0.25 * sideLean};
}

// Pitch (+ = chin down), turn to the left (+), tilt to the right (+).
void setHead(BodyPose& pose, double pitch, double turn, double tilt) {
  pose.euler[Neck1] = {0.5 * pitch, 0.5 * turn, 0.5 * tilt};
  pose.euler[Head] = {0.5 * pitch, 0.5 * turn, 0.5 * tilt};
}

double wrap01(double u) { return u - std::floor(u); }
double smoothstep(double s) { return s * s * (3.0 - 2.0 * s); }
double lerp(double a, double b, double s) { return a + (b - a) * s; }

struct Key {
  double at;  // phase in [0, 1]
  double value;
};

// A keyframed curve over one cycle: eases in and out of every key (zero velocity there,
// as a joint starting and stopping), holds the first/last value outside the keys.
double keyed(std::initializer_list<Key> keys, double u) {
  u = wrap01(u);
  const Key* previous = keys.begin();
  if (u <= previous->at) return previous->value;
  for (const Key* key = keys.begin() + 1; key != keys.end(); ++key) {
    if (u < key->at) {
      const double s = (u - previous->at) / (key->at - previous->at);
      return lerp(previous->value, key->value, smoothstep(s));
    }
    previous = key;
  }
  return previous->value;
}

// Height of a flight that lasts `seconds` under gravity, at fraction s in [0, 1] of it.
double ballistic(double seconds, double s) {
  const double apex = kGravity * seconds * seconds / 8.0;
  return 4.0 * apex * s * (1.0 - s);
}

// ---------------------------------------------------------------------------------------
// Behaviours. Each gets the segment's plan and the time in seconds since the segment's
// start (negative in the blend before it, beyond its length in the blend after it).

struct SegmentPlan {
  int behaviour = 0;
  int start = 0, end = 0;  // frames, end exclusive
  double cycle = 1;        // seconds per cycle
  double phase = 0;        // cycle fraction at the segment's start
  double amplitude = 1;    // scales the main joint excursions
  double yawRate = 0;      // magnitude in degrees per second; the sign is chosen on the way
  Side side = Side::Left;  // leading / waving / first kicking side
};

double cyclePhase(const SegmentPlan& plan, double t) { return t / plan.cycle + plan.phase; }

// Walk and jog share one gait model, differing only in these numbers.
struct GaitStyle {
  double duty;      // stance fraction of the stride: > 0.5 walks (double support), < 0.5 runs
  double hipSwing;  // hip flexion either side of hipBias, degrees
  double hipBias;
  double stanceKnee;  // knee flexion peak in mid-stance (absorbing the load)
  double swingKnee;   // knee flexion peak in swing (foot clearance)
  double pushOff;     // plantar flexion at toe-off
  double trunkLean;
  double pelvisYaw;  // pelvis rotation with the forward leg
  double armSwing;   // shoulder swing either side of armBias
  double armBias;
  double elbow;       // elbow flexion at the back of the swing
  double elbowSwing;  // extra flexion at the front of the swing
};

constexpr GaitStyle kWalkStyle{0.6, 21, 2, 12, 52, 20, 3, 4, 18, 0, 12, 14};
constexpr GaitStyle kJogStyle{0.38, 24, 6, 32, 95, 28, 9, 6, 28, 8, 80, 15};

// Hip flexion over one leg's stride (u = 0 at heel strike). In stance the thigh sweeps back
// at a constant rate, so the planted foot moves back steadily under the body and the body
// advances without surging. In swing the thigh's angular velocity is the stance rate plus an
// early-peaking Beta(2, 4) pulse: it reverses soon after toe-off, passes vertical about 70%
// into the stride, overshoots and drops back onto the heel strike with the stance rate, so
// velocity is continuous at both ends and the foot lands without a jolt.
double hipFlexion(double u, double duty, double swing) {
  const double slope = -2.0 * swing / duty;
  if (u < duty) return swing + slope * u;
  const double tau = (u - duty) / (1.0 - duty);
  const double stanceRate = slope * (1.0 - duty);  // per unit tau
  const double rest = 1.0 - tau, rest4 = rest * rest * rest * rest;
  const double pulseIntegral = 1.0 - rest4 * rest - 5.0 * tau * rest4;
  return -swing + stanceRate * tau + (2.0 * swing - stanceRate) * pulseIntegral;
}

double bump(double u, double from, double to) {
  if (u <= from || u >= to) return 0;
  const double s = sine(kPi * (u - from) / (to - from));
  return s * s;
}

LegAngles gaitLeg(const GaitStyle& style, double u, double amplitude) {
  const double d = style.duty;
  LegAngles leg;
  leg.flex = style.hipBias + hipFlexion(u, d, style.hipSwing * amplitude);
  // The knee starts folding before toe-off, is bent most as the thigh passes ahead of the
  // body (about 3/4 into the stride, as in measured gait) and is straight at heel strike.
  leg.knee = 3 + style.stanceKnee * bump(u, 0, d) + style.swingKnee * amplitude * bump(u, d - 0.1, 1.0);
  leg.plantar =
      keyed({{0, -10}, {0.12, 0}, {d - 0.15, 0}, {d + 0.03, style.pushOff}, {d + 0.18, -2}, {0.9, -8}, {1, -10}}, u);
  leg.toe = keyed({{0, 0}, {d - 0.15, 0}, {d + 0.02, 0.8 * style.pushOff}, {d + 0.12, 0}}, u);
  return leg;
}

BodyPose gaitPose(const GaitStyle& style, const SegmentPlan& plan, double t) {
  const double u = wrap01(cyclePhase(plan, t));  // the left leg's stride phase
  const double a = plan.amplitude;
  BodyPose pose;
  const LegAngles left = gaitLeg(style, u, a);
  const LegAngles right = gaitLeg(style, wrap01(u + 0.5), a);
  // +1 when the left leg is forward, -1 when the right one is.
  const double stride = (left.flex - right.flex) / (2.0 * style.hipSwing * a);
  // The pelvis turns with the forward leg, the chest the other way, the arms opposite the legs.
  pose.euler[Hips] = {0, -style.pelvisYaw * stride, 0};
  setLeg(pose, Side::Left, left);
  setLeg(pose, Side::Right, right);
  setTrunk(pose, style.trunkLean, 2.0 * style.pelvisYaw * stride, 0);
  setHead(pose, -0.5 * style.trunkLean, -style.pelvisYaw * stride, 0);
  for (Side side : {Side::Left, Side::Right}) {
    const double sign = side == Side::Left ? -1.0 : 1.0;
    ArmAngles arm;
    arm.elevation = 8;
    arm.forward = style.armBias + sign * style.armSwing * a * stride;
    arm.elbow = style.elbow + style.elbowSwing * std::max(0.0, arm.forward) / (style.armBias + style.armSwing);
    setArm(pose, side, arm);
  }
  // Flight: from one toe-off to the other foot's strike, when the stance is shorter than
  // half a stride.
  const double halfPhase = wrap01(2.0 * u) * 0.5;  // the same for either leg's half stride
  if (style.duty < 0.5 && halfPhase >= style.duty) {
    const double flight = 0.5 - style.duty;
    pose.lift = ballistic(flight * plan.cycle, (halfPhase - style.duty) / flight);
  }
  return pose;
}

BodyPose walkPose(const SegmentPlan& plan, double t) { return gaitPose(kWalkStyle, plan, t); }
BodyPose jogPose(const SegmentPlan& plan, double t) { return gaitPose(kJogStyle, plan, t); }

// Standing with arms hanging: the base of idle, wave and the still parts of other behaviours.
void setStanding(BodyPose& pose, double kneeBend) {
  for (Side side : {Side::Left, Side::Right}) {
    LegAngles leg;
    leg.flex = 0.5 * kneeBend;
    leg.knee = kneeBend;
    leg.abduction = 2;
    setLeg(pose, side, leg);
    ArmAngles arm;
    arm.elevation = 7;
    arm.forward = 4;
    arm.elbow = 10;
    setArm(pose, side, arm);
  }
}

// Crouch, push off, fly, land, recover; one jump per cycle, arms swinging back then up.
BodyPose jumpPose(const SegmentPlan& plan, double t) {
  const double u = wrap01(cyclePhase(plan, t));
  const double a = plan.amplitude;
  constexpr double takeoff = 0.47, landing = 0.72;
  const double crouch = keyed({{0, 0}, {0.12, 0}, {0.38, 1}, {takeoff, 0}, {landing, 0}, {0.82, 0.6}, {0.95, 0}}, u);
  const double tuck = keyed({{takeoff, 0}, {0.58, 1}, {0.7, 0.1}, {landing, 0}}, u);
  const double pointToes = keyed({{0.38, 0}, {takeoff, 30}, {0.66, 18}, {landing, 0}}, u);
  const double armSwing = keyed({{0, 0}, {0.12, 0}, {0.38, -50}, {0.52, 150}, {0.66, 120}, {0.84, 15}, {1, 0}}, u);
  BodyPose pose;
  setTrunk(pose, 35 * crouch * a + 6 * tuck, 0, 0);
  setHead(pose, -22 * crouch, 0, 0);
  for (Side side : {Side::Left, Side::Right}) {
    LegAngles leg;
    leg.flex = 58 * crouch * a + 45 * tuck;
    leg.knee = 88 * crouch * a + 70 * tuck;
    leg.plantar = pointToes;
    leg.abduction = 3;
    setLeg(pose, side, leg);
    ArmAngles arm;
    arm.elevation = 10;
    arm.forward = armSwing * a;
    arm.elbow = 15 + 10 * crouch;
    setArm(pose, side, arm);
  }
  if (u >= takeoff && u < landing)
    pose.lift = a * ballistic((landing - takeoff) * plan.cycle, (u - takeoff) / (landing - takeoff));
  return pose;
}

// Down with the arms reaching forward for balance, a short hold, back up.
BodyPose squatPose(const SegmentPlan& plan, double t) {
  const double u = wrap01(cyclePhase(plan, t));
  const double depth = plan.amplitude * keyed({{0, 0}, {0.08, 0}, {0.42, 1}, {0.55, 1}, {0.9, 0}}, u);
  BodyPose pose;
  setTrunk(pose, 38 * depth, 0, 0);
  setHead(pose, -25 * depth, 0, 0);
  for (Side side : {Side::Left, Side::Right}) {
    LegAngles leg;
    leg.flex = 95 * depth;
    leg.knee = 120 * depth;
    leg.abduction = 4;  // constant: changing it with both feet planted would slide them apart
    setLeg(pose, side, leg);
    ArmAngles arm;
    arm.elevation = 7 + 10 * depth;
    arm.forward = 4 + 115 * depth;
    arm.elbow = 10 - 5 * depth;
    setArm(pose, side, arm);
  }
  return pose;
}

// Boxing guard with the lead foot forward; straight punches left and right in turn, the
// chest twisting into each.
BodyPose punchPose(const SegmentPlan& plan, double t) {
  const double u = wrap01(cyclePhase(plan, t));
  const double a = plan.amplitude;
  auto extension = [](double phase) { return keyed({{0, 0}, {0.1, 1}, {0.16, 1}, {0.36, 0}}, wrap01(phase)); };
  const Side lead = plan.side;
  const double reachLead = extension(u), reachRear = extension(u - 0.5);
  BodyPose pose;
  const double twist = 16 * a * (reachLead - reachRear) * (lead == Side::Left ? -1 : 1);
  // All of the twist is in the spine: turning the pelvis would slide the staggered feet.
  setTrunk(pose, 8, twist, 0);
  setHead(pose, -6, -0.9 * twist, 0);
  LegAngles front, back;
  front.flex = 20;
  front.knee = 18;
  front.abduction = 4;
  back.flex = -8;
  back.knee = 16;
  back.abduction = 6;
  back.plantar = 8;  // rear heel slightly off the ground
  setLeg(pose, lead, front);
  setLeg(pose, opposite(lead), back);
  for (Side side : {Side::Left, Side::Right}) {
    const double reach = side == lead ? reachLead : reachRear;
    ArmAngles arm;
    arm.elevation = lerp(20, 82, reach);
    arm.forward = lerp(40, 80 * a, reach);
    arm.twist = lerp(0, -20, reach);
    arm.elbow = lerp(120, 5, reach);
    arm.protraction = 14 * reach;
    setArm(pose, side, arm);
  }
  return pose;
}

// Front kicks, alternating legs: chamber the knee, snap the shank out, re-chamber, step
// down; the trunk leans back to balance. Both legs stand alike at the start and end of a
// cycle, where the kicking leg changes.
BodyPose kickPose(const SegmentPlan& plan, double t) {
  const double phase = cyclePhase(plan, t);
  const double u = wrap01(phase);
  const long kickIndex = long(std::floor(phase));
  const Side kicking = (kickIndex % 2 == 0) ? plan.side : opposite(plan.side);
  const double a = plan.amplitude;
  BodyPose pose;
  const double lean = keyed({{0.1, 0}, {0.42, -12}, {0.75, 0}}, u);
  setTrunk(pose, lean, 0, 0);
  setHead(pose, -lean, 0, 0);
  LegAngles kick;
  kick.flex = a * keyed({{0, 0}, {0.1, 0}, {0.3, 70}, {0.42, 85}, {0.55, 70}, {0.75, 0}}, u);
  kick.knee = keyed({{0, 4}, {0.1, 4}, {0.3, 100}, {0.42, 8}, {0.55, 100}, {0.75, 4}}, u);
  kick.plantar = keyed({{0.1, 0}, {0.3, 15}, {0.42, 30}, {0.55, 15}, {0.75, 0}}, u);
  kick.abduction = 3;
  LegAngles support;
  support.knee = 4 + keyed({{0, 0}, {0.2, 12}, {0.55, 12}, {0.8, 0}}, u);
  support.flex = 0.5 * (support.knee - 4);
  support.abduction = 3;
  setLeg(pose, kicking, kick);
  setLeg(pose, opposite(kicking), support);
  const double balance = keyed({{0.1, 0}, {0.42, 1}, {0.75, 0}}, u);
  for (Side side : {Side::Left, Side::Right}) {
    ArmAngles arm;
    arm.elevation = 25 + 10 * balance;
    // Both arms alike between kicks, so nothing jumps when the kicking leg changes.
    arm.forward = side == kicking ? 27.5 - 22.5 * balance : 27.5 + 17.5 * balance;
    arm.elbow = 95;
    setArm(pose, side, arm);
  }
  return pose;
}

// One arm raised, the forearm swinging side to side over the elbow.
BodyPose wavePose(const SegmentPlan& plan, double t) {
  const double angle = 2.0 * kPi * cyclePhase(plan, t);
  BodyPose pose;
  setStanding(pose, 3);
  const Side waving = plan.side;
  ArmAngles arm;
  arm.elevation = 110;
  arm.forward = 20;
  arm.elbow = 0;
  setArm(pose, waving, arm);
  // The forearm bends up about the upper arm's Z axis and swings about it.
  setSided(pose, waving, LeftForeArm, RightForeArm, 0, 0, 70 + 25 * plan.amplitude * sine(angle));
  setSided(pose, waving, LeftHand, RightHand, 0, 0, 10 * sine(angle - 0.6));
  setTrunk(pose, 0, 0, (waving == Side::Left ? 1 : -1) * 3);
  setHead(pose, -3, (waving == Side::Left ? 1 : -1) * 10, 0);
  return pose;
}

// Standing at rest: slow weight shift from foot to foot, breathing, looking around.
BodyPose idlePose(const SegmentPlan& plan, double t) {
  const double angle = 2.0 * kPi * cyclePhase(plan, t);
  BodyPose pose;
  const double sway = 2.5 * plan.amplitude * sine(angle);  // degrees; + shifts to the left
  for (Side side : {Side::Left, Side::Right}) {
    LegAngles leg;
    leg.knee = 5;
    leg.flex = 2.5;
    // Both thighs tilt the same way in the world to carry the pelvis sideways; the mirror
    // in setSided flips the right one, so undo it here.
    leg.abduction = 2 + (side == Side::Left ? -sway : sway);
    setLeg(pose, side, leg);
    ArmAngles arm;
    arm.elevation = 6;
    arm.forward = 3 + 2 * sine(angle + 1.0);
    arm.elbow = 12;
    setArm(pose, side, arm);
  }
  setTrunk(pose, 1.5 * sine(1.7 * angle), 0, 0.8 * sway);
  setHead(pose, 2 * sine(0.6 * angle), 14 * sine(0.45 * angle + 0.5), 0);
  return pose;
}

using PoseFunction = BodyPose (*)(const SegmentPlan&, double t);

struct BehaviourSpec {
  const char* label;
  PoseFunction pose;
  double cycleSeconds;  // nominal, at tempo 1
  // > 0: the segment spans a whole number of these cycle fractions, starting at startPhase,
  // so every segment begins and ends in the same posture: at rest for the keyframed
  // behaviours, in mid-stance for the gaits (the other foot in the air, so blending into a
  // standing pose sets it down instead of dragging both feet). 0: any length, random phase.
  double cycleStep;
  double startPhase;
  bool turns;           // the heading drifts (locomotion)
  double lengthWeight;  // relative share of the sequence
};

constexpr BehaviourSpec kBehaviours[] = {
    {"walk", walkPose, 1.1, 0.5, kWalkStyle.duty / 2, true, 1.2},
    {"jog", jogPose, 0.72, 0.5, kJogStyle.duty / 2, true, 1.0},
    {"jump", jumpPose, 1.5, 1, 0, false, 1.0},
    {"squat", squatPose, 2.6, 1, 0, false, 1.0},
    {"punch", punchPose, 1.3, 1, 0, false, 0.9},
    {"kick", kickPose, 1.7, 1, 0, false, 1.0},
    {"wave", wavePose, 0.5, 0, 0, false, 0.8},
    {"idle", idlePose, 4.2, 0, 0, false, 0.8},
};
constexpr int kBehaviourCount = int(sizeof(kBehaviours) / sizeof(kBehaviours[0]));

// ---------------------------------------------------------------------------------------
// The sequence plan: every behaviour once in a shuffled order, then repeats inserted where
// neither neighbour is the same behaviour, so repeats recur apart from each other.
std::vector<int> planOrder(Random& random, int count) {
  std::vector<int> order(kBehaviourCount);
  for (int i = 0; i < kBehaviourCount; ++i) order[i] = i;
  for (int i = kBehaviourCount - 1; i > 0; --i) std::swap(order[i], order[random.below(i + 1)]);
  while (int(order.size()) < count) {
    const int behaviour = random.below(kBehaviourCount);
    std::vector<int> places;  // insert before index p
    for (int p = 0; p <= int(order.size()); ++p) {
      const bool leftDiffers = p == 0 || order[p - 1] != behaviour;
      const bool rightDiffers = p == int(order.size()) || order[p] != behaviour;
      if (leftDiffers && rightDiffers) places.push_back(p);
    }
    // Empty only when the behaviour sits at both ends and around every gap; another draw
    // then picks a behaviour that fits (the first eight always leave room for some).
    if (places.empty()) continue;
    order.insert(order.begin() + places[random.below(int(places.size()))], behaviour);
  }
  return order;
}

std::vector<SegmentPlan> planSegments(Random& random, int frames) {
  const int count = std::clamp(int(std::lround(frames / 360.0)), kBehaviourCount, 100);
  const std::vector<int> order = planOrder(random, count);
  std::vector<double> weights(count);
  double total = 0;
  for (int i = 0; i < count; ++i) {
    weights[i] = kBehaviours[order[i]].lengthWeight * random.uniform(0.75, 1.25);
    total += weights[i];
  }
  std::vector<SegmentPlan> plan(count);
  double cumulative = 0;
  for (int i = 0; i < count; ++i) {
    SegmentPlan& segment = plan[i];
    const BehaviourSpec& spec = kBehaviours[order[i]];
    segment.behaviour = order[i];
    segment.start = i == 0 ? 0 : plan[i - 1].end;
    cumulative += weights[i];
    segment.end = i + 1 == count ? frames : int(std::lround(frames * cumulative / total));
    const double tempo = random.uniform(0.85, 1.2);
    segment.amplitude = random.uniform(0.85, 1.15);
    segment.side = random.below(2) == 0 ? Side::Left : Side::Right;
    segment.phase = random.uniform();
    segment.yawRate = spec.turns ? random.uniform(5, 14) : 0;
    segment.cycle = spec.cycleSeconds / tempo;
    if (spec.cycleStep > 0) {
      // The tempo decides how many steps fit; the segment's length then sets the exact
      // cycle, so it ends in the posture it began with.
      const double seconds = (segment.end - segment.start) / kSynthFps;
      const double steps = std::max(1.0, double(std::lround(seconds / (segment.cycle * spec.cycleStep))));
      segment.cycle = seconds / (steps * spec.cycleStep);
      segment.phase = spec.startPhase;
    }
  }
  return plan;
}

// ---------------------------------------------------------------------------------------
// Kinematics of the generator's own skeleton (world rotations and origins, root at origin).

struct WorldPose {
  std::array<Eigen::Quaterniond, kJointCount> rotation;
  std::array<Eigen::Vector3d, kJointCount> origin;
};

void solveWorld(const std::array<Eigen::Quaterniond, kJointCount>& local, WorldPose& world) {
  for (int j = 0; j < kJointCount; ++j) {
    const int parent = kSkeleton[j].parent;
    if (parent < 0) {
      world.rotation[j] = local[j];
      world.origin[j].setZero();
    } else {
      world.rotation[j] = world.rotation[parent] * local[j];
      world.origin[j] = world.origin[parent] + world.rotation[parent] * specOffset(j);
    }
  }
}

constexpr int kContactPoints = 6;  // heel, ball, toe tip of each foot

std::array<Eigen::Vector3d, kContactPoints> footPoints(const WorldPose& world) {
  std::array<Eigen::Vector3d, kContactPoints> points;
  int n = 0;
  for (auto [foot, toe] : {std::pair{LeftFoot, LeftToeBase}, std::pair{RightFoot, RightToeBase}}) {
    points[n++] = world.origin[foot] + world.rotation[foot] * kHeelInFoot;
    points[n++] = world.origin[toe];
    points[n++] = world.origin[toe] + world.rotation[toe] * specEndSite(toe);
  }
  return points;
}

// Interpolation of unit quaternions along the shorter arc, renormalised (nlerp): for the
// small angles between neighbouring poses it is indistinguishable from slerp and needs no
// inverse trigonometry.
Eigen::Quaterniond blend(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double s) {
  const double sign = a.dot(b) < 0 ? -1.0 : 1.0;
  Eigen::Quaterniond q(lerp(a.w(), sign * b.w(), s), lerp(a.x(), sign * b.x(), s), lerp(a.y(), sign * b.y(), s),
                       lerp(a.z(), sign * b.z(), s));
  return q.normalized();
}

// Smooth joint noise, like a capture's slow wobble rather than per-frame static: white noise
// low-passed twice (two cascaded AR(1) filters, ~0.2 s each), so even its velocity is smooth
// and the feet do not jitter. Scaled to a standard deviation of about sigma degrees.
class JointNoise {
 public:
  JointNoise(Random& random, double sigmaDegrees) : random_(random) {
    // Stationary standard deviation of the cascade for unit white input, found by running
    // the variance recursion to convergence (plain arithmetic, so the same everywhere).
    double v1 = 0, v12 = 0, v2 = 0;  // Var(stage 1), Cov(stage 1, stage 2), Var(stage 2)
    for (int i = 0; i < 2000; ++i) {
      const double n1 = kKeep * kKeep * v1 + 1.0;
      const double n12 = kKeep * (kKeep * v12 + (1 - kKeep) * (kKeep * v1)) + (1 - kKeep) * 1.0;
      const double n2 = kKeep * kKeep * v2 + 2 * kKeep * (1 - kKeep) * (kKeep * v12) + (1 - kKeep) * (1 - kKeep) * n1;
      v1 = n1, v12 = n12, v2 = n2;
    }
    scale_ = sigmaDegrees / std::sqrt(v2);
    for (auto& axes : first_) axes.fill(0);
    for (auto& axes : second_) axes.fill(0);
    // Run in so the first frame is already in the steady state.
    for (int i = 0; i < 200; ++i) advance();
  }
  void advance() {
    for (int j = 0; j < kJointCount; ++j)
      for (int k = 0; k < 3; ++k) {
        first_[j][k] = kKeep * first_[j][k] + random_.normal();
        second_[j][k] = kKeep * second_[j][k] + (1 - kKeep) * first_[j][k];
      }
  }
  Eigen::Quaterniond rotation(int joint) const {
    // Less on the legs: every wobble there moves a planted foot against the other one.
    const bool leg = (joint >= LHipJoint && joint <= RightToeBase);
    const double scale = leg ? 0.3 * scale_ : scale_;
    return eulerZYX(scale * Eigen::Vector3d(second_[joint][0], second_[joint][1], second_[joint][2]));
  }

 private:
  static constexpr double kKeep = 0.95;
  Random& random_;
  double scale_ = 0;
  std::array<std::array<double, 3>, kJointCount> first_, second_;
};

Motion makeSkeleton(int frames) {
  Motion motion;
  motion.format = "bvh";
  motion.sourceName = "synth";
  motion.fps = kSynthFps;
  motion.frameCount = frames;
  motion.joints.resize(kJointCount);
  for (int j = 0; j < kJointCount; ++j) {
    Joint& joint = motion.joints[j];
    joint.name = kSkeleton[j].name;
    joint.parent = kSkeleton[j].parent;
    joint.offset = specOffset(j);
  }
  // Tips follow the BVH convention (first child's offset, else the End Site), so the sample
  // equals what the BVH loader makes of its own output.
  for (int j = 0; j < kJointCount; ++j) {
    Joint& joint = motion.joints[j];
    joint.tip = isLeaf(j) ? specEndSite(j) : Eigen::Vector3d::Zero();
    for (int c = j + 1; c < kJointCount; ++c)
      if (kSkeleton[c].parent == j) {
        joint.tip = specOffset(c);
        break;
      }
    joint.hasTip = joint.tip.squaredNorm() > 0;
  }
  motion.rotations.resize(std::size_t(frames) * kJointCount);
  motion.translations.resize(std::size_t(frames) * kJointCount);
  return motion;
}

// The performer through the take, frame by frame: the pose of the segment it is in, blended
// with the neighbouring one near a cut, wobbling with noise, turning with its heading; then the
// root placed so that the feet on the ground stay where they are.
class Performer {
 public:
  Performer(Random& random, const std::vector<SegmentPlan>& plan)
      : plan_(plan), noise_(random, 0.5), turnSign_(plan.size(), 0), heading_(random.uniform(-20, 20)) {
    for (auto& point : lastContacts_) point.setZero();
  }

  // Joint rotations and the root's position at frame f.
  void pose(int f, std::array<Eigen::Quaterniond, kJointCount>& local, Eigen::Vector3d& rootPosition) {
    while (f >= plan_[current_].end) ++current_;
    double lift = 0;
    const double yawRate = blendedPose(f, local, lift);
    noise_.advance();
    for (int j = 0; j < kJointCount; ++j) local[j] = (local[j] * noise_.rotation(j)).normalized();
    heading_ += yawRate * kDt;
    local[Hips] = detail::fixedNormalized(
        detail::fixedProduct(detail::fixedAxisRotation(1, heading_ * kRadPerDegree), local[Hips]));
    solveWorld(local, world_);
    const double rootHeight = placeOnGround(f, lift);
    rootPosition = {root_.x(), rootHeight, root_.y()};
  }

 private:
  static constexpr double kDt = 1.0 / kSynthFps;

  // The pose of segment i at frame f, evaluated on its own clock.
  BodyPose evaluate(std::size_t i, int f) {
    const SegmentPlan& segment = plan_[i];
    if (turnSign_[i] == 0) {
      // Locomotion turns back toward the start once away from it, so the performer stays
      // in view; near the start the direction is the segment's own.
      const Eigen::Vector2d forward(sine(heading_ * kRadPerDegree), cosine(heading_ * kRadPerDegree));
      const double towardStart = forward.y() * -root_.x() - forward.x() * -root_.y();
      turnSign_[i] = root_.norm() > 25 ? (towardStart >= 0 ? 1 : -1) : (segment.side == Side::Left ? 1 : -1);
    }
    return kBehaviours[segment.behaviour].pose(segment, (f - segment.start) * kDt);
  }

  // The current segment's pose, blended with its neighbour's within half a blend of a cut;
  // returns the yaw rate (degrees per second) and sets the lift.
  double blendedPose(int f, std::array<Eigen::Quaterniond, kJointCount>& local, double& lift) {
    constexpr int halfBlend = kBlendFrames / 2;
    std::size_t other = current_;
    double otherWeight = 0;  // weight of `other` against `current`, in [0, 0.5]
    if (current_ + 1 < plan_.size() && f >= plan_[current_].end - halfBlend) {
      other = current_ + 1;
      otherWeight = smoothstep((f - (plan_[current_].end - halfBlend) + 0.5) / kBlendFrames);
    } else if (current_ > 0 && f < plan_[current_].start + halfBlend) {
      other = current_ - 1;
      otherWeight = 1.0 - smoothstep((f - (plan_[current_].start - halfBlend) + 0.5) / kBlendFrames);
    }
    const BodyPose pose = evaluate(current_, f);
    lift = pose.lift;
    double yawRate = plan_[current_].yawRate * turnSign_[current_];
    for (int j = 0; j < kJointCount; ++j) local[j] = eulerZYX(pose.euler[j]);
    if (other != current_) {
      const BodyPose neighbour = evaluate(other, f);
      for (int j = 0; j < kJointCount; ++j) local[j] = blend(local[j], eulerZYX(neighbour.euler[j]), otherWeight);
      lift = lerp(lift, neighbour.lift, otherWeight);
      yawRate = lerp(yawRate, plan_[other].yawRate * turnSign_[other], otherWeight);
    }
    return yawRate;
  }

  // The root's height (the lowest foot point on the ground, plus the lift) and its ground
  // position: each foot point pulls the root to where it keeps that point still, by how firmly
  // it is on the ground; with no support (flight) the body keeps its momentum.
  double placeOnGround(int f, double lift) {
    const auto contacts = footPoints(world_);
    double lowest = contacts[0].y();
    for (const auto& point : contacts) lowest = std::min(lowest, point.y());
    const double rootHeight = lift - lowest;
    if (f > 0) {
      Eigen::Vector2d pull(0, 0);
      double support = 0;
      for (int i = 0; i < kContactPoints; ++i) {
        const double height = contacts[i].y() + rootHeight;
        const double weight = std::clamp(1.0 - height / kContactBand, 0.0, 1.0);
        pull += weight * (lastContacts_[i] - Eigen::Vector2d(contacts[i].x(), contacts[i].z()));
        support += weight;
      }
      const double airborne = std::max(0.0, 1.0 - support);
      const Eigen::Vector2d next = (pull + airborne * (root_ + velocity_)) / (support + airborne);
      velocity_ += std::min(1.0, support) * 0.15 * ((next - root_) - velocity_);
      root_ = next;
    }
    for (int i = 0; i < kContactPoints; ++i)
      lastContacts_[i] = root_ + Eigen::Vector2d(contacts[i].x(), contacts[i].z());
    return rootHeight;
  }

  const std::vector<SegmentPlan>& plan_;
  JointNoise noise_;
  std::vector<int> turnSign_;
  double heading_;                  // degrees about +Y; 0 faces +Z
  Eigen::Vector2d root_{0, 0};      // horizontal (x, z) root position
  Eigen::Vector2d velocity_{0, 0};  // per frame, kept through flights
  std::array<Eigen::Vector2d, kContactPoints> lastContacts_;
  WorldPose world_;
  std::size_t current_ = 0;
};

}  // namespace

uint64_t parseSeed(const std::string& text, const std::string& source, const std::string& what) {
  bool digitsOnly = !text.empty() && text.size() <= 20;
  for (char c : text) digitsOnly = digitsOnly && c >= '0' && c <= '9';
  errno = 0;
  char* end = nullptr;
  const unsigned long long value = digitsOnly ? std::strtoull(text.c_str(), &end, 10) : 0;
  if (!digitsOnly || errno == ERANGE || *end != '\0')
    throw InputError(source, 0,
                     what + " must be an integer from 0 to 18446744073709551615, got " + detail::quoteToken(text));
  return uint64_t(value);
}

SynthSample synthesize(const SynthOptions& options) {
  const int frames = options.frames == 0 ? kSynthDefaultFrames : options.frames;
  if (frames < kSynthMinFrames || frames > kSynthMaxFrames)
    throw InputError("synth", 0,
                     "frames must be between " + std::to_string(kSynthMinFrames) + " and " +
                         std::to_string(kSynthMaxFrames) + " (or 0 for the default " +
                         std::to_string(kSynthDefaultFrames) + "), got " + std::to_string(options.frames));
  Random random(options.seed);
  const std::vector<SegmentPlan> plan = planSegments(random, frames);
  Performer performer(random, plan);
  SynthSample sample;
  sample.motion = makeSkeleton(frames);
  Motion& motion = sample.motion;
  std::array<Eigen::Quaterniond, kJointCount> local;
  for (int f = 0; f < frames; ++f) {
    Eigen::Vector3d root;
    performer.pose(f, local, root);
    for (int j = 0; j < kJointCount; ++j) {
      const std::size_t index = std::size_t(f) * kJointCount + j;
      motion.rotations[index] = local[j];
      motion.translations[index] = specOffset(j);
    }
    motion.translations[std::size_t(f) * kJointCount] = root;
  }
  for (const SegmentPlan& segment : plan) {
    TruthSegment truth;
    truth.start = segment.start;
    truth.end = segment.end;
    truth.label = kBehaviours[segment.behaviour].label;
    sample.truth.push_back(truth);
  }
  return sample;
}

}  // namespace motionseg

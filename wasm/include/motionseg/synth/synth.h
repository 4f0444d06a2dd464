// The built-in synthetic sample: a plausible, labelled motion on a CMU-topology skeleton, so
// the tool can be tried (and tested) without any capture data.
//
// Skeleton: the 31 joints of the CMU BVH conversions (Hips, LHipJoint, LeftUpLeg, LeftLeg,
// LeftFoot, LeftToeBase, RHipJoint, ..., LowerBack, Spine, Spine1, Neck, Neck1, Head,
// LeftShoulder, LeftArm, LeftForeArm, LeftHand, LeftFingerBase, LeftHandIndex1, LThumb,
// RightShoulder, ...), in that order, with bone lengths close to a CMU subject's.
// Units: CMU BVH units (the CMU ASF length unit, 1 unit = 1/0.45 inch ~ 5.6 cm); the
// character stands about 27 units (1.5 m) tall from sole to head top, with the hips about
// 17.7 units above the ground. Axes: Y up, the character faces +Z at rest, +X is its left. Rest pose: T-pose with
// legs straight down (CMU's own rest pose splays the legs; straight legs keep the generated
// angles anatomical). Rest frames are world-aligned, as motion.h requires.
//
// Motion: 120 fps; behaviours walk, jog, jump, squat, punch, kick, wave and idle in a seeded
// order with repeats, each segment with its own tempo and amplitude, ~0.3 s blends between
// neighbours (the ground-truth cut is the middle of the blend), feet kept on the ground and
// unslipping by construction, and small smooth joint noise.
//
// Deterministic: the same options give the same motion on every platform, and the same BVH
// bytes: own PRNG (xoshiro256** seeded by splitmix64) and own normal sampling instead of the
// implementation-defined std distributions; besides exact operations (sqrt, floor, lround)
// only std::sin/cos are used, whose last-bit differences between maths libraries vanish in
// the four printed decimals.
#pragma once
#include <cstdint>
#include <vector>

#include "motionseg/evaluation/metrics.h"
#include "motionseg/model/motion.h"

namespace motionseg {

constexpr double kSynthFps = 120.0;
constexpr int kSynthDefaultFrames = 3600;  // 30 s
// Fewer frames cannot hold eight behaviours of a second or more each; more would build a
// motion too large for the browser build to hold comfortably (~1.7 kB per frame).
constexpr int kSynthMinFrames = 1200;
constexpr int kSynthMaxFrames = 36000;

struct SynthOptions {
  uint64_t seed = 1;
  int frames = 0;  // 0 = kSynthDefaultFrames; otherwise within [kSynthMinFrames, kSynthMaxFrames]
};

struct SynthSample {
  Motion motion;                    // format "bvh", sourceName "synth", fps kSynthFps
  std::vector<TruthSegment> truth;  // covers [0, frames) in order; endCut* unset (-1)
};

// Throws InputError("synth", 0, ...) when options.frames is out of range.
// A seed as written: decimal digits only, the whole unsigned 64-bit range (a seed is an
// identifier, not a quantity); else InputError(source, 0, "<what> must be an integer from 0 to
// 18446744073709551615, got '...'").
uint64_t parseSeed(const std::string& text, const std::string& source, const std::string& what);

SynthSample synthesize(const SynthOptions& options);

}  // namespace motionseg

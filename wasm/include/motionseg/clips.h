// Cutting a take into clips (after segmentation): each segment becomes a motion, and a BVH
// file, of its own, for an animator to reuse.
//
// Conventions
// - Frames: 0-based, end exclusive, as in Segment (pipeline.h).
// - Vertical axis: an index 0..2 (x, y, z); clips use the rest skeleton's (restVerticalAxis,
//   features.h), Y for CMU, HDM05 and most BVH. Heading: the angle, about the vertical, of the
//   root's rest axis that follows the vertical cyclically (Z when Y is up), in radians.
// - Only the root moves: its ground-plane position and heading; heights and every other
//   joint's rotation are kept, so the clip's poses are the take's.
#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "motionseg/motion.h"
#include "motionseg/pipeline.h"

namespace motionseg {

// Heading of a root orientation about `verticalAxis` (see above). When the forward axis points
// straight along the vertical, the heading of the third axis stands in for it.
double rootHeading(const Eigen::Quaterniond& rotation, int verticalAxis);

// Turns the root of frames [start, end) about the vertical through frame `start`'s root and
// moves it on the ground plane, so that frame `start` stands at ground point `ground`
// (its vertical coordinate is ignored) facing `heading`. The motion between frames is kept.
void placeRoot(Motion& motion, int start, int end, const Eigen::Vector3d& ground, double heading,
               int verticalAxis);

// Frames [start, end) of motion as a motion of its own (same skeleton and frame rate).
// inPlace: placed (placeRoot) at the ground origin facing heading 0, as a reusable clip is
// expected to start; needs the key joints (key_joints.h) to find the vertical.
// Throws InputError for a range outside [0, frameCount) or an empty one.
Motion extractClip(const Motion& motion, int start, int end, bool inPlace);

// File name of clip `index` (0-based) of `count` cut from the take `takeName`:
// "<stem>_<NN>_<label>.bvh", NN 1-based and zero-padded to the width of count (at least 2),
// stem and label with every run of characters other than letters, digits, '.', '_' and '-'
// replaced by '_' (the studio names its downloads the same way).
std::string clipFileName(const std::string& takeName, int index, int count, const std::string& label);

}  // namespace motionseg

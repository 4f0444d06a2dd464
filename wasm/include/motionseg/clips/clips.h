// Cutting a take into clips (after segmentation): each segment becomes a motion, and a BVH
// file, of its own, for an animator to reuse.
//
// Conventions
// - Frames: 0-based, end exclusive, as in Segment (pipeline.h).
// - Vertical axis: an index 0..2 (x, y, z); clips use the rest skeleton's (restVerticalAxis,
//   features.h), Y for CMU, HDM05 and most BVH. Facing: where the root's rest axis that follows
//   the vertical cyclically (Z when Y is up, X when Z is up) points, on the ground plane.
// - Only the root moves: its ground-plane position and facing; heights and every other
//   joint's rotation are kept, so the clip's poses are the take's.
// - No trigonometry (turns are built from vectors with sqrt), so a clip is the same bits
//   natively and in WebAssembly.
#pragma once
#include <Eigen/Geometry>
#include <string>
#include <string_view>

#include "motionseg/model/motion.h"

namespace motionseg {

// Facing of a root orientation (see above): a unit vector on the ground plane. When the forward
// axis points straight along the vertical, the facing of the third axis stands in for it.
Eigen::Vector3d rootFacing(const Eigen::Quaterniond& rotation, int verticalAxis);

// Turns the root of frames [start, end) about the vertical through frame `start`'s root and
// moves it on the ground plane, so that frame `start` stands at ground point `ground` (its
// vertical coordinate is ignored) with the facing `facing` (a ground-plane direction, any
// length; its vertical component is ignored). The motion between frames is kept.
void placeRoot(Motion& motion, int start, int end, const Eigen::Vector3d& ground, const Eigen::Vector3d& facing,
               int verticalAxis);

// Frames [start, end) of motion as a motion of its own (same skeleton and frame rate).
// inPlace: placed (placeRoot) at the ground origin facing the forward axis (+Z when Y is up),
// as a reusable clip is expected to start; needs the key joints (key_joints.h) to find the
// vertical.
// Throws InputError for a range outside [0, frameCount) or an empty one.
Motion extractClip(const Motion& motion, int start, int end, bool inPlace);

// Frames [start, end) of the take as a file of its own in the take's own format, cut from
// `text`, the text the take was read from (motion.source says where its frames are): the
// lines of those frames exactly as written (values, channel order, comments, line breaks), so
// nothing is converted or rounded, unlike writeBvh's four decimals. BVH: the header as
// written up to "Frames:", the clip's frame count, the Frame Time line, the frames. AMC: the
// header (comments, :FULLY-SPECIFIED, :DEGREES), the frames numbered from 1; it reads with the
// take's ASF. inPlace: each frame's root values are replaced by those of extractClip's
// placement (six decimals, angles kept continuous from frame to frame), every other byte kept;
// this needs a root with three rotation channels and positions along both ground axes.
// Throws InputError for a bad range (as extractClip), for a motion without a layout (built in
// code), for a `text` that is not the take's (another size), or for a root it cannot place.
std::string cutSourceText(const Motion& motion, std::string_view text, int start, int end, bool inPlace);

// The file extension of the take's clips: ".amc" for an ASF/AMC take cut in its own format
// (keepFormat), else ".bvh".
std::string clipExtension(const Motion& motion, bool keepFormat);

// File name of clip `index` (0-based) of `count` cut from the take `takeName`:
// "<stem>_<NN>_<label><extension>", NN 1-based and zero-padded to the width of count (at least 2),
// stem and label with every run of characters other than letters, digits, '.', '_' and '-'
// replaced by '_', each cut to 100 characters (the CLI's files and the studio's downloads both
// get this name).
std::string clipFileName(const std::string& takeName, int index, int count, const std::string& label,
                         const std::string& extension);

}  // namespace motionseg

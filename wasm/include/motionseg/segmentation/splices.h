// Splices (not in the paper): frames where a recording jumps from one pose to another between
// two consecutive frames, as where clips were played one after another or a take was edited
// together. No body moves so: at a splice the pose moves in one frame many times further than in
// each of the frames around it, while real motion, however fast, changes its speed smoothly from
// one frame to the next. A splice is a cut between two behaviours that no window of frames
// needs to find: the pipeline cuts there (pipeline.h).
//
// Frames are ORIGINAL frames, 0-based; a splice at f is the cut between frames f - 1 and f.
#pragma once
#include <vector>

namespace motionseg {

struct SpliceOptions {
  // The step at a splice over the largest step of the frames around it. On the HDM05 tuning
  // half and CMU: seams 3.3 and more, real motion 3.0 at most (docs/pipeline.md).
  double spikeRatio = 3.2;
  // Steps below this (rest-skeleton heights per frame) are never splices: a still pose jitters.
  double minStep = 0.01;
  // How far "around" reaches on each side, in seconds (at least one frame): a glitch that jumps
  // back within it is not a splice.
  double aroundSeconds = 0.1;
};

// poseStep: per frame, how far the pose moved since the previous frame (features.h
// RawFeatures::poseStep). Returns the splice frames, increasing, each in [1, frames).
std::vector<int> detectSplices(const std::vector<double>& poseStep, double fps, const SpliceOptions& options = {});

// The largest step of the frames within `around` frames of f (f itself left out), the yardstick
// a splice is measured against; 0 when there are none.
double stepAround(const std::vector<double>& poseStep, int f, int around);

}  // namespace motionseg

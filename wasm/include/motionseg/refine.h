// Cut refinement, a post-step after ACA (not in the paper).
//
// ACA places cuts on a grid of reduced frames and, with segments of at most nmax frames, it
// may trade a cut's position against how a long behaviour is split into pieces, so a cut that
// CFSFDP had right can end up a second away (CMU 86_01: jump -> walk at 1184 became 1284,
// outside Zhou's 1100-1200). The refinement looks at each cut between two behaviours alone:
// every frame near the cut goes to whichever of the two neighbouring clusters it resembles
// more, under the same frame kernel ACA used (the kernel k-means view of ACA's objective,
// evaluated frame by frame), with the one cut between them.
//
// Frames are REDUCED frames (0-based, end exclusive) unless stated otherwise.
#pragma once
#include <vector>

#include "motionseg/dtak.h"
#include "motionseg/pipeline.h"

namespace motionseg {

// segments: a partition of [0, kernel.n) where neighbours belong to different clusters (ACA's
// result after mergeSameClusterRuns). weights: original frames per reduced frame (one per
// reduced frame, positive). firstFrame[r]: the first original frame of reduced frame r
// (increasing). reachFrames: how far, in ORIGINAL frames, a cut may move either way.
//
// For the cut between segments A (cluster a) and B (cluster b), s_c(f) is the weighted mean
// kernel value between frame f and the frames of cluster c (as labelled on entry). The cut
// moves to the t within reach that maximises
//   sum_{f in [lo, t)} w_f s_a(f) + sum_{f in [t, hi)} w_f s_b(f),
// [lo, hi) being the frames within reach of the cut and inside A and B, so neither segment
// ever becomes empty. Ties go to the t nearest the original cut, then the earlier one. Cuts
// are visited in order; each sees the moves of the ones before it. Cluster ids are unchanged.
// Cost O(cuts * window * n). Throws std::invalid_argument on inconsistent input.
void refineCuts(const FrameKernel& kernel, const std::vector<double>& weights,
                const std::vector<int>& firstFrame, double reachFrames,
                std::vector<Segment>& segments);

}  // namespace motionseg

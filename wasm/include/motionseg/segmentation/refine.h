// Cut refinement, a post-step after ACA (not in the paper).
//
// ACA places cuts on a grid of reduced frames and, with segments of at most nmax frames, it
// may trade a cut's position against how a long behaviour is split into pieces, so a cut that
// CFSFDP had right can end up a second away (CMU 86_01: jump -> walk at 1184 became 1284,
// outside Zhou's 1100-1200). The refinement looks at each cut between two behaviours alone and
// asks which of the two behaviours each frame near it belongs to, in the space where a
// behaviour is one compact cloud: the behaviour context that CFSFDP clusters (features.h
// contextFeatures, min-max normalised as cfsfdp.h does). Every frame within reach goes to
// whichever of the two neighbouring clusters has the nearer mean context, with the one cut
// between them: k-means, frame by frame.
// Why not ACA's frame kernel (an earlier version of this step): it compares poses within a
// cycle, which tells little about which behaviour a frame in a gradual transition belongs to
// (a guard raised while still walking, in 86_01, is a walking frame to the kernel). Measured
// over CMU 86, Subject 13 and four HDM05 joins with the true k: 36 of 48 true cuts found
// against 32 with the kernel (86_01: 6 of 6), accuracy 0.839 against 0.834; on 12 synthetic
// sequences (crossfaded behaviours, where the kernel is at its best) 90 of 108 against 92.
// The context is CFSFDP's own +-1 s: +-0.25-0.75 s, which blur a cut less, found 32-35 of 48.
//
// Frames are REDUCED frames (0-based, end exclusive) unless stated otherwise.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "motionseg/segmentation/segments.h"

namespace motionseg {

// context: one column per reduced frame (the normalised behaviour context). segments: a
// partition of [0, n) where neighbours belong to different clusters (ACA's result after
// mergeSameClusterRuns). weights: original frames per reduced frame (one per reduced frame,
// positive). firstFrame[r]: the first original frame of reduced frame r (increasing).
// reachFrames: how far, in ORIGINAL frames, a cut may move either way.
//
// For the cut between segments A (cluster a) and B (cluster b), with m_c the weighted mean
// context of cluster c (as labelled on entry), the cut moves to the t within reach that
// minimises
//   sum_{f in [lo, t)} w_f |x_f - m_a|^2 + sum_{f in [t, hi)} w_f |x_f - m_b|^2,
// [lo, hi) being the frames within reach of the cut and inside A and B, so neither segment
// ever becomes empty. Ties go to the t nearest the original cut, then the earlier one. Cuts
// are visited in order; each sees the moves of the ones before it. Cluster ids are unchanged.
// Cost O(n * rows + cuts * window * rows). Throws std::invalid_argument on inconsistent input.
//
// evidence, if given, receives for each cut between two clusters what decided it: the frames
// considered and, per frame, |x_f - m_a|^2 and |x_f - m_b|^2 (the cut goes where the second
// becomes the smaller, in the sum above).
struct CutEvidence {
  int cut = 0;    // the refined cut (first reduced frame of B)
  int aca = 0;    // where ACA had put it
  int first = 0;  // reduced frame of toBefore[0] and toAfter[0]
  std::vector<double> toBefore, toAfter;
};
// fixedCuts (increasing reduced frames, e.g. splices): a cut there stays, and no cut moves
// across one.
void refineCuts(const Eigen::MatrixXd& context, const std::vector<double>& weights, const std::vector<int>& firstFrame,
                double reachFrames, std::vector<Segment>& segments, std::vector<CutEvidence>* evidence = nullptr,
                const std::vector<int>& fixedCuts = {});

// Each cut between two behaviours moves to the reduced frame within reachFrames (ORIGINAL
// frames) of it where the change statistic (change.h, `change[r]`: its value at the cut before
// reduced frame r) is largest, without emptying either neighbour or crossing a cut in
// fixedCuts; ties go to the nearest, then the earlier. For a take of short actions, after
// refineCuts: the context places a cut to within a few tenths of a second, blurred by the
// context's own window; where one action turns into another the motion changes most.
// evidence, if given, follows each cut it moves (CutEvidence::cut).
void placeCutsAtChange(const std::vector<double>& change, const std::vector<int>& firstFrame, double reachFrames,
                       std::vector<Segment>& segments, std::vector<CutEvidence>* evidence = nullptr,
                       const std::vector<int>& fixedCuts = {});

// Behaviours shorter than minWeight (the sum of `weights` over their frames, i.e. original
// frames) are absorbed by a neighbour, shortest first, into the neighbour whose cluster has the
// nearer mean context; then neighbours of one cluster are joined. A segment that is a whole
// piece of recording (both its ends a splice in `fixedCuts`, or an end of the take) stays, and
// none is absorbed across a splice. Why: ACA and CFSFDP leave short one-off segments where one
// behaviour turns into another (a turn before a walk ends, sitting down), and no behaviour a
// user wants as a clip is that short; a whole spliced piece is a behaviour however short.
// segments: a partition of the reduced frames, neighbours of different clusters. Cluster ids
// are unchanged (a cluster may empty, unless keepEveryCluster: then a cluster's last segment
// stays, as a forced k is the user's count of behaviours). Deterministic: ties go to the earlier
// segment and, for the neighbour, to the earlier one.
void absorbShortBehaviours(const Eigen::MatrixXd& context, const std::vector<double>& weights, double minWeight,
                           std::vector<Segment>& segments, const std::vector<int>& fixedCuts = {},
                           bool keepEveryCluster = false);

// Two clusters that follow each other in a fixed order are phases of one behaviour: when every
// segment of cluster a (at least minRepeats of them) is followed within its piece of recording
// by a segment of cluster b, and every segment of b follows one of a, b becomes a, and the
// neighbours this joins become one segment; repeated until no such pair is left. A segment that
// begins at a splice in `fixedCuts` follows nothing. Why: lying down on the floor is going down,
// lying and getting up, a basketball throw a wind-up and a release, and ACA gives each phase a
// cluster of its own; two behaviours a performer chooses do not come in the same order every
// time. Once is no evidence of an order: over single occurrences the rule would chain every
// behaviour of a take into one. The truth of 1 of the 17 CMU takes of docs/pipeline.md has such
// a pair (86_07 rotate_body, rotate_arms, twice). segments: a partition whose neighbours belong
// to different clusters; ids are kept (b empties).
void mergeFixedSuccessions(std::vector<Segment>& segments, const std::vector<int>& fixedCuts, int minRepeats);

// The behaviours decoded again frame by frame against their own clusters: each cluster a
// diagonal Gaussian of the space's columns over its segments (linking.h Moments, each row at unit
// variance over the take), each reduced frame's misfit to it the squared distance of the
// window of +-halfWindow frames around it (inside its piece of recording) times its weight, and
// the path through the clusters of least misfit plus a switching cost per cut (Viterbi; none at
// a splice in fixedCuts). The switching cost is the frames' misfit in their own clusters over
// switchSeconds, so it follows the take's own spread; given the change statistic (`change[r]` at
// the cut before reduced frame r, as placeCutsAtChange takes it), a cut before r costs that
// times the take's median change over change[r]: a cut is cheap where the motion changes and
// dear where it flows on. Why: on a take of short actions ACA's segments of one cluster are
// where its DTAK alignments fit; a frame's own window says more about where one action gives
// way to the next, and finds cuts ACA left out (docs/pipeline.md).
// segments: a partition of the columns; the result is one too, ids renumbered by first
// appearance. rate: reduced frames per second of the take (for switchSeconds).
void decodeByClusters(const Eigen::MatrixXd& space, const std::vector<double>& weights, int halfWindow,
                      double switchSeconds, double rate, std::vector<Segment>& segments,
                      const std::vector<int>& fixedCuts = {}, const std::vector<double>& change = {});

}  // namespace motionseg

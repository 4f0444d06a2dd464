// The whole segmentation framework of Zan, Liu & Xing (2019), from a loaded motion to
// labelled segments, with the intermediate results that explain each cut.
//
// Frames in every Segment are ORIGINAL frame numbers: 0-based, end exclusive. Segments
// cover [0, frames) in order, without gaps or overlaps.
//
// Stages: features, with the splices where the recording jumps (features.h, splices.h) -> the
// take's time scale, from the change statistic (change.h: +-1 s windows, or +-0.5 s on a take of
// short actions) -> timing reduction (reduction.h) -> CFSFDP on the behaviour context, k from
// the largest gap of the sorted weights plus candidates split off by a density valley, then
// clusters whose short segments take turns a b a as mirror images (the left and right sides of
// one movement) merged, only when k is automatic (cfsfdp.h) -> ACA on the frame kernel with
// segments of 1 to nmax reduced frames, none across a splice (aca.h) -> at the long time scale
// behaviours under 1.5 s absorbed, cuts refined within one time scale on a context of half
// of it, and on a take of short actions the behaviours decoded again frame by frame against
// their own clusters and each cut placed at the largest change near it, post-steps that are not
// in the paper (refine.h). `energy` is ACA's trace: it does not include the
// refinement. What is not in the paper is an addition that SegmentationParams::additions can leave out (Additions
// below; none of them: the paper).
#pragma once
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "motionseg/model/motion.h"
#include "motionseg/segmentation/segments.h"

namespace motionseg {

// motionseg's stages beyond the paper, each of which can be left out to measure what it brings.
// All of them: motionseg (the default). None: the paper as published, to reproduce it: CFSFDP on
// the reduced frame features (min-max normalised), Eq. 7 on the linear weights searched up to
// rank 20 (k >= 2), each point allocated to its nearest denser point's cluster (the paper names
// no rule; this is Rodriguez & Laio's), consecutive equal labels as the initial segments, ACA
// with segments of 1 to nmax reduced frames, no refinement. A forced k applies either way.
// (Earlier additions that did not earn their keep on the development benchmark, and were
// removed: docs/pipeline.md.)
struct Additions {
  bool context = true;       // CFSFDP (and the refinement) work on the +-1 s behaviour context,
                             // not on the frame features
  bool countChecks = true;   // k: the largest gap of the sorted weights (not Eq. 7), k = 1
                             // possible, at most one cluster per 1.5 s, the split test (cfsfdp.h)
  bool mergeTurns = true;    // mirror-image clusters that take turns (a b a) merged,
                             // and, after ACA, clusters that follow each other in a fixed order
                             // (refine.h mergeFixedSuccessions); automatic k only
  bool windows = true;       // takes over 80 s segmented in linked windows
  bool minBehaviour = true;  // behaviours under 1.5 s absorbed by a neighbour, unless a whole
                             // spliced piece (refine.h absorbShortBehaviours)
  bool refinement = true;    // cuts refined on the context (refine.h); without it `segments` are
                             // ACA's (after the absorption) and `cutDecisions` is empty
  bool splices = true;       // a splice (splices.h) is a cut no segment, feature window or
                             // refinement reaches across
  bool timeScale = true;     // a take of short actions (change.h: its calmest frames still change
                             // within a second) gets windows 0.45 times as long, keeps its short
                             // behaviours and has each cut placed at the largest change near it
  bool decode = true;        // a take of short actions is then decoded frame by frame against its
                             // own clusters (refine.h decodeByClusters); automatic k only
  bool rest = true;          // a take of short actions: a cut where the pose seldom recurs joins
                             // two phases of one action (recurrence.h); automatic k only
  static Additions none() { return {false, false, false, false, false, false, false, false, false, false}; }
  bool operator==(const Additions& o) const {
    return context == o.context && countChecks == o.countChecks && mergeTurns == o.mergeTurns && windows == o.windows &&
           minBehaviour == o.minBehaviour && refinement == o.refinement && splices == o.splices && rest == o.rest &&
           timeScale == o.timeScale && decode == o.decode;
  }
  bool operator!=(const Additions& o) const { return !(*this == o); }
};

struct SegmentationParams {
  Additions additions;          // all: motionseg; Additions::none(): the paper as published
  int knn = 5;                  // K: neighbours for CFSFDP density and allocation (paper: 5)
  int nmax = 60;                // longest ACA segment, in reduced frames (paper: 60)
  int clusters = 0;             // 0: found by CFSFDP (the paper); > 0 forces k
  int downsample = 0;           // keep every n-th frame before merging; 0 = automatic (fps-based)
  double mergeThreshold = -1;   // merge consecutive frames closer than this (feature units);
                                // < 0 = automatic, 0 = no merging
  int maxRun = 5;               // most downsampled blocks one reduced frame may stand for, i.e. at
                                // most maxRun * downsample original-rate samples
  double bandwidthScale = 1.0;  // multiplies the data-driven Gaussian kernel sigma (Eq. 9)
  int maxIterations = 20;       // ACA coordinate-descent iterations at most
  double velocityWeight = -1;   // weight of the velocity group vs centre distances; < 0 = balanced
};

struct StageTimings {
  double features = 0, cfsfdp = 0, aca = 0, total = 0;  // milliseconds
};

struct SegmentationResult {
  int frames = 0;
  double fps = 0;
  SegmentationParams params;  // the parameters used, automatic values resolved

  int k = 0;                         // clusters in the final (ACA) result
  std::vector<Segment> segments;     // final result: ACA's, cuts refined (refine.h)
  std::vector<Segment> acaSegments;  // ACA's result before the refinement: the same segments and
                                     // clusters, each cut where ACA put it (behaviours under the
                                     // shortest absorbed, refine.h)
  int initialK = 0;                  // clusters of the initial segmentation: CFSFDP's, after short
                                     // mirror-image clusters taking turns merged
  std::vector<Segment> initialSegments;
  // The initial segments cut again where the pose changes most (each local maximum of cutChange
  // below; the same segments at the long time scale): the finest cuts the segmentation offers,
  // where a library may cut an unknown segment (library.h applyLibrary). Cluster ids: the
  // initial ones.
  std::vector<Segment> finerSegments;
  std::vector<int> initialWindows{0};  // first original frame of each window the initial
                                       // segmentation was made in: more than one on a long take,
                                       // their clusters linked (linking.h linkParts); the
                                       // decision graph below is the whole take's either way

  std::vector<int> splices;  // original frames where the recording jumps (splices.h); empty
                             // when the addition is left out

  // The take's time scale (Additions::timeScale): the behaviour context's half-width in seconds,
  // 1 or 0.45 on a take of short actions; and what decided it, the change statistic (change.h,
  // squared MMD in [0, 2]) between the second before and the second after at the calmest
  // quarter of the frames (0 when the addition is left out).
  double timeScale = 1;
  double calmChange = 0;

  // On a take of short actions (else empty), per reduced frame: the change at the cut before it
  // (change.h, over +-0.1 s on the pose rows: where the decoding's cuts are cheap and each cut is
  // placed), and how often its pose recurs (recurrence.h, in [0, 1]); restJoined: the original
  // frames of the cuts joined for lying away from rest (fewer than minRestRecurrence within
  // 0.15 s; the addition Additions::rest).
  std::vector<float> cutChange, restRecurrence;
  std::vector<int> restJoined;
  double minRestRecurrence = 0;

  // Timing reduction: reduced frame r stands for original frames
  // [reducedStart[r], reducedStart[r + 1]) (the last one ends at `frames`).
  std::vector<int> reducedStart;
  std::vector<double> reducedWeight;  // how many original-rate samples each stands for

  // CFSFDP decision graph of the whole take, per point, normalised to [0, 1]. A point is a
  // reduced frame, or on a take of more than 3,000 reduced frames every s-th one (the fewest
  // that keep it within 3,000: pipeline.cpp kDecisionPoints); point i stands for original
  // frames [decisionStart[i], decisionStart[i + 1]).
  std::vector<int> decisionStart;
  std::vector<double> rho, delta, weight;
  std::vector<int> centers;             // point indices of the chosen centres
  std::vector<double> sortedWeights;    // weights in descending order (Fig. 5)
  std::vector<double> inflectionRatio;  // per rank, what the count maximised (cfsfdp.h
                                        // findInflection: log gap, or Eq. 7's ratio, Fig. 6)
  int inflection = 0;                   // rank of the inflection point: candidates = ranks [0, inflection)
  std::vector<int> splitRanks;          // ranks >= inflection added as centres by the split test
                                        // (cfsfdp.h: a deep density valley to the nearest denser point)

  std::vector<double> energy;                  // ACA energy J_aca after initialisation and each iteration
  std::vector<std::vector<Segment>> acaTrace;  // the segmentation behind each energy entry,
                                               // in the result's cluster ids (a cluster a later
                                               // iteration emptied: after them)

  // Why each cut between two behaviours sits where it does (refine.h): over the frames the
  // refinement weighed, the squared distance of the behaviour context (normalised, as CFSFDP
  // sees it) to the mean of the cluster before the cut and of the one after; the cut is where
  // the second becomes the nearer, summed over the frames.
  struct CutDecision {
    int cut = 0;              // original frame of the final cut
    int aca = 0;              // where ACA had put it
    std::vector<int> frames;  // original first frame of each reduced frame weighed
    std::vector<double> toBefore, toAfter;
  };
  std::vector<CutDecision> cutDecisions;

  // How much the body moves at each ORIGINAL frame: the length of the frame's velocity features
  // (the root's displacement and the key joints' rotation speeds, Eq. 1, each group at unit RMS
  // deviation over the take, as combineFeatures scales them). 0 where nothing moves. For cutting
  // clips at the stillest moment near a cut.
  std::vector<float> motionAmount;

  // The space CFSFDP clustered and the refinement weighed, per reduced frame, each row min-max
  // normalised to [0, 1] over the take: the behaviour context (features.h contextFeatures), or the
  // frame features when the context is left out. Row-major: space[row * reducedFrames + r];
  // spaceRows[row] names row `row` (features.h contextRowNames / featureRowNames).
  std::vector<std::string> spaceRows;
  std::vector<float> space;

  // Frame-similarity (Gaussian kernel) matrix on a grid of similaritySize x similaritySize
  // reduced frames, row-major; similarityFrames[i] is the original frame of grid row i.
  int similaritySize = 0;
  std::vector<float> similarity;
  std::vector<int> similarityFrames;

  StageTimings timings;
};

// stage: the one running, "features", "cfsfdp" then "aca"; fraction: of the whole run, in [0, 1],
// never falling, 1 at the end. Each stage's share is its measured cost (docs/benchmarks.md: about
// 10 %, 20 % and 70 % of the time), so the bar moves at an even pace on any take.
using ProgressFn = std::function<void(const std::string& stage, double fraction)>;

SegmentationResult segmentMotion(const Motion& motion, const SegmentationParams& params,
                                 const ProgressFn& progress = {});

}  // namespace motionseg

// segmentMotion (pipeline.h): features -> timing reduction -> CFSFDP -> ACA -> original frames.
#include "motionseg/pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "motionseg/aca.h"
#include "motionseg/cfsfdp.h"
#include "motionseg/dtak.h"
#include "motionseg/error.h"
#include "motionseg/features.h"
#include "motionseg/key_joints.h"
#include "motionseg/reduction.h"
#include "motionseg/refine.h"

namespace motionseg {
namespace {

// Initial segments shorter than this are absorbed by a neighbour: no behaviour in a capture
// is shorter than about a second, while CFSFDP labels flicker for a few frames where a
// pose is shared by two behaviours (the stance between walking and punching).
constexpr double kMinInitialSegmentSeconds = 0.5;
// The automatic number of clusters is searched up to one cluster per this many seconds of
// capture (and never beyond CfsfdpOptions::maxClusters). On short joins of 1-2 s actions
// (HDM05 cuts, 11-20 s in all) the weights fall to a few hundredths by rank 15-18, where the
// log-scale Eq. 7 ratios of a smooth tail beat the real inflection at ranks 5-7, and the
// answer was 13-15 clusters for 6-8 behaviours. Measured on CMU 86, Subject 13 and four HDM05
// joins: 1.25-2 s alike (HDM05 accuracy 0.46 -> 0.61), 1 s leaves one join at 14, 2.25 s cuts
// below the true counts; CMU (20-40 s, 4-6 behaviours) is unchanged by any of them.
constexpr double kSecondsPerCluster = 1.5;
// Initial clusters whose segments alternate over this many consecutive segments (a b a b) are
// merged (mergeAlternatingClusters, cfsfdp.h): they are the two half-cycles of one slow
// periodic behaviour. CMU 13_29 (knee raises and squats, ~1.7 s per side) went from 10 to 8
// clusters, accuracy 0.678 -> 0.863; nothing else in CMU 86, Subject 13, the HDM05 joins or
// synthetic seeds 1-6 alternates that long. 3 (a b a) also merged 13_31 and HDM05 bd_mix2
// for the better, but a behaviour between two visits of another is a b a too: CMU 86_01
// (walk, jump, walk, punch, walk) collapsed to 1 cluster, and HDM05 bk_mix1 as well.
constexpr int kMinAlternatingRuns = 4;
// ... and only when each of those segments is at most this long: the half-cycles of a slow
// periodic exercise are short (13_29's all merge with a cap of 2 s, none with 1.5 s), while
// behaviours that do take turns in one take (walk, jump, walk, jump) each last longer.
constexpr double kMaxHalfCycleSeconds = 3.0;
// Two clusters whose short segments take turns a b a (each at most kMaxHalfCycleSeconds) are
// merged when their mean behaviour contexts are mirror images: the mirror of one is nearer the
// other than it is itself, by this factor (mergeMirroredAlternations, cfsfdp.h). Measured on
// every such a b a chain in CMU 86, Subject 13, the HDM05 joins and 80 synthetic sequences:
// the two sides of a bilateral exercise 0.39 (13_31 knee raise) and 0.70 (13_29 one-hand toe
// touch), all other pairs 1.01-1.93; 0.85 sits in that gap. 13_29 0.861 -> 0.918 (k 8 -> 7),
// 13_31 0.821 -> 0.899 (k 7 -> 6); nothing else changes.
constexpr double kMirrorRatio = 0.85;
// Takes longer than this get their initial segmentation window by window, the windows' clusters
// then linked into one set (linkWindows, cfsfdp.h). In a long take the weights rho*delta decay
// smoothly: every repetition of a behaviour brings a density peak of its own, so Eq. 7 finds no
// knee at the true count (CMU 13_29, 13_30 and 13_31 played one after the other, 84 s: the
// inflection at rank 2, where 13_29 alone has it at 10), and the split test cannot tell a new
// behaviour from another repetition of one (valley ratios 0.68-0.72 for both). A window holds
// few repetitions, as the 20-40 s takes CFSFDP does well on. Measured with windows of about
// kWindowSeconds and kLinkRatio: the 13 join 0.695 -> 0.816 (k 5 -> 8 of 7), CMU 86_01 + 86_09
// (78 s) unchanged at 0.943; 18 synthetic takes of 100-300 s 0.630 -> 0.78 (none below 0.6,
// against 5), 12 of 65-80 s 0.671 -> 0.729. Windows of 35-50 s and link ratios of 1.8-3.5 all
// gave the same within 0.01 (30 s windows cut 86_01 + 86_09 into three: 0.859). A forced k
// links the windows' clusters into k: the 13 join with k 6, 7, 8 0.683, 0.748, 0.816, where
// CFSFDP on the whole take gave 0.640, 0.528, 0.693 (its top-weighted centres are then two
// phases of one exercise); the synthetic takes with k 8 0.698 -> 0.740; 86_01 + 86_09 with k
// 6, 7, 8 0.862, 0.943, 0.929 against 0.876, 0.943, 0.927. Shorter takes, all the real ones
// included, are segmented whole, as before.
constexpr double kLongTakeSeconds = 60.0;
constexpr double kWindowSeconds = 40.0;
constexpr double kLinkRatio = 2.5;
// Kernel bandwidth: the mean distance of a frame to its nearest kBandwidthFraction of all
// frames (as Zhou's ACA sets it), so it follows the data's own scale.
constexpr double kBandwidthFraction = 0.02;
// Rows sampled for that mean, which bounds its cost on long sequences at O(rows * n).
constexpr int kBandwidthRows = 800;
constexpr int kSimilarityGrid = 256;
// Half-width of the behaviour-context window CFSFDP clusters on (features.h): longer than one
// cycle of the usual periodic behaviours (a gait cycle, a clap) so each becomes one cloud.
// A 0.7-1 s action (HDM05 hop) is shorter than the window and gets no peak of its own, but
// every alternative measured lost elsewhere (real average 0.827 and synthetic 0.816 with this
// one): a triangle window (86_01 k 3), a box of +-1 s then +-0.5 s (bd_mix1 k 4), rows for two
// windows (1 + 0.5 s: 86_09 k 8; 1 + 2 s: 86_09 precision 0.25, synthetic 0.764), a window per
// frame from the local period (86_01 k 3 or 6, though bd_mix2 0.647 -> 0.89).
constexpr double kContextSeconds = 1.0;
// Shortest ACA segment. With nmin = 1 the dynamic programme may carve one-frame segments out
// of a transition and stop after one sweep; a quarter second is shorter than any behaviour
// yet long enough to stop that (measured 0.25/0.5/0.75 s: 0.25 s best, also the cheapest).
constexpr double kMinAcaSegmentSeconds = 0.25;
// How far the post-ACA refinement (refine.h) may move a cut either way. Measured 0.5, 0.75, 1,
// 1.5 and 2 s over CMU 86, Subject 13 and the HDM05 joins: 0.75 s and more give the same cuts,
// 0.5 s loses 2 of 48; 1 s keeps a margin.
constexpr double kRefineReachSeconds = 1.0;

using Clock = std::chrono::steady_clock;
double millisecondsSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

double kernelBandwidth(const Eigen::MatrixXd& features) {
  const int n = int(features.cols());
  if (n < 2) return 1;
  const int m = std::max(1, int(std::ceil(kBandwidthFraction * (n - 1))));
  const int stride = std::max(1, (n + kBandwidthRows - 1) / kBandwidthRows);
  const FrameDistances distances(features);
  std::vector<double> row(n - 1);  // frame i's distances to every other frame, in frame order
  double sum = 0;
  int rows = 0;
  for (int i = 0; i < n; i += stride) {
    distances.euclidean(i, 0, i, row.data());
    distances.euclidean(i, i + 1, n, row.data() + i);
    std::nth_element(row.begin(), row.begin() + (m - 1), row.end());
    double s = 0;
    for (int k = 0; k < m; ++k) s += row[k];
    sum += s / m;
    ++rows;
  }
  const double sigma = sum / rows;
  // A motion that never moves has all distances 0; any bandwidth gives the same kernel.
  return sigma > 1e-12 && std::isfinite(sigma) ? sigma : 1.0;
}

// Reduced-frame segments to original frames, consecutive segments of one cluster joined.
std::vector<Segment> inOriginalFrames(const std::vector<Segment>& reduced, const TimingReduction& red,
                                      int frames) {
  std::vector<Segment> out;
  for (const Segment& s : reduced) {
    const int a = reducedToOriginal(red, s.start, frames), b = reducedToOriginal(red, s.end, frames);
    if (b > a) out.push_back({a, b, s.cluster});
  }
  return mergeSameClusterRuns(out);
}

// The same, cluster ids renumbered in order of first appearance.
std::vector<Segment> toOriginal(const std::vector<Segment>& reduced, const TimingReduction& red,
                                int frames) {
  std::vector<Segment> out = inOriginalFrames(reduced, red, frames);
  renumberByAppearance(out);
  return out;
}

int distinctClusters(const std::vector<Segment>& segments) {
  int k = 0;
  for (const Segment& s : segments) k = std::max(k, s.cluster + 1);
  return k;
}

// CFSFDP on reduced frames [first, last) of the context, then the initial segments: short ones
// absorbed and, for the automatic k, alternating and mirrored clusters merged (ids local to
// the range). A forced k is the user's count of behaviours: kept as given.
std::vector<Segment> initialSegmentation(const Eigen::MatrixXd& context, const std::vector<double>& weights,
                                         int first, int last, double seconds, double rate,
                                         const SegmentationParams& params, CfsfdpResult* decision = nullptr) {
  const Eigen::MatrixXd points = context.middleCols(first, last - first);
  const std::vector<double> pointWeights(weights.begin() + first, weights.begin() + last);
  CfsfdpOptions options;
  options.knn = params.knn;
  options.clusters = params.clusters;
  options.normalizeFeatures = false;  // done once for the whole take
  const Additions& additions = params.additions;
  if (!additions.countChecks) {
    options.logInflection = false;
    options.singleClusterRatio = options.subPeakValley = options.splitValley = 0;
  } else {
    // At least 2, so that a short capture can still show two behaviours.
    options.maxClusters =
        int(std::clamp(std::floor(seconds / kSecondsPerCluster), 2.0, double(options.maxClusters)));
  }
  CfsfdpResult dp = cfsfdp(points, options);
  std::vector<Segment> segments =
      labelsToSegments(dp.labels, pointWeights, additions.absorbShort ? kMinInitialSegmentSeconds * rate : 0.0, points);
  if (params.clusters == 0 && additions.mergeTurns) {
    segments = mergeAlternatingClusters(segments, kMinAlternatingRuns, pointWeights,
                                        kMaxHalfCycleSeconds * rate);
    // Mirrored rows are context rows: on the frame features there is no mirror test.
    if (additions.context)
      segments = mergeMirroredAlternations(segments, points, contextMirrorRows(), pointWeights,
                                           kMaxHalfCycleSeconds * rate, kMirrorRatio);
  }
  if (decision) *decision = std::move(dp);
  return segments;
}

void validate(const SegmentationParams& p) {
  auto fail = [](const std::string& what) { throw InputError("parameters", 0, what); };
  if (p.knn < 1) fail("knn must be at least 1");
  if (p.nmax < 1) fail("nmax must be at least 1");
  if (p.clusters < 0) fail("clusters must be 0 (automatic) or more");
  if (p.downsample < 0) fail("downsample must be 0 (automatic) or more");
  if (!std::isfinite(p.mergeThreshold)) fail("mergeThreshold must be a number");
  if (p.maxRun < 1) fail("maxRun must be at least 1");
  if (!(p.bandwidthScale > 0) || !std::isfinite(p.bandwidthScale))
    fail("bandwidthScale must be greater than 0");
  if (p.maxIterations < 0) fail("maxIterations must be 0 or more");
  if (!std::isfinite(p.velocityWeight)) fail("velocityWeight must be a number");
}

}  // namespace

SegmentationResult segmentMotion(const Motion& motion, const SegmentationParams& params,
                                 const ProgressFn& progress) {
  validate(params);
  const std::string file = motion.messageName();
  // The loaders refuse other rates (error.h); a motion built in code gets the same answer.
  if (!frameRateWithinLimits(motion.fps))
    throw InputError(file, 0, "the frame rate " + std::to_string(motion.fps) + " is outside " +
                                  frameRateLimits());
  const auto started = Clock::now();
  auto report = [&](const char* stage, double fraction) {
    if (progress) progress(stage, std::clamp(fraction, 0.0, 1.0));
  };

  SegmentationResult result;
  result.frames = std::max(0, motion.frameCount);
  result.fps = motion.fps;
  result.params = params;
  const int frames = result.frames;
  const double rate = motion.fps;  // frames per second, checked above

  // 1-3. Key joints, features of every original frame, timing reduction.
  auto t = Clock::now();
  report("features", 0);
  const KeyJoints keys = resolveKeyJoints(motion);
  const RawFeatures raw =
      extractRawFeatures(motion, keys, {}, [&](double f) { report("features", 0.9 * f); });
  const double velocityWeight = params.velocityWeight < 0 ? 1.0 : params.velocityWeight;
  const Eigen::MatrixXd features = combineFeatures(raw, velocityWeight);
  // Values within the loaders' limits cannot overflow here; this keeps gaussianKernel's
  // invalid_argument (an internal error) from ever being what bad input gets.
  if (!features.allFinite())
    throw InputError(file, 0, "the motion's values are too large to segment (the features overflow)");
  result.motionAmount.resize(std::size_t(frames));
  for (int f = 0; f < frames; ++f)
    result.motionAmount[std::size_t(f)] = float(features.col(f).tail(kRootVelocityRows + kJointVelocityRows).norm());
  const TimingReduction red =
      reduceTiming(features, motion.fps, {params.downsample, params.mergeThreshold, params.maxRun});
  result.params.downsample = red.step;
  result.params.mergeThreshold = red.mergeThreshold;
  result.params.velocityWeight = velocityWeight;
  result.reducedStart = red.start;
  result.reducedWeight = red.weight;
  const int n = red.reducedCount();
  // Normalised once: CFSFDP, the absorption of short initial segments and the cut refinement
  // all measure behaviours in this one space (the paper's CFSFDP: the frame features).
  const Additions& additions = params.additions;
  const Eigen::MatrixXd context = normaliseRows(
      additions.context ? reduceColumns(red, contextFeatures(raw, motion.fps, kContextSeconds)) : red.features);
  result.spaceRows = additions.context ? contextRowNames() : featureRowNames();
  result.space.resize(std::size_t(context.rows()) * std::size_t(context.cols()));
  for (Eigen::Index row = 0; row < context.rows(); ++row)
    for (Eigen::Index r = 0; r < context.cols(); ++r)
      result.space[std::size_t(row) * std::size_t(context.cols()) + std::size_t(r)] = float(context(row, r));
  report("features", 1);
  result.timings.features = millisecondsSince(t);

  // 4. Initial segmentation.
  t = Clock::now();
  report("cfsfdp", 0);
  std::vector<Segment> initialReduced;
  if (n >= 2) {
    const double seconds = frames / rate;
    // The decision graph of the whole take, which the teaching plots show in any case.
    CfsfdpResult dp;
    initialReduced = initialSegmentation(context, red.weight, 0, n, seconds, rate, params, &dp);
    result.rho = std::move(dp.rho);
    result.delta = std::move(dp.delta);
    result.weight = std::move(dp.weight);
    result.centers = std::move(dp.centers);
    result.sortedWeights = std::move(dp.sortedWeights);
    result.inflectionRatio = std::move(dp.inflectionRatio);
    result.inflection = dp.inflection;
    result.subPeakRanks = std::move(dp.subPeakRanks);
    result.splitRanks = std::move(dp.splitRanks);
    report("cfsfdp", 0.8);
    // At least two windows, of at least two reduced frames each.
    const int windows = std::min(std::max(2, int(std::lround(seconds / kWindowSeconds))), n / 2);
    if (additions.windows && seconds > kLongTakeSeconds && windows >= 2) {
      // Each window finds its own count; a forced k is how many behaviours their clusters are
      // linked into (nearest first, the clusters of one window only when no other link is left).
      SegmentationParams automatic = params;
      automatic.clusters = 0;
      std::vector<WindowSegmentation> parts;
      for (int w = 0; w < windows; ++w) {
        const int first = int((long long)w * n / windows), last = int((long long)(w + 1) * n / windows);
        const double windowSeconds = ((last < n ? red.start[last] : frames) - red.start[first]) / rate;
        parts.push_back({first, initialSegmentation(context, red.weight, first, last, windowSeconds, rate, automatic)});
      }
      std::vector<Segment> linked = linkWindows(parts, context, red.weight, kLinkRatio, params.clusters);
      // Windows with fewer clusters in all than a forced k cannot make it: the whole take's answer stays.
      if (params.clusters == 0 || distinctClusters(linked) == params.clusters) {
        initialReduced = std::move(linked);
        result.initialWindows.clear();
        for (const WindowSegmentation& part : parts) result.initialWindows.push_back(red.start[part.offset]);
      }
    }
  } else if (n == 1) {
    result.rho = result.delta = result.weight = result.sortedWeights = {1.0};
    result.inflectionRatio = {0.0};
    result.centers = {0};
    result.inflection = 1;
    initialReduced = {{0, 1, 0}};
  }
  result.initialSegments = toOriginal(initialReduced, red, frames);
  result.initialK = distinctClusters(result.initialSegments);
  report("cfsfdp", 1);
  result.timings.cfsfdp = millisecondsSince(t);

  // 5. ACA from the initial segmentation, on the Gaussian frame kernel.
  t = Clock::now();
  report("aca", 0);
  if (n >= 2) {
    // ACA compares frames with the frame features, not the context: DTAK aligns the
    // within-cycle detail, which is what places a cut on the right frame.
    const double sigma = kernelBandwidth(red.features) * params.bandwidthScale;
    const FrameKernel kernel = gaussianKernel(red.features, sigma);
    report("aca", 0.05);
    AcaOptions options;
    options.nmax = params.nmax;
    options.maxIterations = params.maxIterations;
    options.nmin = additions.minSegment ? std::max(1, int(std::lround(kMinAcaSegmentSeconds * rate / red.step))) : 1;
    // AcaOptions needs nmax >= 2 nmin; a user's short nmax wins over the default nmin.
    if (options.nmax < 2 * options.nmin) options.nmin = std::max(1, options.nmax / 2);
    const AcaResult aca = alignedClusterAnalysis(kernel, red.weight, initialReduced, options,
                                                 [&](double f) { report("aca", 0.05 + 0.95 * f); });
    result.energy = aca.energy;
    // The trace in the result's cluster ids: numbered by first appearance in the result (as
    // toOriginal numbers it), then in the trace for clusters a later iteration emptied.
    std::vector<Segment> numbered = aca.segments;
    for (const auto& entry : aca.trace) numbered.insert(numbered.end(), entry.begin(), entry.end());
    renumberByAppearance(numbered);
    auto entryStart = numbered.cbegin() + std::ptrdiff_t(aca.segments.size());
    for (const auto& entry : aca.trace) {
      const auto entryEnd = entryStart + std::ptrdiff_t(entry.size());
      result.acaTrace.push_back(inOriginalFrames({entryStart, entryEnd}, red, frames));
      entryStart = entryEnd;
    }
    std::vector<Segment> behaviours = mergeSameClusterRuns(aca.segments);
    result.acaSegments = toOriginal(behaviours, red, frames);
    std::vector<CutEvidence> evidence;
    if (additions.refinement) refineCuts(context, red.weight, red.start, kRefineReachSeconds * rate, behaviours, &evidence);
    for (CutEvidence& e : evidence) {
      SegmentationResult::CutDecision decision;
      decision.cut = red.start[e.cut];
      decision.aca = red.start[e.aca];
      for (std::size_t i = 0; i < e.toBefore.size(); ++i) decision.frames.push_back(red.start[e.first + i]);
      decision.toBefore = std::move(e.toBefore);
      decision.toAfter = std::move(e.toAfter);
      result.cutDecisions.push_back(std::move(decision));
    }
    result.segments = toOriginal(behaviours, red, frames);

    // The similarity matrix for display, on an evenly spaced grid of reduced frames.
    const int size = std::min(n, kSimilarityGrid);
    result.similaritySize = size;
    result.similarity.resize(std::size_t(size) * size);
    result.similarityFrames.resize(size);
    for (int i = 0; i < size; ++i) {
      const int ri = int((long long)i * n / size);
      result.similarityFrames[i] = red.start[ri];
      for (int j = 0; j < size; ++j) result.similarity[std::size_t(i) * size + j] = kernel(ri, int((long long)j * n / size));
    }
  } else {
    result.segments = result.acaSegments = result.initialSegments;
    if (n == 1) {
      result.similaritySize = 1;
      result.similarity = {1.0f};
      result.similarityFrames = {0};
      result.energy = {0.0};
    }
  }
  result.k = distinctClusters(result.segments);
  report("aca", 1);
  result.timings.aca = millisecondsSince(t);
  result.timings.total = millisecondsSince(started);
  return result;
}

}  // namespace motionseg

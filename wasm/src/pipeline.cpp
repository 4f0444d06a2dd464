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

// Why each value is what it is, and what else was measured: docs/pipeline.md.
//
// The automatic number of clusters is searched up to one cluster per this many seconds of
// capture (and never beyond CfsfdpOptions::maxClusters): on short joins of 1-2 s actions the
// small weights of the tail otherwise outnumber the behaviours.
constexpr double kSecondsPerCluster = 1.5;
// Initial clusters whose segments alternate over this many consecutive segments (a b a b), each
// at most kMaxHalfCycleSeconds long, are merged (mergeAlternatingClusters, cfsfdp.h): the two
// half-cycles of one slow periodic behaviour. 3 (a b a) would also merge a behaviour between
// two visits of another (walk, jump, walk).
constexpr int kMinAlternatingRuns = 4;
constexpr double kMaxHalfCycleSeconds = 3.0;
// Two clusters whose short segments take turns a b a are merged when their mean behaviour
// contexts are mirror images by this factor (mergeMirroredAlternations, cfsfdp.h): the left
// and right sides of one bilateral exercise.
constexpr double kMirrorRatio = 0.85;
// Takes longer than kLongTakeSeconds get their initial segmentation window by window of about
// kWindowSeconds, the windows' clusters then linked into one set when nearer than kLinkRatio
// times their spread (linkWindows, cfsfdp.h): in a long take every repetition of a behaviour
// brings a density peak of its own, and the weights show no gap at the true count.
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
constexpr double kContextSeconds = 1.0;
// The refinement (refine.h) moves each cut at most this far either way, and judges the frames
// on a context of this half-width: shorter than CFSFDP's, so a cut is not blurred by a second
// of the behaviour on the other side.
constexpr double kRefineReachSeconds = 1.0;
constexpr double kRefineContextSeconds = 0.5;
// The shortest behaviour ACA's result keeps (absorbShortBehaviours, refine.h), unless it is a
// whole piece of recording between splices.
constexpr double kMinBehaviourSeconds = 1.5;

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

// CFSFDP on reduced frames [first, last) of the context, then the initial segments: for the
// automatic k, alternating and mirrored clusters merged (ids local to the range). A forced k is the user's count of behaviours: kept as given.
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
    options.largestGap = false;
    options.singleClusterRatio = options.splitValley = 0;
  } else {
    // At least 2, so that a short capture can still show two behaviours.
    options.maxClusters =
        int(std::clamp(std::floor(seconds / kSecondsPerCluster), 2.0, double(options.maxClusters)));
  }
  CfsfdpResult dp = cfsfdp(points, options);
  std::vector<Segment> segments = labelsToSegments(dp.labels);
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

// The space the cut refinement weighs frames in: the behaviour context over a shorter window
// than CFSFDP's (kRefineContextSeconds), or the frame features when the context is left out;
// normalised as CFSFDP's.
Eigen::MatrixXd refinementContext(const RawFeatures& raw, const TimingReduction& red, double fps,
                                  const Additions& additions) {
  return normaliseRows(additions.context ? reduceColumns(red, contextFeatures(raw, fps, kRefineContextSeconds))
                                         : red.features);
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
  FeatureOptions featureOptions;
  if (params.additions.splices) featureOptions.splices = SpliceOptions{};
  const RawFeatures raw =
      extractRawFeatures(motion, keys, featureOptions, [&](double f) { report("features", 0.9 * f); });
  result.splices = raw.splices;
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
      reduceTiming(features, motion.fps, {params.downsample, params.mergeThreshold, params.maxRun}, raw.splices);
  // The reduced frames that begin at a splice (the reduction starts one at each).
  std::vector<int> reducedSplices;
  for (int f : raw.splices)
    reducedSplices.push_back(int(std::lower_bound(red.start.begin(), red.start.end(), f) - red.start.begin()));
  result.params.downsample = red.step;
  result.params.mergeThreshold = red.mergeThreshold;
  result.params.velocityWeight = velocityWeight;
  result.reducedStart = red.start;
  result.reducedWeight = red.weight;
  const int n = red.reducedCount();
  // Normalised once over the take: CFSFDP and the merges of its clusters measure behaviours in
  // this one space (the paper's CFSFDP: the frame features).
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
    options.boundaries = reducedSplices;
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
    const double minBehaviour = additions.minBehaviour ? kMinBehaviourSeconds * rate : 0.0;
    absorbShortBehaviours(context, red.weight, minBehaviour, behaviours, reducedSplices);
    std::vector<CutEvidence> evidence;
    if (additions.refinement) {
      refineCuts(refinementContext(raw, red, motion.fps, additions), red.weight, red.start,
                 kRefineReachSeconds * rate, behaviours, &evidence, reducedSplices);
      // A cut the refinement moved may leave a behaviour shorter than the shortest again: it
      // goes, and so does what decided that cut.
      absorbShortBehaviours(context, red.weight, minBehaviour, behaviours, reducedSplices);
      evidence.erase(std::remove_if(evidence.begin(), evidence.end(),
                                    [&](const CutEvidence& e) {
                                      return std::none_of(behaviours.begin() + 1, behaviours.end(),
                                                          [&](const Segment& s) { return s.start == e.cut; });
                                    }),
                     evidence.end());
    }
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
    // ACA's result as the user sees it: the same behaviours, each cut where ACA put it.
    std::vector<Segment> unrefined = behaviours;
    for (const CutEvidence& e : evidence)
      for (std::size_t i = 1; i < unrefined.size(); ++i)
        if (unrefined[i].start == e.cut) unrefined[i].start = unrefined[i - 1].end = e.aca;
    result.acaSegments = toOriginal(unrefined, red, frames);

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

// segmentMotion (pipeline.h): features -> timing reduction -> CFSFDP -> ACA -> original frames.
#include "motionseg/segmentation/pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <string_view>

#include "motionseg/error.h"
#include "motionseg/model/key_joints.h"
#include "motionseg/segmentation/aca.h"
#include "motionseg/segmentation/cfsfdp.h"
#include "motionseg/segmentation/change.h"
#include "motionseg/segmentation/dtak.h"
#include "motionseg/segmentation/features.h"
#include "motionseg/segmentation/linking.h"
#include "motionseg/segmentation/recurrence.h"
#include "motionseg/segmentation/reduction.h"
#include "motionseg/segmentation/refine.h"

namespace motionseg {
namespace {

// Why each value is what it is, and what else was measured: docs/pipeline.md.
//
// The automatic number of clusters is searched up to one cluster per this many seconds of
// capture (and never beyond CfsfdpOptions::maxClusters): on short joins of 1-2 s actions the
// small weights of the tail otherwise outnumber the behaviours.
constexpr double kSecondsPerCluster = 1.5;
// Two clusters whose segments, each at most kMaxHalfCycleSeconds long (a half-cycle of a slow
// exercise), take turns a b a are merged when their mean behaviour contexts are mirror images
// by this factor (mergeMirroredAlternations, cfsfdp.h): the left and right sides of one
// bilateral exercise. (The a b a b merge of any two such clusters went: docs/pipeline.md.)
constexpr double kMaxHalfCycleSeconds = 3.0;
constexpr double kMirrorRatio = 0.85;
// Takes longer than kLongTakeSeconds get their initial segmentation window by window of about
// kWindowSeconds, the windows' clusters then linked into one set as a behaviour library links
// takes (linking.h linkParts, the threshold learnt from the windows' own clusters): in a long
// take every repetition of a behaviour brings a density peak of its own, and the weights show
// no gap at the true count. A take is windowed when it holds two windows: under 80 s, two
// windows saw too little of each behaviour (docs/pipeline.md).
constexpr double kLongTakeSeconds = 80.0;
constexpr double kWindowSeconds = 40.0;
// Kernel bandwidth: the mean distance of a frame to its nearest kBandwidthFraction of all
// frames (as Zhou's ACA sets it), so it follows the data's own scale.
constexpr double kBandwidthFraction = 0.02;
// Rows sampled for that mean, and on a longer take every s-th frame as the "all frames", which
// bounds its cost at O(rows * columns) at any length.
constexpr int kBandwidthRows = 800;
constexpr int kBandwidthColumns = 8000;
constexpr int kSimilarityGrid = 256;
constexpr double kMaxSelfAlignmentSteps = 1e10;
// Past kExactAcaFrames reduced frames, the whole take's decision graph is drawn over every s-th
// of them, at most this many points: CFSFDP's cost is quadratic in them. A long take's
// segmentation comes from its windows, unless they are left out (the paper's method) or cannot
// make a forced k: then from this graph, its labels spread to the frames between its points.
constexpr int kDecisionPoints = 3000;
// Takes of up to kExactAcaFrames reduced frames (about 3.3 minutes at 30 per second; the whole
// kernel then takes at most 144 MB) get the paper's exact ACA, every segment a member of its
// cluster's centre, as every sequence of the bench does. Longer ones get centres that are the
// means of about kCentreFrames reduced frames of members spread through the take (centreSample,
// aca.h), so that an iteration's cost grows with the take's length, not its square. Measured
// against exact centres: docs/pipeline.md, stage 7.
constexpr int kExactAcaFrames = 6000;
constexpr int kCentreFrames = 2000;
// Half-width of the behaviour-context window CFSFDP clusters on (features.h), at the long time
// scale: longer than one cycle of the usual periodic behaviours (a gait cycle, a clap) so each
// becomes one cloud.
constexpr double kContextSeconds = 1.0;
// The refinement (refine.h) moves each cut at most this far either way, and judges the frames
// on a context of this half-width, at the long time scale: shorter than CFSFDP's, so a cut is
// not blurred by a second of the behaviour on the other side.
constexpr double kRefineReachSeconds = 1.0;
constexpr double kRefineContextSeconds = 0.5;
// The take's time scale (the timeScale addition): every window above is scaled by this on a
// take of short actions, one whose calmest quarter of frames (kCalmQuantile)
// still sees more than kShortActionChange of change between the second before and the second
// after (change.h, over kContextSeconds). A take of behaviours lasting seconds (CMU 86 and 13:
// 0.008-0.091) has long stretches whose two sides are one behaviour; a take of actions of
// 0.5-3 s (the HDM05 joins of the tuning half: 0.11-0.26) has none, and a +-1 s context there
// averages each action with its neighbours. Chosen on the two tuning groups: 0.5 until returns
// to rest joined the phases of one action, 0.45 since (0.3-0.6 swept, docs/pipeline.md).
constexpr double kShortScale = 0.45;
constexpr double kCalmQuantile = 0.25;
constexpr double kShortActionChange = 0.1;
// On a take of short actions, each refined cut then goes to the largest change within
// kCutChangeReachSeconds of it (placeCutsAtChange, refine.h), the change measured over
// +-kCutChangeSeconds on each frame's own context rows with the body-frame positions
// (features.h, no window; each row at unit variance): a few frames either side, shorter than
// the shortest action; the reach what the +-0.25 s context leaves uncertain. Over +-0.25 s on
// the frame features, as the round before measured it, the tuning half's cuts were found less
// often (docs/pipeline.md).
constexpr double kCutChangeSeconds = 0.1;
constexpr double kCutChangeReachSeconds = 0.15;
// On a take of short actions the behaviours are then decoded frame by frame against their own
// clusters (decodeByClusters, refine.h): each reduced frame judged on its window of
// +-kDecodeHalfWindowSeconds (a few frames, shorter than the shortest action), a switch costing
// what the frames' own misfit costs over kSwitchSeconds, less where the change is larger.
constexpr double kDecodeHalfWindowSeconds = 0.125;
constexpr double kSwitchSeconds = 0.25;
// Two clusters in a fixed order are merged as phases of one behaviour when the order holds over at
// least this many occurrences (mergeFixedSuccessions, refine.h).
constexpr int kMinSuccessionRepeats = 2;
// On a take of short actions a cut is between two actions only where, within the placement's
// reach of it (kCutChangeReachSeconds: where the cut is uncertain), the pose is one the take
// returns to at least kMinRestRecurrence as often as to its rest pose, a pose counting as the
// same within the kRestNearQuantile-quantile of the take's pose distances (poseRecurrence,
// recurrence.h); else its two sides are phases of one action and become one. Chosen on the two
// tuning groups, 0.1 and 0.2 of the swept 0.05-0.2 and 0.1-0.4 (docs/pipeline.md).
constexpr double kRestNearQuantile = 0.1;
constexpr double kMinRestRecurrence = 0.2;
// The shortest behaviour ACA's result keeps at the long time scale (absorbShortBehaviours,
// refine.h), unless it is a whole piece of recording between splices. At the short one every
// behaviour ACA finds stays: 0, 0.25 and 0.5 s gave the tuning half the same result.
constexpr double kMinBehaviourSeconds = 1.5;

using Clock = std::chrono::steady_clock;
double millisecondsSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

double kernelBandwidth(const Eigen::MatrixXd& features) {
  const int n = int(features.cols());
  if (n < 2) return 1;
  // Rows, and on a long take columns, taken evenly through the take.
  const int rowStride = std::max(1, (n + kBandwidthRows - 1) / kBandwidthRows);
  const int columnStride = std::max(1, (n + kBandwidthColumns - 1) / kBandwidthColumns);
  std::vector<int> columns;
  for (int j = 0; j < n; j += columnStride) columns.push_back(j);
  const int m = std::max(1, int(std::ceil(kBandwidthFraction * (int(columns.size()) - 1))));
  const FrameDistances distances(features, columns);
  std::vector<double> row(columns.size());
  double sum = 0;
  int rows = 0;
  for (int i = 0; i < n; i += rowStride) {
    distances.euclideanFrom(features.col(i).data(), row.data());
    if (i % columnStride == 0) row[i / columnStride] = std::numeric_limits<double>::infinity();  // itself
    // The m nearest, summed smallest first: nth_element leaves them in an order that differs
    // between standard libraries (libstdc++ natively, libc++ in WebAssembly).
    std::nth_element(row.begin(), row.begin() + (m - 1), row.end());
    std::sort(row.begin(), row.begin() + m);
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
std::vector<Segment> inOriginalFrames(const std::vector<Segment>& reduced, const TimingReduction& red, int frames) {
  std::vector<Segment> out;
  for (const Segment& s : reduced) {
    const int a = reducedToOriginal(red, s.start, frames), b = reducedToOriginal(red, s.end, frames);
    if (b > a) out.push_back({a, b, s.cluster});
  }
  return mergeSameClusterRuns(out);
}

// The same, cluster ids renumbered in order of first appearance.
std::vector<Segment> toOriginal(const std::vector<Segment>& reduced, const TimingReduction& red, int frames) {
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
// automatic k, mirrored clusters taking turns merged (ids local to the range). A forced k is the user's count of
// behaviours: kept as given.
std::vector<Segment> initialSegmentation(const Eigen::MatrixXd& context, const std::vector<double>& weights,
                                         const std::vector<int>& pieceStarts, int first, int last, double seconds,
                                         double rate, const SegmentationParams& params,
                                         CfsfdpResult* decision = nullptr) {
  const Eigen::MatrixXd points = context.middleCols(first, last - first);
  const std::vector<double> pointWeights(weights.begin() + first, weights.begin() + last);
  std::vector<int> localPieceStarts;
  for (int s : pieceStarts)
    if (s > first && s < last) localPieceStarts.push_back(s - first);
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
    options.maxClusters = int(std::clamp(std::floor(seconds / kSecondsPerCluster), 2.0, double(options.maxClusters)));
  }
  CfsfdpResult dp = cfsfdp(points, options);
  std::vector<Segment> segments = labelsToSegments(dp.labels);
  if (params.clusters == 0 && additions.mergeTurns) {
    // Mirrored rows are context rows: on the frame features there is no mirror test.
    if (additions.context)
      segments = mergeMirroredAlternations(segments, points, contextMirrorRows(points.rows() == kPositionContextRows),
                                           pointWeights, kMaxHalfCycleSeconds * rate, kMirrorRatio, localPieceStarts);
  }
  if (decision) *decision = std::move(dp);
  return segments;
}

// The space the cut refinement weighs frames in: the behaviour context over a shorter window
// than CFSFDP's (kRefineContextSeconds), or the frame features when the context is left out;
// normalised as CFSFDP's.
Eigen::MatrixXd refinementContext(const RawFeatures& raw, const TimingReduction& red, double fps,
                                  const Additions& additions, double timeScale) {
  return normaliseRows(additions.context ? reducedContextFeatures(raw, red, fps, kRefineContextSeconds * timeScale)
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
  if (!(p.bandwidthScale > 0) || !std::isfinite(p.bandwidthScale)) fail("bandwidthScale must be greater than 0");
  if (p.maxIterations < 0) fail("maxIterations must be 0 or more");
  if (!std::isfinite(p.velocityWeight)) fail("velocityWeight must be a number");
}

using Report = std::function<void(const char* stage, double fraction)>;

// Where each stage starts in the whole run's progress, and its share: its measured cost.
struct StageShare {
  std::string_view stage;
  double start, share;
};
constexpr StageShare kStageShares[] = {{"features", 0.0, 0.1}, {"cfsfdp", 0.1, 0.2}, {"aca", 0.3, 0.7}};

double runFraction(std::string_view stage, double stageFraction) {
  for (const StageShare& s : kStageShares)
    if (s.stage == stage) return s.start + s.share * std::clamp(stageFraction, 0.0, 1.0);
  return 0;
}

// What the stages after the features share: the features of every original frame, their
// timing reduction, the splices among the reduced frames, and the space CFSFDP clusters.
struct Prepared {
  RawFeatures raw;
  TimingReduction red;
  std::vector<int> reducedSplices;  // the reduced frames that begin at a splice
  Eigen::MatrixXd context;          // normalised once over the take (cfsfdp.h normaliseRows)
  double timeScale = 1;             // 1, or kShortScale on a take of short actions
  bool positions = false;           // the context has the body-frame positions (short actions)
  std::vector<double> cutChange;    // per reduced frame, the change at the cut before it (short
                                    // actions only; change.h, over +-kCutChangeSeconds)
};

// The change statistic over +-seconds at the cut before each block of `blocks`, the timing
// reduction's even blocks before merging (splices bound the windows), on `points` (one column per block).
std::vector<double> blockChange(const TimingReduction& blocks, const Eigen::MatrixXd& points,
                                const std::vector<int>& splices, double fps, double seconds) {
  std::vector<int> pieceStarts;
  for (int f : splices)
    pieceStarts.push_back(int(std::lower_bound(blocks.start.begin(), blocks.start.end(), f) - blocks.start.begin()));
  const int window = int(std::lround(seconds * fps / blocks.step));
  return changeProfile(points, window, medianFrameDistance(points), pieceStarts);
}

// The take's time scale (1 or kShortScale) and, on a take of short actions, the change at each
// reduced frame's cut (Prepared::cutChange).
void chooseTimeScale(const Eigen::MatrixXd& features, double fps, const SegmentationParams& params, Prepared& p,
                     SegmentationResult& result) {
  if (!params.additions.timeScale) return;
  const TimingReduction blocks = reduceTiming(features, fps, {params.downsample, 0.0, 1}, p.raw.splices);
  result.calmChange =
      profileQuantile(blockChange(blocks, blocks.features, p.raw.splices, fps, kContextSeconds), kCalmQuantile);
  if (!(result.calmChange > kShortActionChange)) return;
  p.timeScale = kShortScale;
  p.positions = params.additions.context;
  const Eigen::MatrixXd poses = unitVarianceRows(reducedContextFeatures(p.raw, blocks, fps, 0, true));
  const std::vector<double> change = blockChange(blocks, poses, p.raw.splices, fps, kCutChangeSeconds);
  // Every reduced frame begins where a block does.
  for (int start : p.red.start)
    p.cutChange.push_back(
        change[std::size_t(std::lower_bound(blocks.start.begin(), blocks.start.end(), start) - blocks.start.begin())]);
  result.cutChange.assign(p.cutChange.begin(), p.cutChange.end());
}

// Stages 1-3: key joints, features of every original frame, splices, timing reduction, and the
// space CFSFDP clusters (the behaviour context, or the paper's frame features).
Prepared prepare(const Motion& motion, const SegmentationParams& params, SegmentationResult& result,
                 const Report& report) {
  Prepared p;
  FeatureOptions featureOptions;
  if (params.additions.splices) featureOptions.splices = SpliceOptions{};
  p.raw = extractRawFeatures(motion, resolveKeyJoints(motion), featureOptions,
                             [&](double f) { report("features", 0.9 * f); });
  result.splices = p.raw.splices;
  const double velocityWeight = params.velocityWeight < 0 ? 1.0 : params.velocityWeight;
  const Eigen::MatrixXd features = combineFeatures(p.raw, velocityWeight);
  // Values within the loaders' limits cannot overflow here; this keeps gaussianKernel's
  // invalid_argument (an internal error) from ever being what bad input gets.
  if (!features.allFinite())
    throw InputError(motion.messageName(), 0, "the motion's values are too large to segment (the features overflow)");
  result.motionAmount.resize(std::size_t(result.frames));
  for (int f = 0; f < result.frames; ++f)
    result.motionAmount[std::size_t(f)] = float(features.col(f).tail(kRootVelocityRows + kJointVelocityRows).norm());
  p.red = reduceTiming(features, motion.fps, {params.downsample, params.mergeThreshold, params.maxRun}, p.raw.splices);
  for (int f : p.raw.splices)
    p.reducedSplices.push_back(int(std::lower_bound(p.red.start.begin(), p.red.start.end(), f) - p.red.start.begin()));
  result.params.downsample = p.red.step;
  result.params.mergeThreshold = p.red.mergeThreshold;
  result.params.velocityWeight = velocityWeight;
  chooseTimeScale(features, motion.fps, params, p, result);
  result.timeScale = kContextSeconds * p.timeScale;
  result.reducedStart = p.red.start;
  result.reducedWeight = p.red.weight;
  const bool context = params.additions.context;
  p.context = normaliseRows(
      context ? reducedContextFeatures(p.raw, p.red, motion.fps, kContextSeconds * p.timeScale, p.positions)
              : p.red.features);
  result.spaceRows = context ? contextRowNames(p.positions) : featureRowNames();
  result.space.resize(std::size_t(p.context.rows()) * std::size_t(p.context.cols()));
  for (Eigen::Index row = 0; row < p.context.rows(); ++row)
    for (Eigen::Index r = 0; r < p.context.cols(); ++r)
      result.space[std::size_t(row) * std::size_t(p.context.cols()) + std::size_t(r)] = float(p.context(row, r));
  return p;
}

// A window's initial segmentation: its first point and its segments (local cluster ids).
struct WindowSegmentation {
  int offset = 0;
  std::vector<Segment> segments;
};

// The windows' clusters linked into one set (linking.h linkParts), on the context with the
// body-frame positions, as a behaviour library links takes (library.h), each row at unit
// variance over the take (the units linking.h compares in); segments over every point. Without
// the positions, sitting, a kick, standing bent forward and a jog of the seven CMU trials chained
// into one behaviour window by window (docs/pipeline.md).
std::vector<Segment> linkWindowClusters(const std::vector<WindowSegmentation>& parts, const Prepared& p,
                                        int targetClusters, double fps) {
  const Eigen::MatrixXd scaled = unitVarianceRows(
      p.positions ? p.context : reducedContextFeatures(p.raw, p.red, fps, kContextSeconds * p.timeScale, true));
  std::vector<Moments> moments;
  std::vector<int> cluster, part;
  std::vector<Segment> linked;
  int base = 0;
  for (int w = 0; w < int(parts.size()); ++w) {
    int local = 0;
    for (const Segment& s : parts[std::size_t(w)].segments) {
      const Segment moved{s.start + parts[std::size_t(w)].offset, s.end + parts[std::size_t(w)].offset, 0};
      moments.push_back(momentsOfColumns(scaled, p.red.weight, moved.start, moved.end));
      cluster.push_back(base + s.cluster);
      part.push_back(w);
      linked.push_back(moved);
      local = std::max(local, s.cluster + 1);
    }
    base += local;
  }
  const std::vector<int> ids = linkParts(moments, cluster, part, targetClusters);
  for (std::size_t i = 0; i < linked.size(); ++i) linked[i].cluster = ids[i];
  return mergeSameClusterRuns(linked);
}

// A long take's initial segmentation, window by window, the windows' clusters then linked;
// empty when the windows cannot make a forced k.
std::vector<Segment> windowedInitial(const Prepared& p, int windows, double rate, int frames,
                                     const SegmentationParams& params, std::vector<int>& windowStarts) {
  // Each window finds its own count; a forced k is how many behaviours their clusters are
  // linked into (nearest first, the clusters of one window only when no other link is left).
  SegmentationParams automatic = params;
  automatic.clusters = 0;
  const int n = p.red.reducedCount();
  std::vector<WindowSegmentation> parts;
  for (int w = 0; w < windows; ++w) {
    const int first = int((long long)w * n / windows), last = int((long long)(w + 1) * n / windows);
    const double seconds = ((last < n ? p.red.start[last] : frames) - p.red.start[first]) / rate;
    parts.push_back(
        {first, initialSegmentation(p.context, p.red.weight, p.reducedSplices, first, last, seconds, rate, automatic)});
  }
  std::vector<Segment> linked = linkWindowClusters(parts, p, params.clusters, rate);
  // Windows with fewer clusters in all than a forced k cannot make it: the whole take's answer stays.
  if (params.clusters > 0 && distinctClusters(linked) != params.clusters) return {};
  windowStarts.clear();
  for (const WindowSegmentation& part : parts) windowStarts.push_back(p.red.start[part.offset]);
  return linked;
}

// segments cut again at each reduced frame whose cut's change (Prepared::cutChange) is a local
// maximum: where one motion gives way to another, however short (no spacing, no threshold).
std::vector<Segment> cutAtChangePeaks(const std::vector<Segment>& segments, const std::vector<double>& change,
                                      const std::vector<int>& reducedStart) {
  std::vector<Segment> out;
  std::size_t r = 1;
  for (const Segment& s : segments) {
    int start = s.start;
    for (; r + 1 < change.size() && reducedStart[r] < s.end; ++r)
      if (reducedStart[r] > start && change[r] > change[r - 1] && change[r] >= change[r + 1]) {
        out.push_back({start, reducedStart[r], s.cluster});
        start = reducedStart[r];
      }
    out.push_back({start, s.end, s.cluster});
  }
  return out;
}

// Stage 4: the initial segmentation in reduced frames, and the whole take's decision graph.
std::vector<Segment> initialStage(const Prepared& p, const SegmentationParams& params, double rate,
                                  SegmentationResult& result, const Report& report) {
  const int n = p.red.reducedCount();
  if (n == 1) {
    result.rho = result.delta = result.weight = result.sortedWeights = {1.0};
    result.decisionStart = {0};
    result.inflectionRatio = {0.0};
    result.centers = {0};
    result.inflection = 1;
    return {{0, 1, 0}};
  }
  if (n < 2) return {};
  const double seconds = result.frames / rate;
  // The decision graph of the whole take, which the teaching plots show in any case; on a long
  // take over every stride-th reduced frame (each standing for the frames up to the next), as
  // its cost is quadratic in the points.
  const int stride = n > kExactAcaFrames ? (n + kDecisionPoints - 1) / kDecisionPoints : 1;
  const int m = (n + stride - 1) / stride;
  Eigen::MatrixXd sampledContext;
  std::vector<double> sampledWeight;
  if (stride > 1) {
    sampledContext.resize(p.context.rows(), m);
    sampledWeight.assign(m, 0.0);
    for (int i = 0; i < m; ++i) {
      sampledContext.col(i) = p.context.col(i * stride);
      for (int r = i * stride; r < std::min(n, (i + 1) * stride); ++r) sampledWeight[i] += p.red.weight[r];
    }
  }
  const Eigen::MatrixXd& pointContext = stride > 1 ? sampledContext : p.context;
  const std::vector<double>& pointWeight = stride > 1 ? sampledWeight : p.red.weight;
  for (int i = 0; i < m; ++i) result.decisionStart.push_back(p.red.start[i * stride]);
  CfsfdpResult dp;
  std::vector<int> pointPieceStarts;  // the first point at or after each splice
  for (int s : p.reducedSplices) pointPieceStarts.push_back((s + stride - 1) / stride);
  std::vector<Segment> initial =
      initialSegmentation(pointContext, pointWeight, pointPieceStarts, 0, m, seconds, rate, params, &dp);
  for (Segment& s : initial) s = {s.start * stride, std::min(n, s.end * stride), s.cluster};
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
  if (params.additions.windows && seconds > kLongTakeSeconds && windows >= 2) {
    std::vector<Segment> linked = windowedInitial(p, windows, rate, result.frames, params, result.initialWindows);
    if (!linked.empty()) initial = std::move(linked);
  }
  return initial;
}

// ACA's trace in the result's cluster ids: numbered by first appearance in the result (as
// toOriginal numbers it), then in the trace for clusters a later iteration emptied.
void traceInResultIds(const AcaResult& aca, const TimingReduction& red, int frames, SegmentationResult& result) {
  std::vector<Segment> numbered = aca.segments;
  for (const auto& entry : aca.trace) numbered.insert(numbered.end(), entry.begin(), entry.end());
  renumberByAppearance(numbered);
  auto entryStart = numbered.cbegin() + std::ptrdiff_t(aca.segments.size());
  for (const auto& entry : aca.trace) {
    const auto entryEnd = entryStart + std::ptrdiff_t(entry.size());
    result.acaTrace.push_back(inOriginalFrames({entryStart, entryEnd}, red, frames));
    entryStart = entryEnd;
  }
}

// Stage 6, after ACA: behaviours under the shortest absorbed, the cuts refined (then the
// shortest again: a moved cut may leave one shorter; for short actions each cut then placed at
// the largest change near it), phases in a fixed order merged (for short actions, then those
// away from rest), and what decided each cut.
std::vector<Segment> postSteps(const Prepared& p, const SegmentationParams& params, double fps,
                               std::vector<Segment> behaviours, std::vector<CutEvidence>& evidence,
                               SegmentationResult& result) {
  const Additions& additions = params.additions;
  const double rate = fps;
  const double minBehaviour = additions.minBehaviour && p.timeScale == 1 ? kMinBehaviourSeconds * rate : 0.0;
  // A forced k is the user's count of behaviours: no cluster is absorbed away.
  const bool keepEveryCluster = params.clusters > 0;
  absorbShortBehaviours(p.context, p.red.weight, minBehaviour, behaviours, p.reducedSplices, keepEveryCluster);
  const bool decode = additions.decode && p.timeScale != 1 && params.clusters == 0;
  const Eigen::MatrixXd cutSpace =
      additions.refinement || decode ? refinementContext(p.raw, p.red, fps, additions, p.timeScale) : Eigen::MatrixXd();
  if (additions.refinement) {
    refineCuts(cutSpace, p.red.weight, p.red.start, kRefineReachSeconds * p.timeScale * rate, behaviours, &evidence,
               p.reducedSplices);
    absorbShortBehaviours(p.context, p.red.weight, minBehaviour, behaviours, p.reducedSplices, keepEveryCluster);
  }
  // On a take of short actions, the behaviours decoded again frame by frame against their own
  // clusters (a forced k is kept as given: the decoding may empty a cluster), then each cut placed
  // at the largest change near it.
  if (decode) {
    const int halfWindow = std::max(1, int(std::lround(kDecodeHalfWindowSeconds * fps / p.red.step)));
    const double reducedRate = p.red.reducedCount() / (double(p.raw.centre.cols()) / fps);
    decodeByClusters(cutSpace, p.red.weight, halfWindow, kSwitchSeconds, reducedRate, behaviours, p.reducedSplices,
                     p.cutChange);
  }
  if (additions.refinement && !p.cutChange.empty())
    placeCutsAtChange(p.cutChange, p.red.start, kCutChangeReachSeconds * rate, behaviours, &evidence, p.reducedSplices);
  // A forced k is the user's count of behaviours: kept as given.
  if (additions.mergeTurns && params.clusters == 0)
    mergeFixedSuccessions(behaviours, p.reducedSplices, kMinSuccessionRepeats);
  // Then, on a take of short actions, the phases of one action joined where the body is away
  // from the poses it returns to (each reduced frame's pose: its first original frame's).
  if (additions.rest && p.timeScale != 1 && params.clusters == 0) {
    const int n = p.red.reducedCount();
    Eigen::MatrixXd poses(p.raw.bodyPosition.rows(), n);
    std::vector<double> seconds(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      poses.col(i) = p.raw.bodyPosition.col(p.red.start[std::size_t(i)]);
      seconds[std::size_t(i)] = p.red.start[std::size_t(i)] / fps;
    }
    const std::vector<double> recurrence = poseRecurrence(poses, seconds, kRestNearQuantile);
    std::vector<int> joined;
    joinPhasesAwayFromRest(recurrence, seconds, p.red.weight, kCutChangeReachSeconds, kMinRestRecurrence, behaviours,
                           p.reducedSplices, &joined);
    result.restRecurrence.assign(recurrence.begin(), recurrence.end());
    for (int r : joined) result.restJoined.push_back(p.red.start[std::size_t(r)]);
    result.minRestRecurrence = kMinRestRecurrence;
  }
  // What decided a cut that is gone goes with it.
  evidence.erase(std::remove_if(evidence.begin(), evidence.end(),
                                [&](const CutEvidence& e) {
                                  return std::none_of(behaviours.begin() + 1, behaviours.end(),
                                                      [&](const Segment& s) { return s.start == e.cut; });
                                }),
                 evidence.end());
  return behaviours;
}

// The final segments, ACA's cuts of them and the cut decisions, in original frames.
void reportBehaviours(const std::vector<Segment>& behaviours, std::vector<CutEvidence>& evidence,
                      const TimingReduction& red, SegmentationResult& result) {
  for (CutEvidence& e : evidence) {
    SegmentationResult::CutDecision decision;
    decision.cut = red.start[e.cut];
    decision.aca = red.start[e.aca];
    for (std::size_t i = 0; i < e.toBefore.size(); ++i) decision.frames.push_back(red.start[e.first + i]);
    decision.toBefore = std::move(e.toBefore);
    decision.toAfter = std::move(e.toAfter);
    result.cutDecisions.push_back(std::move(decision));
  }
  result.segments = toOriginal(behaviours, red, result.frames);
  // ACA's result as the user sees it: the same behaviours, each cut where ACA put it, kept
  // between its neighbours (a later step may have moved or joined those: a cut ACA had beyond
  // the next one would leave a segment running backwards).
  std::vector<Segment> unrefined = behaviours;
  for (std::size_t i = 1; i < unrefined.size(); ++i) {
    const auto e = std::find_if(evidence.begin(), evidence.end(),
                                [&](const CutEvidence& x) { return x.cut == behaviours[i].start; });
    if (e == evidence.end()) continue;
    const int cut = std::clamp(e->aca, unrefined[i - 1].start + 1, behaviours[i].end - 1);
    unrefined[i].start = unrefined[i - 1].end = cut;
  }
  result.acaSegments = toOriginal(unrefined, red, result.frames);
}

// The similarity matrix for display, on an evenly spaced grid of reduced frames.
void similarityGrid(const FrameKernel& kernel, const TimingReduction& red, SegmentationResult& result) {
  const int n = red.reducedCount(), size = std::min(n, kSimilarityGrid);
  result.similaritySize = size;
  result.similarity.resize(std::size_t(size) * size);
  result.similarityFrames.resize(size);
  for (int i = 0; i < size; ++i) {
    const int ri = int((long long)i * n / size);
    result.similarityFrames[i] = red.start[ri];
    for (int j = 0; j < size; ++j)
      result.similarity[std::size_t(i) * size + j] = kernel(ri, int((long long)j * n / size));
  }
}

// Stages 5-6: ACA from the initial segmentation, on the Gaussian frame kernel, then the
// post-steps.
void acaStage(const Prepared& p, const SegmentationParams& params, double fps, const std::vector<Segment>& initial,
              SegmentationResult& result, const Report& report) {
  const int n = p.red.reducedCount();
  if (n < 2) {
    result.segments = result.acaSegments = result.initialSegments;
    if (n == 1) {
      result.similaritySize = 1;
      result.similarity = {1.0f};
      result.similarityFrames = {0};
      result.energy = {0.0};
    }
    return;
  }
  // ACA compares frames with the frame features, not the context: DTAK aligns the
  // within-cycle detail, which is what places a cut on the right frame.
  const double sigma = kernelBandwidth(p.red.features) * params.bandwidthScale;
  // A take short enough for exact centres gets the whole kernel; a longer one, whose sweeps
  // read only the band and the sample's columns, computes them when asked (O(n d) memory for
  // the features instead of n^2 for the values).
  const bool exact = n <= kExactAcaFrames;
  const FrameKernel kernel =
      exact ? gaussianKernel(p.red.features, sigma) : onDemandGaussianKernel(p.red.features, sigma);
  report("aca", 0.05);
  AcaOptions options;
  options.nmax = params.nmax;
  options.maxIterations = params.maxIterations;
  options.boundaries = p.reducedSplices;
  options.centreFrames = exact ? 0 : kCentreFrames;
  options.keepEveryCluster = params.clusters > 0;
  const AcaResult aca =
      alignedClusterAnalysis(kernel, p.red.weight, initial, options, [&](double f) { report("aca", 0.05 + 0.95 * f); });
  result.energy = aca.energy;
  traceInResultIds(aca, p.red, result.frames, result);
  std::vector<CutEvidence> evidence;
  const std::vector<Segment> behaviours =
      postSteps(p, params, fps, mergeSameClusterRuns(aca.segments), evidence, result);
  reportBehaviours(behaviours, evidence, p.red, result);
  similarityGrid(kernel, p.red, result);
}

}  // namespace

SegmentationResult segmentMotion(const Motion& motion, const SegmentationParams& params, const ProgressFn& progress) {
  validate(params);
  // The loaders refuse other rates (error.h); a motion built in code gets the same answer.
  if (!frameRateWithinLimits(motion.fps))
    throw InputError(motion.messageName(), 0,
                     "the frame rate " + std::to_string(motion.fps) + " is outside " + frameRateLimits());
  const auto started = Clock::now();
  // The stages report their own fraction; the caller sees the whole run's.
  double done = 0;
  const Report report = [&](const char* stage, double fraction) {
    if (!progress) return;
    done = std::max(done, runFraction(stage, fraction));
    progress(stage, done);
  };
  SegmentationResult result;
  result.frames = std::max(0, motion.frameCount);
  result.fps = motion.fps;
  result.params = params;

  auto t = Clock::now();
  report("features", 0);
  const Prepared prepared = prepare(motion, params, result, report);
  // ACA's self-alignment table takes n * n_max^2 steps and 12 * n * n_max bytes: bounded before
  // anything long starts (a 60-minute take at the default n_max: 5 * 10^8 steps, 69 MB).
  const double lanes = std::min(params.nmax, prepared.red.reducedCount());
  if (double(prepared.red.reducedCount()) * lanes * lanes > kMaxSelfAlignmentSteps)
    throw InputError(motion.messageName(), 0,
                     "n_max " + std::to_string(params.nmax) + " is too long for " +
                         std::to_string(prepared.red.reducedCount()) +
                         " reduced frames (ACA would take more than 10^10 steps): lower n_max or raise the downsample");
  report("features", 1);
  result.timings.features = millisecondsSince(t);

  t = Clock::now();
  report("cfsfdp", 0);
  const std::vector<Segment> initial = initialStage(prepared, params, motion.fps, result, report);
  result.initialSegments = toOriginal(initial, prepared.red, result.frames);
  result.initialK = distinctClusters(result.initialSegments);
  result.finerSegments = cutAtChangePeaks(result.initialSegments, prepared.cutChange, prepared.red.start);
  report("cfsfdp", 1);
  result.timings.cfsfdp = millisecondsSince(t);

  t = Clock::now();
  report("aca", 0);
  acaStage(prepared, params, motion.fps, initial, result, report);
  result.k = distinctClusters(result.segments);
  report("aca", 1);
  result.timings.aca = millisecondsSince(t);
  result.timings.total = millisecondsSince(started);
  return result;
}

}  // namespace motionseg

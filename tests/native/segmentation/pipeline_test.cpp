// segmentMotion end to end: hand-made behaviours, degenerate motions, the teaching outputs,
// progress, determinism, and a regression on real CMU data (skipped without ../shared/data).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "motionseg/error.h"
#include "motionseg/evaluation/metrics.h"
#include "motionseg/io/asf_amc.h"
#include "motionseg/io/motion_io.h"
#include "motionseg/segmentation/features.h"
#include "motionseg/segmentation/pipeline.h"
#include "motionseg/synth/synth.h"
#include "pipeline_fixtures.h"
#include "test_data.h"

using namespace motionseg;
using namespace motionseg::test;

namespace {

// runsJoined: no two neighbours share a cluster.
void expectPartition(const std::vector<Segment>& segments, int frames, bool runsJoined = true) {
  ASSERT_FALSE(segments.empty());
  int expected = 0;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    EXPECT_EQ(segments[i].start, expected);
    EXPECT_GT(segments[i].end, segments[i].start);
    EXPECT_GE(segments[i].cluster, 0);
    if (i > 0 && runsJoined) EXPECT_NE(segments[i].cluster, segments[i - 1].cluster);
    expected = segments[i].end;
  }
  EXPECT_EQ(expected, frames);
}

void expectOneSegment(const SegmentationResult& r) {
  ASSERT_EQ(r.segments.size(), 1u);
  EXPECT_EQ(r.segments[0].start, 0);
  EXPECT_EQ(r.segments[0].end, r.frames);
  EXPECT_EQ(r.k, 1);
  ASSERT_EQ(r.initialSegments.size(), 1u);
  EXPECT_EQ(r.initialK, 1);
  ASSERT_EQ(r.acaSegments.size(), 1u);
  EXPECT_EQ(r.acaSegments[0].end, r.frames);
}

void expectFinite(const std::vector<double>& v) {
  for (double x : v) EXPECT_TRUE(std::isfinite(x));
}

std::vector<TruthSegment> truthOf(const std::vector<std::pair<std::string, int>>& parts) {
  std::vector<TruthSegment> truth;
  int f = 0;
  for (const auto& [label, length] : parts) {
    truth.push_back({f, f + length, label, -1, -1});
    f += length;
  }
  return truth;
}

// 4 behaviours, 3 kinds: walk, punch, squat, walk; 4-5 s each at 120 fps.
Motion threeBehaviours() { return sequence(120, {{walk, 600}, {punch, 540}, {squat, 600}, {walk, 480}}); }

}  // namespace

TEST(Pipeline, SegmentsHandMadeBehaviours) {
  const Motion m = threeBehaviours();
  const SegmentationResult r = segmentMotion(m, {});
  expectPartition(r.segments, m.frameCount);
  expectPartition(r.initialSegments, m.frameCount);
  const auto truth = truthOf({{"walk", 600}, {"punch", 540}, {"squat", 600}, {"walk", 480}});
  const Scores final = evaluate(r.segments, truth, m.frameCount, m.fps);
  const Scores initial = evaluate(r.initialSegments, truth, m.frameCount, m.fps);
  EXPECT_EQ(r.initialK, 3);
  EXPECT_EQ(r.k, 3);
  EXPECT_GE(initial.accuracy, 0.95);
  EXPECT_GE(final.accuracy, 0.95);
  EXPECT_EQ(final.correctCuts, 3);
  EXPECT_EQ(final.cuts, 3);
}

TEST(Pipeline, FillsEveryTeachingOutput) {
  const Motion m = threeBehaviours();
  std::vector<std::pair<std::string, double>> calls;
  const SegmentationResult r = segmentMotion(m, {}, [&](const std::string& stage, double f) {
    calls.push_back({stage, f});
  });
  EXPECT_EQ(r.frames, m.frameCount);
  EXPECT_EQ(r.fps, 120);
  // Automatic values are resolved in the parameters echoed back.
  EXPECT_EQ(r.params.downsample, 4);
  EXPECT_GE(r.params.mergeThreshold, 0);
  EXPECT_EQ(r.params.velocityWeight, 1);

  const std::size_t n = r.reducedStart.size();
  ASSERT_GT(n, 100u);
  ASSERT_EQ(r.reducedWeight.size(), n);
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    total += r.reducedWeight[i];
    const int next = i + 1 < n ? r.reducedStart[i + 1] : r.frames;
    EXPECT_DOUBLE_EQ(r.reducedWeight[i], next - r.reducedStart[i]);
  }
  EXPECT_DOUBLE_EQ(total, m.frameCount);
  for (const auto* v : {&r.rho, &r.delta, &r.weight, &r.sortedWeights, &r.inflectionRatio}) {
    EXPECT_EQ(v->size(), n);
    expectFinite(*v);
  }
  EXPECT_EQ(r.decisionStart, r.reducedStart);  // a short take: one point per reduced frame
  EXPECT_EQ(int(r.centers.size()), r.inflection);
  for (int c : r.centers) EXPECT_LT(c, int(n));
  ASSERT_FALSE(r.energy.empty());
  expectFinite(r.energy);
  // How much the body moves, per original frame: finite, never negative, and not all still.
  ASSERT_EQ(int(r.motionAmount.size()), r.frames);
  for (float a : r.motionAmount) EXPECT_TRUE(std::isfinite(a) && a >= 0);
  EXPECT_GT(*std::max_element(r.motionAmount.begin(), r.motionAmount.end()), 0.0f);
  // ACA's trace, in original frames and the result's cluster ids: it ends on ACA's result.
  ASSERT_EQ(r.acaTrace.size(), r.energy.size());
  for (const auto& entry : r.acaTrace) expectPartition(entry, r.frames);
  ASSERT_EQ(r.acaTrace.back().size(), r.acaSegments.size());
  for (std::size_t i = 0; i < r.acaSegments.size(); ++i) {
    EXPECT_EQ(r.acaTrace.back()[i].start, r.acaSegments[i].start);
    EXPECT_EQ(r.acaTrace.back()[i].cluster, r.acaSegments[i].cluster);
  }

  EXPECT_EQ(r.similaritySize, int(std::min<std::size_t>(n, 256)));
  ASSERT_EQ(r.similarity.size(), std::size_t(r.similaritySize) * r.similaritySize);
  ASSERT_EQ(int(r.similarityFrames.size()), r.similaritySize);
  for (int i = 0; i < r.similaritySize; ++i) {
    EXPECT_FLOAT_EQ(r.similarity[std::size_t(i) * r.similaritySize + i], 1.0f);
    if (i > 0) EXPECT_GT(r.similarityFrames[i], r.similarityFrames[i - 1]);
  }
  for (float s : r.similarity) EXPECT_TRUE(s >= 0 && s <= 1);
  // The clustered space: the context's rows, named, each spanning [0, 1] over the take (or all 0:
  // this hand-made motion leaves some joints still).
  ASSERT_EQ(r.spaceRows, contextRowNames());
  ASSERT_EQ(r.space.size(), std::size_t(kContextRows) * n);
  int spanning = 0;
  for (int row = 0; row < kContextRows; ++row) {
    const auto first = r.space.begin() + std::ptrdiff_t(row * n), last = first + std::ptrdiff_t(n);
    EXPECT_EQ(*std::min_element(first, last), 0.0f) << r.spaceRows[row];
    const float top = *std::max_element(first, last);
    EXPECT_TRUE(top == 0.0f || top == 1.0f) << r.spaceRows[row];
    spanning += top == 1.0f;
  }
  EXPECT_GE(spanning, 10);
  EXPECT_GE(r.timings.total, r.timings.aca);
  EXPECT_GE(r.timings.features, 0);

  // Progress: stages in order, one fraction of the whole run, never falling, from 0 to 1; each
  // stage ends at its share (features 10 %, CFSFDP 20 %, ACA 70 %).
  const std::vector<std::string> order = {"features", "cfsfdp", "aca"};
  const std::vector<double> endsAt = {0.1, 0.3, 1.0};
  std::size_t stage = 0;
  double last = 0;
  ASSERT_FALSE(calls.empty());
  EXPECT_EQ(calls.front().second, 0.0);
  for (const auto& [name, f] : calls) {
    if (name != order[stage]) {
      EXPECT_NEAR(last, endsAt[stage], 1e-12) << "stage " << order[stage];
      ++stage;
      ASSERT_LT(stage, order.size());
      EXPECT_EQ(name, order[stage]);
    }
    EXPECT_GE(f, last);
    EXPECT_LE(f, 1.0);
    last = f;
  }
  EXPECT_EQ(stage, 2u);
  EXPECT_EQ(last, 1.0);
}

// ACA's own cuts are reported beside the refined ones: the same segments and clusters, each cut
// moved by at most the refinement's reach (1 s, plus the reduced frame it snaps to).
TEST(Pipeline, ReportsWhereAcaPutEachCut) {
  for (std::uint64_t seed : {1, 5, 9}) {
    SynthOptions options;
    options.seed = seed;
    const SegmentationResult r = segmentMotion(synthesize(options).motion, {});
    expectPartition(r.acaSegments, r.frames);
    ASSERT_EQ(r.acaSegments.size(), r.segments.size()) << seed;
    const int reach = 120 + 4 * r.params.maxRun;
    int moved = 0;
    for (std::size_t i = 0; i < r.segments.size(); ++i) {
      EXPECT_EQ(r.acaSegments[i].cluster, r.segments[i].cluster) << seed << " " << i;
      const int shift = std::abs(r.acaSegments[i].start - r.segments[i].start);
      EXPECT_LE(shift, reach) << seed << " " << i;
      moved += shift > 0;
    }
    EXPECT_GT(moved, 0) << "seed " << seed << ": the refinement moved no cut at all";
    // Every behaviour lasts 1.5 s at least (no splices in the sample).
    EXPECT_TRUE(r.splices.empty()) << seed;
    for (const Segment& segment : r.segments) EXPECT_GE(segment.end - segment.start, 180) << seed;

    // What decided each cut: the frames before it are, weighted, nearer the cluster before, and
    // those after nearer the one after (else moving the cut to either end would cost less).
    ASSERT_EQ(r.cutDecisions.size(), r.segments.size() - 1) << seed;
    for (std::size_t c = 0; c < r.cutDecisions.size(); ++c) {
      const auto& d = r.cutDecisions[c];
      EXPECT_EQ(d.cut, r.segments[c + 1].start);
      EXPECT_EQ(d.aca, r.acaSegments[c + 1].start);
      ASSERT_EQ(d.toBefore.size(), d.frames.size());
      ASSERT_EQ(d.toAfter.size(), d.frames.size());
      ASSERT_FALSE(d.frames.empty());
      EXPECT_LE(d.frames.front(), d.cut);
      double before = 0, after = 0;
      for (std::size_t i = 0; i < d.frames.size(); ++i) {
        const auto r0 = std::upper_bound(r.reducedStart.begin(), r.reducedStart.end(), d.frames[i]) - 1;
        const double weight = r.reducedWeight[std::size_t(r0 - r.reducedStart.begin())];
        (d.frames[i] < d.cut ? before : after) += weight * (d.toBefore[i] - d.toAfter[i]);
      }
      EXPECT_LE(before, 1e-9) << seed << " cut " << c;
      EXPECT_GE(after, -1e-9) << seed << " cut " << c;
    }
  }
}

TEST(Pipeline, ThePaperAsPublishedRunsOnlyThePapersStages) {
  SynthOptions options;
  options.seed = 3;
  options.frames = 10800;  // 90 s: over 80 s, where motionseg would use windows
  const Motion m = synthesize(options).motion;
  SegmentationParams paper;
  paper.additions = Additions::none();
  const SegmentationResult r = segmentMotion(m, paper), again = segmentMotion(m, paper);
  EXPECT_EQ(r.params.additions, Additions::none());
  EXPECT_EQ(r.spaceRows, featureRowNames());  // CFSFDP on the frame features
  EXPECT_EQ(r.space.size(), std::size_t(kFeatureRows) * r.reducedStart.size());
  expectPartition(r.segments, r.frames);
  expectPartition(r.initialSegments, r.frames);
  // No refinement: the result is ACA's, and no cut has a refinement decision.
  ASSERT_EQ(r.segments.size(), r.acaSegments.size());
  for (std::size_t i = 0; i < r.segments.size(); ++i) {
    EXPECT_EQ(r.segments[i].start, r.acaSegments[i].start);
    EXPECT_EQ(r.segments[i].cluster, r.acaSegments[i].cluster);
  }
  EXPECT_TRUE(r.cutDecisions.empty());
  // The whole take in one CFSFDP, without the split test, and no splices looked for.
  EXPECT_EQ(r.initialWindows, std::vector<int>{0});
  EXPECT_TRUE(r.splitRanks.empty());
  EXPECT_TRUE(r.splices.empty());
  // Eq. 7 on the linear weights: at x = 2, (w2 - w3) / (w1 - w2).
  const auto& w = r.sortedWeights;
  ASSERT_GE(w.size(), 3u);
  ASSERT_GT(w[0] - w[1], 1e-6);
  EXPECT_NEAR(r.inflectionRatio[1], (w[1] - w[2]) / (w[0] - w[1]), 1e-12);
  EXPECT_GE(r.inflection, 2);
  // Deterministic as the default method is.
  ASSERT_EQ(again.segments.size(), r.segments.size());
  for (std::size_t i = 0; i < r.segments.size(); ++i) EXPECT_EQ(again.segments[i].start, r.segments[i].start);
  EXPECT_EQ(again.energy, r.energy);
  // The default method, on the same take, does refine and does use windows; each can be left out.
  const SegmentationResult ours = segmentMotion(m, {});
  EXPECT_FALSE(ours.cutDecisions.empty());
  EXPECT_GT(ours.initialWindows.size(), 1u);
  SegmentationParams noRefinement, noWindows;
  noRefinement.additions.refinement = false;
  noWindows.additions.windows = false;
  const SegmentationResult unrefined = segmentMotion(m, noRefinement), whole = segmentMotion(m, noWindows);
  EXPECT_TRUE(unrefined.cutDecisions.empty());
  // ACA's cuts of our result are cuts of the unrefined one (fewer where the refinement left a
  // behaviour too short, which was then absorbed).
  ASSERT_LE(ours.acaSegments.size(), unrefined.segments.size());
  for (const Segment& s : ours.acaSegments)
    EXPECT_TRUE(std::any_of(unrefined.segments.begin(), unrefined.segments.end(), [&](const Segment& u) {
      return u.start == s.start;
    })) << s.start;
  EXPECT_EQ(unrefined.initialWindows, ours.initialWindows);
  EXPECT_EQ(whole.initialWindows, std::vector<int>{0});
  EXPECT_FALSE(whole.cutDecisions.empty());

  // Degenerate input: an answer, never an error or NaN (the paper always finds k >= 2 where it
  // has three frames or more, so a motion that never moves need not be one segment here).
  for (const Motion& odd :
       {fixtureSkeleton(120, 900), fixtureSkeleton(120, 3), fixtureSkeleton(120, 1), sequence(120, {{walk, 40}})}) {
    const SegmentationResult o = segmentMotion(odd, paper);
    expectPartition(o.segments, o.frames);
    expectFinite(o.energy);
    expectFinite(o.rho);
    expectFinite(o.delta);
  }
}

TEST(Pipeline, Deterministic) {
  const Motion m = threeBehaviours();
  const SegmentationResult a = segmentMotion(m, {}), b = segmentMotion(m, {});
  ASSERT_EQ(a.segments.size(), b.segments.size());
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    EXPECT_EQ(a.segments[i].start, b.segments[i].start);
    EXPECT_EQ(a.segments[i].end, b.segments[i].end);
    EXPECT_EQ(a.segments[i].cluster, b.segments[i].cluster);
  }
  EXPECT_EQ(a.rho, b.rho);
  EXPECT_EQ(a.delta, b.delta);
  EXPECT_EQ(a.energy, b.energy);
  EXPECT_EQ(a.similarity, b.similarity);
  EXPECT_EQ(a.reducedStart, b.reducedStart);
}

TEST(Pipeline, MotionThatNeverMovesIsOneSegment) {
  // 7.5 s, and 100 s: a long take's windows each find the one pose, and are linked.
  for (int frames : {900, 12000}) {
    const SegmentationResult r = segmentMotion(fixtureSkeleton(120, frames), {});
    expectOneSegment(r);
    expectFinite(r.rho);
    expectFinite(r.delta);
    expectFinite(r.energy);
    for (float s : r.similarity) EXPECT_TRUE(std::isfinite(s));
    // Nothing moves, at any frame.
    ASSERT_EQ(int(r.motionAmount.size()), frames);
    EXPECT_EQ(*std::max_element(r.motionAmount.begin(), r.motionAmount.end()), 0.0f);
  }
}

TEST(Pipeline, SingleBehaviourIsOneSegment) {
  for (int frames : {1200, 9000}) {  // 10 s, and 75 s in two windows
    const Motion m = sequence(120, {{walk, frames}});
    const SegmentationResult r = segmentMotion(m, {});
    expectOneSegment(r);
  }
}

TEST(Pipeline, ShortAndTinyMotions) {
  // Fewer reduced frames than nmax (40 frames -> 10 reduced), then 1, 2 and 0 frames.
  for (int frames : {40, 5, 2, 1}) {
    const Motion m = sequence(120, {{walk, frames}});
    const SegmentationResult r = segmentMotion(m, {});
    expectPartition(r.segments, frames);
    expectPartition(r.initialSegments, frames);
    EXPECT_EQ(r.k, 1) << frames << " frames";
    expectFinite(r.rho);
    expectFinite(r.energy);
  }
  const SegmentationResult none = segmentMotion(fixtureSkeleton(120, 0), {});
  EXPECT_EQ(none.frames, 0);
  EXPECT_TRUE(none.segments.empty());
  EXPECT_EQ(none.k, 0);
}

TEST(Pipeline, ForcedClusterCountAndOtherFrameRates) {
  SegmentationParams p;
  p.clusters = 2;
  const SegmentationResult r = segmentMotion(threeBehaviours(), p);
  EXPECT_EQ(r.inflection, 2);
  EXPECT_LE(r.k, 2);
  // The same behaviours captured at 60 fps: step 2, the same answer in that rate's frames.
  const Motion m60 = sequence(60, {{walk, 300}, {punch, 270}, {squat, 300}, {walk, 240}});
  const SegmentationResult r60 = segmentMotion(m60, {});
  EXPECT_EQ(r60.params.downsample, 2);
  const auto truth = truthOf({{"walk", 300}, {"punch", 270}, {"squat", 300}, {"walk", 240}});
  EXPECT_GE(evaluate(r60.segments, truth, m60.frameCount, m60.fps).accuracy, 0.95);
}

// The automatic k is searched up to one cluster per 1.5 s of capture: on a 6 s capture of
// short actions no rank past 4 is a candidate, while an 18.5 s one is searched further.
TEST(Pipeline, ClusterSearchIsBoundedByTheCaptureLength) {
  const Motion shortCapture = sequence(120, {{walk, 150}, {punch, 150}, {squat, 150}, {stand, 150}, {walk, 150}});
  const SegmentationResult r = segmentMotion(shortCapture, {});
  ASSERT_GT(r.inflectionRatio.size(), 10u);
  EXPECT_LE(r.inflection, 4);
  EXPECT_LE(r.initialK, 4);
  for (std::size_t rank = 4; rank < r.inflectionRatio.size(); ++rank)
    EXPECT_EQ(r.inflectionRatio[rank], 0.0) << "rank " << rank;
  expectPartition(r.segments, shortCapture.frameCount);

  const SegmentationResult longer = segmentMotion(threeBehaviours(), {});
  double beyond = 0;
  for (std::size_t rank = 4; rank < 12 && rank < longer.inflectionRatio.size(); ++rank)
    beyond = std::max(beyond, longer.inflectionRatio[rank]);
  EXPECT_GT(beyond, 0.0);
  for (std::size_t rank = 12; rank < longer.inflectionRatio.size(); ++rank)
    EXPECT_EQ(longer.inflectionRatio[rank], 0.0) << "rank " << rank;
  // A forced count is not bounded by the length.
  SegmentationParams forced;
  forced.clusters = 6;
  EXPECT_EQ(segmentMotion(shortCapture, forced).inflection, 6);
}

TEST(Pipeline, RejectsParametersOutOfRange) {
  const Motion m = sequence(120, {{walk, 100}});
  auto bad = [&](auto change) {
    SegmentationParams p;
    change(p);
    EXPECT_THROW(segmentMotion(m, p), InputError);
  };
  bad([](SegmentationParams& p) { p.knn = 0; });
  bad([](SegmentationParams& p) { p.nmax = 0; });
  bad([](SegmentationParams& p) { p.clusters = -1; });
  bad([](SegmentationParams& p) { p.downsample = -2; });
  bad([](SegmentationParams& p) { p.maxRun = 0; });
  bad([](SegmentationParams& p) { p.bandwidthScale = 0; });
  bad([](SegmentationParams& p) { p.bandwidthScale = std::nan(""); });
  bad([](SegmentationParams& p) { p.maxIterations = -1; });
  bad([](SegmentationParams& p) { p.mergeThreshold = INFINITY; });
}

// Real CMU Subject 86 trials 01 (walk, jump, punch, leg kick) and 09 (walk, look around,
// clap, stand and clap), the paper's benchmark, with Zhou's ground truth, and Subject 13
// (Fox & Hughes' labels). Floors just under what this implementation reaches (final / initial,
// docs/benchmarks.md):
//   86_01 k 4/4, accuracy 0.964, precision = recall = 6/6 (initial 0.959)
//   86_09 k 5 vs 4, accuracy 0.933, precision 4/5, recall 4/4 (initial 0.846)
//   13_29 k 6/6, accuracy 0.962; 13_30 k 5/5, 0.974; 13_31 k 6/6, 0.932
namespace {
Scores evaluateOn(const std::string& motionPath, const std::string& labelsPath, int* k = nullptr,
                  Scores* initial = nullptr) {
  const std::string asfPath = dataPath("cmu86_zhou_aca/86.asf");
  const AsfHandle asf = parseAsf(readFile(asfPath), asfPath);
  const Motion m = parseAmc(asf, readFile(motionPath), motionPath);
  const auto truth = parseLabelsCsv(readFile(labelsPath), labelsPath);
  const SegmentationResult r = segmentMotion(m, {});
  expectPartition(r.segments, m.frameCount);
  expectPartition(r.initialSegments, m.frameCount);
  if (k) *k = r.k;
  if (initial) *initial = evaluate(r.initialSegments, truth, m.frameCount, m.fps);
  return evaluate(r.segments, truth, m.frameCount, m.fps);
}
}  // namespace

TEST(PipelineRealData, Cmu86Trial01) {
  MOTIONSEG_REQUIRE_DATA();
  int k = 0;
  Scores initial;
  const Scores final =
      evaluateOn(dataPath("cmu86_zhou_aca/86_01.amc"), dataPath("cmu86_zhou_aca/86_01_zhou.csv"), &k, &initial);
  EXPECT_EQ(initial.k, 4);
  EXPECT_EQ(k, 4);
  EXPECT_GE(initial.accuracy, 0.95);
  EXPECT_GE(final.accuracy, 0.95);
  // The bar (0.94), met since the cut refinement works on the behaviour context.
  EXPECT_GE(final.precision, 0.94);
  EXPECT_GE(final.recall, 0.94);
}

// Subject 86, the four trials here: their means are the development benchmark's bar (issue 15:
// accuracy 0.95, precision and recall 0.85); the floors sit a little under today's numbers
// (0.961, 0.950, 1.000) so that a change that loses quality fails.
TEST(PipelineRealData, Cmu86FourTrials) {
  MOTIONSEG_REQUIRE_DATA();
  double accuracy = 0, precision = 0, recall = 0;
  for (const char* trial : {"01", "09", "10", "11"}) {
    const Scores s = evaluateOn(dataPath(std::string("cmu86_zhou_aca/86_") + trial + ".amc"),
                                dataPath(std::string("cmu86_zhou_aca/86_") + trial + "_zhou.csv"));
    EXPECT_GE(s.accuracy, 0.92) << trial;
    accuracy += s.accuracy / 4;
    precision += s.precision / 4;
    recall += s.recall / 4;
  }
  EXPECT_GE(accuracy, 0.95);
  EXPECT_GE(precision, 0.9);
  EXPECT_GE(recall, 0.95);
}

TEST(PipelineRealData, Cmu13FoxHughes) {
  MOTIONSEG_REQUIRE_DATA();
  const std::pair<const char*, double> trials[] = {{"13_29", 0.93}, {"13_30", 0.95}, {"13_31", 0.9}};
  for (const auto& [trial, floor] : trials) {
    const Scores final = evaluateOn(dataPath(std::string("mocap6_fox_hughes/amc/") + trial + ".amc"),
                                    dataPath(std::string("mocap6_fox_hughes/") + trial + "_labels_120fps.csv"));
    EXPECT_GE(final.accuracy, floor) << trial;
  }
}

// The built-in sample is what users see first: every seed should segment well, whatever the
// order of its behaviours.
TEST(Pipeline, SynthSampleSegmentsForEverySeed) {
  double sum = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    SynthOptions options;
    options.seed = seed;
    const SynthSample sample = synthesize(options);
    const SegmentationResult r = segmentMotion(sample.motion, {});
    const Scores s = evaluate(r.segments, sample.truth, sample.motion.frameCount, sample.motion.fps);
    // Before the split test (cfsfdp.h) seeds 6 and 12 found 3 and 2 clusters and scored 0.28
    // and 0.31.
    EXPECT_GE(s.accuracy, 0.6) << "seed " << seed;
    EXPECT_GE(r.k, 5) << "seed " << seed;  // 8 behaviours
    sum += s.accuracy;
  }
  EXPECT_GE(sum / 12, 0.77);  // 0.785 today
}

// The take's time scale (pipeline.h Additions::timeScale): the sample's behaviours of seconds
// keep the +-1 s windows; the same eight behaviours squeezed into 10 s (about 1.2 s each) are
// short actions: half the windows, and behaviours under 1.5 s stay.
TEST(Pipeline, TheTimeScaleFollowsTheTakesBehaviours) {
  SynthOptions options;
  const SynthSample calm = synthesize(options);
  const SegmentationResult r = segmentMotion(calm.motion, {});
  EXPECT_EQ(r.timeScale, 1.0);
  EXPECT_GT(r.calmChange, 0.0);
  EXPECT_LT(r.calmChange, 0.1);
  EXPECT_EQ(r.spaceRows, contextRowNames());
  options.frames = 1200;
  const SynthSample busy = synthesize(options);
  const SegmentationResult s = segmentMotion(busy.motion, {});
  EXPECT_DOUBLE_EQ(s.timeScale, 0.45);
  EXPECT_GT(s.calmChange, 0.1);
  // Short actions are told apart by where the hands and feet are too, not only how far.
  EXPECT_EQ(s.spaceRows, contextRowNames(true));
  EXPECT_EQ(s.space.size(), std::size_t(kPositionContextRows) * s.reducedStart.size());
  EXPECT_TRUE(std::any_of(s.segments.begin(), s.segments.end(),
                          [&](const Segment& b) { return b.end - b.start < 1.5 * busy.motion.fps; }));
  // What placed and joined its cuts is reported, per reduced frame; a joined cut is none of the
  // result's.
  EXPECT_EQ(s.cutChange.size(), s.reducedStart.size());
  ASSERT_EQ(s.restRecurrence.size(), s.reducedStart.size());
  EXPECT_EQ(*std::max_element(s.restRecurrence.begin(), s.restRecurrence.end()), 1.0f);
  EXPECT_EQ(s.minRestRecurrence, 0.2);
  for (int cut : s.restJoined)
    EXPECT_TRUE(std::none_of(s.segments.begin(), s.segments.end(), [&](const Segment& b) { return b.start == cut; }));
  EXPECT_TRUE(r.cutChange.empty() && r.restRecurrence.empty() && r.restJoined.empty());
  // The finer segments are the initial ones cut again where the pose change peaks, at every peak
  // and nowhere else; at the long time scale they are the initial ones.
  expectPartition(s.finerSegments, s.frames, false);
  EXPECT_GT(s.finerSegments.size(), s.initialSegments.size());
  for (const Segment& b : s.initialSegments)
    EXPECT_TRUE(std::any_of(s.finerSegments.begin(), s.finerSegments.end(),
                            [&](const Segment& f) { return f.start == b.start && f.cluster == b.cluster; }));
  for (std::size_t i = 1; i + 1 < s.reducedStart.size(); ++i) {
    const bool peak = s.cutChange[i] > s.cutChange[i - 1] && s.cutChange[i] >= s.cutChange[i + 1];
    const bool initialCut = std::any_of(s.initialSegments.begin(), s.initialSegments.end(),
                                        [&](const Segment& b) { return b.start == s.reducedStart[i]; });
    const bool finerCut = std::any_of(s.finerSegments.begin(), s.finerSegments.end(),
                                      [&](const Segment& f) { return f.start == s.reducedStart[i]; });
    EXPECT_EQ(finerCut, peak || initialCut) << "reduced frame " << i;
  }
  ASSERT_EQ(r.finerSegments.size(), r.initialSegments.size());
  for (std::size_t i = 0; i < r.finerSegments.size(); ++i)
    EXPECT_EQ(r.finerSegments[i].start, r.initialSegments[i].start);
  // ACA's cuts of the same behaviours still tile the take, however far the later steps moved
  // or joined their neighbours.
  expectPartition(s.acaSegments, s.frames);
  SegmentationParams withoutRest;
  withoutRest.additions.rest = false;
  const SegmentationResult u = segmentMotion(busy.motion, withoutRest);
  EXPECT_TRUE(u.restRecurrence.empty() && u.restJoined.empty());
  EXPECT_GE(u.segments.size(), s.segments.size());
  SegmentationParams without;
  without.additions.timeScale = false;
  const SegmentationResult t = segmentMotion(busy.motion, without);
  EXPECT_EQ(t.timeScale, 1.0);
  EXPECT_EQ(t.calmChange, 0.0);
  EXPECT_TRUE(std::none_of(t.segments.begin(), t.segments.end(),
                           [&](const Segment& b) { return b.end - b.start < 1.5 * busy.motion.fps; }));
}

TEST(Pipeline, LongTakesAreSegmentedInLinkedWindows) {
  // 100 s takes with each of 8 behaviours repeated. Segmented whole, these found 16, 7 and 5
  // clusters and scored 0.686, 0.670 and 0.649; in linked windows 8, 8 and 10, and 0.76-0.82.
  for (uint64_t seed : {2, 3, 5}) {
    SynthOptions options;
    options.seed = seed;
    options.frames = 12000;
    const SynthSample sample = synthesize(options);
    const SegmentationResult r = segmentMotion(sample.motion, {});
    ASSERT_EQ(r.initialWindows.size(), 3u) << "seed " << seed;  // about 40 s each
    EXPECT_EQ(r.initialWindows[0], 0);
    // A third of the reduced frames each, so about a third of the take (merged runs of
    // near-identical frames make the reduced frames uneven in time).
    EXPECT_NEAR(r.initialWindows[1], 4000, 400);
    EXPECT_NEAR(r.initialWindows[2], 8000, 400);
    expectPartition(r.segments, r.frames);
    expectPartition(r.initialSegments, r.frames);
    // The teaching plots still get the whole take's decision graph.
    EXPECT_EQ(r.rho.size(), r.reducedStart.size());
    const Scores s = evaluate(r.segments, sample.truth, sample.motion.frameCount, sample.motion.fps);
    EXPECT_GE(s.accuracy, 0.72) << "seed " << seed;
    EXPECT_GE(r.k, 6) << "seed " << seed;
    EXPECT_LE(r.k, 10) << "seed " << seed;
  }
  // A forced k is what the windows' clusters are linked into; takes up to 80 s are segmented
  // whole.
  SynthOptions options;
  options.frames = 12000;
  const Motion take = synthesize(options).motion;
  SegmentationParams forced;
  forced.clusters = 8;
  const SegmentationResult linked = segmentMotion(take, forced);
  EXPECT_EQ(linked.initialWindows.size(), 3u);
  EXPECT_EQ(linked.initialK, 8);
  forced.clusters = 40;  // more than the windows found in all: the whole take's answer
  const SegmentationResult whole = segmentMotion(take, forced);
  EXPECT_EQ(whole.initialWindows, std::vector<int>{0});
  EXPECT_GT(whole.initialK, 8);
  options.frames = 9600;
  EXPECT_EQ(segmentMotion(synthesize(options).motion, {}).initialWindows, std::vector<int>{0});
}

TEST(Pipeline, LongTakesKeepTheirResolutionAndSampleWhatIsQuadratic) {
  // 5 minutes: about 8,000 reduced frames, past the 6,000 that ACA takes exactly (pipeline.cpp
  // kExactAcaFrames) and the 3,000 that the decision graph takes whole.
  SynthOptions options;
  options.seed = 4;
  options.frames = 36000;
  const SynthSample sample = synthesize(options);
  const SegmentationResult r = segmentMotion(sample.motion, {});
  EXPECT_EQ(r.params.downsample, 4);  // 30 per second, as a short take
  const int n = int(r.reducedStart.size());
  ASSERT_GT(n, 6000);
  // The decision graph: every stride-th reduced frame, each point the frames up to the next.
  const int stride = (n + 2999) / 3000;
  ASSERT_EQ(r.decisionStart.size(), std::size_t((n + stride - 1) / stride));
  for (std::size_t i = 0; i < r.decisionStart.size(); ++i) EXPECT_EQ(r.decisionStart[i], r.reducedStart[stride * i]);
  EXPECT_EQ(r.rho.size(), r.decisionStart.size());
  for (int c : r.centers) EXPECT_LT(c, int(r.decisionStart.size()));
  expectPartition(r.segments, r.frames);
  expectPartition(r.initialSegments, r.frames);
  for (std::size_t i = 1; i < r.energy.size(); ++i) EXPECT_LT(r.energy[i], r.energy[i - 1]);
  EXPECT_EQ(r.similaritySize, 256);
  for (float v : r.similarity) EXPECT_TRUE(v >= 0 && v <= 1);
  const Scores s = evaluate(r.segments, sample.truth, sample.motion.frameCount, sample.motion.fps);
  // 0.664 when written (15 clusters for 8 behaviours; the exact ACA: 0.712 with 13). Over seeds
  // 4-7 sampled centres average 0.777 and exact ones 0.785.
  EXPECT_GE(s.accuracy, 0.64);
}

TEST(Pipeline, RefusesAnNmaxTooLongForTheTakeBeforeStarting) {
  // 100 s at every frame kept: about 10,000 reduced frames; n_max 1,000 would need 10^10 steps.
  SynthOptions options;
  options.frames = 12000;
  const Motion take = synthesize(options).motion;
  SegmentationParams params;
  params.downsample = 1;
  params.nmax = 1000;
  try {
    segmentMotion(take, params);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("n_max 1000 is too long"), std::string::npos) << e.what();
  }
}

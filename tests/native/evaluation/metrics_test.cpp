// Accuracy (Hungarian), precision and recall on hand-made cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "evaluation/hungarian.h"
#include "motionseg/error.h"
#include "motionseg/evaluation/metrics.h"

using namespace motionseg;

namespace {

double totalGain(const std::vector<double>& gain, int cols, const std::vector<int>& assignment) {
  double total = 0;
  for (int r = 0; r < int(assignment.size()); ++r)
    if (assignment[r] >= 0) total += gain[std::size_t(r) * cols + assignment[r]];
  return total;
}

// Best total over all one-to-one assignments, by enumerating permutations of the larger side.
double bruteForceBest(const std::vector<double>& gain, int rows, int cols) {
  int n = std::max(rows, cols);
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  double best = -1;
  do {
    double total = 0;
    for (int r = 0; r < rows; ++r)
      if (perm[r] < cols) total += gain[std::size_t(r) * cols + perm[r]];
    best = std::max(best, total);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

std::vector<TruthSegment> truthOf(std::vector<std::pair<int, std::string>> ends) {
  std::vector<TruthSegment> truth;
  int start = 0;
  for (auto& [end, label] : ends) {
    truth.push_back({start, end, label, -1, -1});
    start = end;
  }
  return truth;
}

}  // namespace

TEST(Hungarian, SquareHandMade) {
  // Greedy would take 9 (0,0) then 1 (1,1) = 10; the optimum is 8 + 7 = 15.
  std::vector<double> gain = {9, 8, 7, 1};
  auto assignment = maximumAssignment(gain, 2, 2);
  EXPECT_EQ(assignment, (std::vector<int>{1, 0}));
  EXPECT_EQ(totalGain(gain, 2, assignment), 15);
}

TEST(Hungarian, MoreRowsThanColumnsLeavesRowsOut) {
  std::vector<double> gain = {1, 0,  //
                              5, 1,  //
                              0, 4};
  auto assignment = maximumAssignment(gain, 3, 2);
  EXPECT_EQ(assignment, (std::vector<int>{-1, 0, 1}));
}

TEST(Hungarian, MoreColumnsThanRows) {
  std::vector<double> gain = {3, 10, 2,  //
                              1, 9,  0};
  auto assignment = maximumAssignment(gain, 2, 3);
  EXPECT_EQ(totalGain(gain, 3, assignment), 12);  // 10 + 1 or 3 + 9
  EXPECT_NE(assignment[0], assignment[1]);
}

TEST(Hungarian, MatchesBruteForceOnPseudoRandomMatrices) {
  unsigned state = 12345;
  auto next = [&] { return (state = state * 1103515245u + 12345u) >> 16; };
  for (int trial = 0; trial < 200; ++trial) {
    int rows = 1 + int(next() % 6), cols = 1 + int(next() % 6);
    std::vector<double> gain(std::size_t(rows) * cols);
    for (double& g : gain) g = double(next() % 50);
    auto assignment = maximumAssignment(gain, rows, cols);
    ASSERT_EQ(int(assignment.size()), rows);
    std::vector<int> used;
    for (int a : assignment)
      if (a >= 0) used.push_back(a);
    std::sort(used.begin(), used.end());
    EXPECT_EQ(std::adjacent_find(used.begin(), used.end()), used.end()) << "column used twice";
    EXPECT_EQ(int(used.size()), std::min(rows, cols));
    EXPECT_DOUBLE_EQ(totalGain(gain, cols, assignment), bruteForceBest(gain, rows, cols))
        << rows << "x" << cols << " trial " << trial;
  }
}

TEST(Evaluate, PerfectSegmentationWithPermutedClusterIds) {
  auto truth = truthOf({{100, "walk"}, {250, "jump"}, {400, "walk"}});
  std::vector<Segment> result = {{0, 100, 7}, {100, 250, 2}, {250, 400, 7}};
  Scores s = evaluate(result, truth, 400, 120);
  EXPECT_DOUBLE_EQ(s.accuracy, 1.0);
  EXPECT_EQ(s.k, 2);
  EXPECT_EQ(s.kTrue, 2);
  EXPECT_EQ(s.labels, (std::vector<std::string>{"walk", "jump"}));
  EXPECT_EQ(s.clusterToLabel[7], 0);
  EXPECT_EQ(s.clusterToLabel[2], 1);
  EXPECT_EQ(s.clusterToLabel[0], -1);  // id not used
  EXPECT_EQ(s.cuts, 2);
  EXPECT_EQ(s.trueCuts, 2);
  EXPECT_EQ(s.correctCuts, 2);
  EXPECT_DOUBLE_EQ(s.precision, 1.0);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
}

TEST(Evaluate, MoreClustersThanLabelsCountsUnmatchedFramesWrong) {
  auto truth = truthOf({{100, "a"}, {200, "b"}});
  // Cluster 2 covers 30 frames of "b"; only two clusters can be matched one-to-one.
  std::vector<Segment> result = {{0, 100, 0}, {100, 170, 1}, {170, 200, 2}};
  Scores s = evaluate(result, truth, 200, 120);
  EXPECT_DOUBLE_EQ(s.accuracy, 170.0 / 200.0);
  EXPECT_EQ(s.k, 3);
  EXPECT_EQ(s.clusterToLabel, (std::vector<int>{0, 1, -1}));
}

TEST(Evaluate, ZeroOverlapPairingIsNotReportedAsAMatch) {
  auto truth = truthOf({{100, "a"}, {110, "b"}});
  // Cluster 0: 50 of "a" and all 10 of "b"; cluster 1: 50 of "a". Best pairing 0->b, 1->a.
  Scores s = evaluate({{0, 50, 0}, {50, 100, 1}, {100, 110, 0}}, truth, 110, 120);
  EXPECT_EQ(s.clusterToLabel, (std::vector<int>{1, 0}));
  EXPECT_DOUBLE_EQ(s.accuracy, 60.0 / 110.0);
  // Cluster 0: 60 of "a" and 10 of "b"; cluster 1: 40 of "a". Best pairing 0->a (60) and
  // 1->b, which shares no frame: reported as unmatched.
  Scores t = evaluate({{0, 60, 0}, {60, 100, 1}, {100, 110, 0}}, truth, 110, 120);
  EXPECT_EQ(t.clusterToLabel, (std::vector<int>{0, -1}));
  EXPECT_DOUBLE_EQ(t.accuracy, 60.0 / 110.0);
}

TEST(Evaluate, FewerClustersThanLabels) {
  auto truth = truthOf({{50, "a"}, {100, "b"}, {200, "c"}});
  std::vector<Segment> result = {{0, 200, 0}};
  Scores s = evaluate(result, truth, 200, 120);
  EXPECT_DOUBLE_EQ(s.accuracy, 0.5);  // the single cluster takes "c", the largest
  EXPECT_EQ(s.clusterToLabel, (std::vector<int>{2}));
  EXPECT_EQ(s.cuts, 0);
  EXPECT_DOUBLE_EQ(s.precision, 0.0);  // nothing reported although cuts exist
  EXPECT_DOUBLE_EQ(s.recall, 0.0);
}

TEST(Evaluate, CutToleranceIsHalfASecond) {
  auto truth = truthOf({{600, "a"}, {1200, "b"}, {1800, "c"}});
  // 600 +- 60 at 120 fps: 660 is inside; 1261 is one frame too late.
  std::vector<Segment> result = {{0, 660, 0}, {660, 1261, 1}, {1261, 1800, 2}};
  Scores s = evaluate(result, truth, 1800, 120);
  EXPECT_EQ(s.correctCuts, 1);
  EXPECT_DOUBLE_EQ(s.precision, 0.5);
  EXPECT_DOUBLE_EQ(s.recall, 0.5);
  // At 30 fps the tolerance is 15 frames.
  Scores slow = evaluate({{0, 610, 0}, {610, 1800, 1}}, truth, 1800, 30);
  EXPECT_EQ(slow.correctCuts, 1);
  Scores slowMiss = evaluate({{0, 616, 0}, {616, 1800, 1}}, truth, 1800, 30);
  EXPECT_EQ(slowMiss.correctCuts, 0);
}

TEST(Evaluate, TransitionRangeReplacesTheTolerance) {
  auto truth = truthOf({{550, "walk"}, {1150, "jump"}, {1980, "walk"}});
  truth[0].endCutLo = 500;
  truth[0].endCutHi = 600;
  truth[1].endCutLo = 1140;
  truth[1].endCutHi = 1151;
  // 505 inside [500,600] although 45 frames from 550; 1130 is outside [1140,1151].
  Scores s = evaluate({{0, 505, 0}, {505, 1130, 1}, {1130, 1980, 0}}, truth, 1980, 120);
  EXPECT_EQ(s.correctCuts, 1);
  EXPECT_EQ(s.trueCuts, 2);
  // Which cut found which, and each true cut's window.
  EXPECT_EQ(s.cutFrames, (std::vector<int>{505, 1130}));
  EXPECT_EQ(s.cutMatch, (std::vector<int>{0, -1}));
  ASSERT_EQ(s.trueCutWindows.size(), 2u);
  EXPECT_EQ(s.trueCutWindows[0].frame, 550);
  EXPECT_EQ(s.trueCutWindows[0].lo, 500);
  EXPECT_EQ(s.trueCutWindows[0].hi, 600);
  EXPECT_EQ(s.trueCutWindows[1].lo, 1140);
}

TEST(Evaluate, TolerantAccuracyLeavesTransitionsOutAndMapsClustersToTheirMajority) {
  auto truth = truthOf({{100, "walk"}, {200, "jump"}, {300, "walk"}});
  // Three clusters for two labels: one-to-one accuracy loses the third cluster's frames, the
  // tolerant accuracy counts each cluster for its majority label.
  Scores s = evaluate({{0, 100, 0}, {100, 200, 1}, {200, 300, 2}}, truth, 300, 120);
  EXPECT_DOUBLE_EQ(s.accuracy, 200.0 / 300);
  EXPECT_DOUBLE_EQ(s.tolerantAccuracy, 1.0);
  // Two clusters, the cut 10 frames late: cluster 1 holds 90 jump and 100 walk frames and counts
  // as walk.
  Scores late = evaluate({{0, 110, 0}, {110, 300, 1}}, truth, 300, 120);
  EXPECT_DOUBLE_EQ(late.tolerantAccuracy, 200.0 / 300);
  // A cut 10 frames late is 10 frames wrong, unless the truth's transition range covers them.
  truth[0].endCutLo = 95;
  truth[0].endCutHi = 112;
  Scores ranged = evaluate({{0, 110, 0}, {110, 200, 1}, {200, 300, 0}}, truth, 300, 120);
  EXPECT_DOUBLE_EQ(ranged.tolerantAccuracy, 1.0);  // frames [95, 112) are left out
  EXPECT_DOUBLE_EQ(evaluate({{0, 110, 0}, {110, 200, 1}, {200, 300, 0}},
                            truthOf({{100, "walk"}, {200, "jump"}, {300, "walk"}}), 300, 120)
                       .tolerantAccuracy,
                   290.0 / 300);
}

TEST(Evaluate, EachTrueCutMatchesAtMostOneReportedCut) {
  auto truth = truthOf({{600, "a"}, {1200, "b"}});
  // Three reported cuts near 600, one true cut: one correct.
  Scores s = evaluate({{0, 590, 0}, {590, 600, 1}, {600, 610, 0}, {610, 1200, 1}}, truth, 1200, 120);
  EXPECT_EQ(s.cuts, 3);
  EXPECT_EQ(s.correctCuts, 1);
  EXPECT_DOUBLE_EQ(s.precision, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
}

TEST(Evaluate, OptimalCutMatchingBeatsGreedy) {
  // Overlapping ranges: reported 560 fits both true cuts, 640 only the first. Greedy by
  // distance would give 560 to the first (distance 0) and leave 640 unmatched.
  auto truth = truthOf({{560, "a"}, {600, "b"}, {1000, "c"}});
  truth[0].endCutLo = 500;
  truth[0].endCutHi = 700;
  truth[1].endCutLo = 550;
  truth[1].endCutHi = 580;
  Scores s = evaluate({{0, 560, 0}, {560, 640, 1}, {640, 1000, 2}}, truth, 1000, 120);
  EXPECT_EQ(s.correctCuts, 2);
  EXPECT_EQ(s.cutMatch, (std::vector<int>{1, 0}));  // 560 found the second true cut, 640 the first
  // Without a range the window is the +-0.5 s tolerance.
  const Scores plain = evaluate({{0, 560, 0}, {560, 1000, 1}}, truthOf({{600, "a"}, {1000, "b"}}), 1000, 120);
  ASSERT_EQ(plain.trueCutWindows.size(), 1u);
  EXPECT_EQ(plain.trueCutWindows[0].lo, 540);
  EXPECT_EQ(plain.trueCutWindows[0].hi, 660);
}

TEST(Evaluate, SameClusterNeighboursAreNotACut) {
  auto truth = truthOf({{100, "a"}, {200, "b"}});
  Scores s = evaluate({{0, 40, 0}, {40, 100, 0}, {100, 200, 1}}, truth, 200, 120);
  EXPECT_EQ(s.cuts, 1);
  EXPECT_EQ(s.correctCuts, 1);
}

TEST(Evaluate, NoCutsAnywhere) {
  auto truth = truthOf({{100, "a"}});
  Scores s = evaluate({{0, 100, 0}}, truth, 100, 120);
  EXPECT_DOUBLE_EQ(s.accuracy, 1.0);
  EXPECT_DOUBLE_EQ(s.precision, 1.0);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  Scores extra = evaluate({{0, 50, 0}, {50, 100, 1}}, truth, 100, 120);
  EXPECT_DOUBLE_EQ(extra.precision, 0.0);
  EXPECT_DOUBLE_EQ(extra.recall, 1.0);
}

TEST(Evaluate, CutOffsetsToTheNearestReportedCutWhateverTheWindows) {
  auto truth = truthOf({{90, "a"}, {200, "b"}, {310, "c"}, {400, "d"}});
  // Reported cuts at 100 and 300 (fps 100): 90 is 10 before 100; 200 is 100 from both, and the
  // earlier one wins; 310 is 10 after 300. Median |offset| of 10, 100, 10: 10 frames = 0.1 s.
  std::vector<Segment> result = {{0, 100, 0}, {100, 300, 1}, {300, 400, 2}};
  Scores s = evaluate(result, truth, 400, 100);
  EXPECT_EQ(s.trueCutOffsets, (std::vector<int>{10, -100, -10}));
  EXPECT_DOUBLE_EQ(s.medianCutError, 0.1);
  // An even count takes the mean of the middle two: |0|, |+30| -> 15 frames at 60 fps.
  Scores even =
      evaluate({{0, 90, 0}, {90, 230, 1}, {230, 400, 2}}, truthOf({{90, "a"}, {200, "b"}, {400, "c"}}), 400, 60);
  EXPECT_EQ(even.trueCutOffsets, (std::vector<int>{0, 30}));
  EXPECT_DOUBLE_EQ(even.medianCutError, 0.25);
  // No reported cut: nothing to measure.
  Scores none = evaluate({{0, 400, 0}}, truth, 400, 100);
  EXPECT_TRUE(none.trueCutOffsets.empty());
  EXPECT_DOUBLE_EQ(none.medianCutError, -1);
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2);
  EXPECT_DOUBLE_EQ(median({4, 1, 2, 8}), 3);
  EXPECT_DOUBLE_EQ(median({}), -1);
}

TEST(Evaluate, CutOffsetsMatchBruteForceOnPseudoRandomPartitions) {
  unsigned state = 12345;
  auto next = [&](int below) {
    state = state * 1103515245u + 12345u;
    return int((state >> 8) % unsigned(below));
  };
  // Random cut frames in (0, frames), sorted and distinct, as the starts of a partition.
  auto partition = [&](int frames, int most) {
    std::vector<int> cuts;
    for (int n = next(most + 1); n > 0; --n) cuts.push_back(1 + next(frames - 1));
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    return cuts;
  };
  for (int trial = 0; trial < 300; ++trial) {
    const int frames = 20 + next(400);
    const std::vector<int> trueCuts = partition(frames, 6), reportedCuts = partition(frames, 6);
    std::vector<std::pair<int, std::string>> ends;
    for (int c : trueCuts) ends.push_back({c, "l" + std::to_string(ends.size())});
    ends.push_back({frames, "last"});
    std::vector<Segment> result;
    int start = 0;
    for (int c : reportedCuts) {
      result.push_back({start, c, int(result.size())});
      start = c;
    }
    result.push_back({start, frames, int(result.size())});
    const Scores s = evaluate(result, truthOf(ends), frames, 30);
    if (reportedCuts.empty()) {
      EXPECT_TRUE(s.trueCutOffsets.empty());
      continue;
    }
    ASSERT_EQ(s.trueCutOffsets.size(), trueCuts.size());
    std::vector<double> errors;
    for (std::size_t i = 0; i < trueCuts.size(); ++i) {
      int best = reportedCuts[0] - trueCuts[i];
      for (int r : reportedCuts)
        if (std::abs(r - trueCuts[i]) < std::abs(best)) best = r - trueCuts[i];  // the earlier wins ties
      EXPECT_EQ(s.trueCutOffsets[i], best) << "trial " << trial << " true cut " << trueCuts[i];
      errors.push_back(std::abs(best) / 30.0);
    }
    EXPECT_DOUBLE_EQ(s.medianCutError, median(errors));
  }
}

TEST(Evaluate, LengthMismatchIsAnInputError) {
  auto truth = truthOf({{100, "a"}});
  EXPECT_THROW(evaluate({{0, 80, 0}}, truth, 80, 120), InputError);  // labels past the end
  EXPECT_THROW(evaluate({{0, 50, 0}}, truth, 100, 120), std::invalid_argument);
  EXPECT_THROW(evaluate({{0, 100, 0}}, {{0, 60, "a"}, {50, 100, "b"}}, 100, 120), InputError);  // overlapping
}

TEST(SegmentsFromLabels, NumbersLabelsByFirstAppearance) {
  const std::vector<TruthSegment> rows = {{0, 10, "walk"}, {10, 25, "jump"}, {25, 30, "walk"}, {30, 31, "kick"}};
  std::vector<std::string> labels;
  const std::vector<Segment> segments = segmentsFromLabels(rows, &labels);
  ASSERT_EQ(segments.size(), 4u);
  EXPECT_EQ(labels, (std::vector<std::string>{"walk", "jump", "kick"}));
  const int clusters[] = {0, 1, 0, 2};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(segments[i].start, rows[i].start);
    EXPECT_EQ(segments[i].end, rows[i].end);
    EXPECT_EQ(segments[i].cluster, clusters[i]);
  }
  // Scored against itself it is perfect.
  const Scores self = evaluate(segments, rows, 31, 120);
  EXPECT_EQ(self.accuracy, 1.0);
  EXPECT_EQ(self.k, 3);
}

// #17: annotations with gaps. Unlabelled frames count for nothing; a gap between two labels is
// one true cut, found anywhere in it (± 0.5 s); a gap inside one label is none.
TEST(Evaluate, GapsAreLeftOutAndAGapBetweenTwoLabelsIsOneCut) {
  // 120 fps, tolerance 60 frames. Truth: a [0, 300), unlabelled [300, 500), b [500, 800),
  // unlabelled [800, 900), b [900, 1000).
  const std::vector<TruthSegment> truth = {{0, 300, "a"}, {500, 800, "b"}, {900, 1000, "b"}};
  // The result cuts at 420, inside the gap, and labels the gap's first part wrongly: no matter.
  const Scores inGap = evaluate({{0, 420, 0}, {420, 1000, 1}}, truth, 1000, 120);
  EXPECT_DOUBLE_EQ(inGap.accuracy, 1.0);
  EXPECT_EQ(inGap.trueCuts, 1);
  EXPECT_EQ(inGap.correctCuts, 1);
  EXPECT_DOUBLE_EQ(inGap.recall, 1.0);
  ASSERT_EQ(inGap.trueCutWindows.size(), 1u);
  EXPECT_EQ(inGap.trueCutWindows[0].lo, 240);
  EXPECT_EQ(inGap.trueCutWindows[0].hi, 560);
  EXPECT_EQ(inGap.trueCutWindows[0].frame, 400);
  // A cut within 0.5 s of the gap counts; one farther does not.
  EXPECT_EQ(evaluate({{0, 550, 0}, {550, 1000, 1}}, truth, 1000, 120).correctCuts, 1);
  EXPECT_EQ(evaluate({{0, 600, 0}, {600, 1000, 1}}, truth, 1000, 120).correctCuts, 0);
  // Accuracy over the 700 labelled frames: a cut at 600 gets [500, 600) of b wrong.
  EXPECT_DOUBLE_EQ(evaluate({{0, 600, 0}, {600, 1000, 1}}, truth, 1000, 120).accuracy, 600.0 / 700.0);
  // A cut in the gap between two stretches of b is not a true one.
  const Scores extra = evaluate({{0, 400, 0}, {400, 850, 1}, {850, 1000, 0}}, truth, 1000, 120);
  EXPECT_EQ(extra.trueCuts, 1);
  EXPECT_EQ(extra.cuts, 2);
  EXPECT_EQ(extra.correctCuts, 1);
  // Frames before the first row and after the last are unlabelled too.
  const Scores edges = evaluate({{0, 1200, 0}}, {{100, 300, "a"}}, 1200, 120);
  EXPECT_DOUBLE_EQ(edges.accuracy, 1.0);
  EXPECT_EQ(edges.trueCuts, 0);
  EXPECT_DOUBLE_EQ(edges.tolerantAccuracy, 1.0);
}

TEST(EvaluateNames, ComparesNamesDirectlyAndCreditsUnknownForLabelsNotKnown) {
  // Truth: walk 0-10, kick 10-20 (the library knows walk and punch, not kick).
  const std::vector<TruthSegment> truth = {{0, 10, "walk"}, {10, 20, "kick"}};
  const std::vector<TruthSegment> named = {{0, 8, "walk"}, {8, 12, "punch"}, {12, 20, ""}};
  const NameScores s = evaluateNames(named, truth, {"walk", "punch"});
  EXPECT_EQ(s.knownFrames, 10);
  EXPECT_EQ(s.unknownFrames, 10);
  EXPECT_DOUBLE_EQ(s.knownAccuracy, 0.8);
  EXPECT_DOUBLE_EQ(s.unknownAccuracy, 0.8);
  EXPECT_DOUBLE_EQ(s.accuracy, 0.8);
  // No matching: a name for the wrong label is wrong, whatever the frames say.
  EXPECT_DOUBLE_EQ(evaluateNames({{0, 20, "punch"}}, truth, {"walk", "punch"}).accuracy, 0.0);
}

TEST(EvaluateTogether, OneMappingForEveryTake) {
  // Take 1: cluster 0 walks, cluster 1 runs; take 2: cluster 1 walks. Matched take by take both
  // would be perfect; with one mapping, cluster 1 is run or walk, not both.
  const std::vector<std::vector<Segment>> results = {{{0, 10, 0}, {10, 20, 1}}, {{0, 10, 1}}};
  const std::vector<std::vector<TruthSegment>> truths = {{{0, 10, "walk"}, {10, 20, "run"}}, {{0, 10, "walk"}}};
  const Scores together = evaluateTogether(results, truths, {20, 10}, 120);
  EXPECT_DOUBLE_EQ(together.accuracy, 20.0 / 30.0);
  EXPECT_EQ(together.k, 2);
  EXPECT_EQ(together.kTrue, 2);
  EXPECT_THROW(evaluateTogether(results, truths, {20}, 120), std::invalid_argument);
  // The same from a confusion matrix: clusters x labels.
  EXPECT_DOUBLE_EQ(matchedAccuracy({10, 0, 10, 10}, 2, 2), 20.0 / 30.0);
  EXPECT_DOUBLE_EQ(matchedAccuracy({}, 0, 0), 0.0);
}

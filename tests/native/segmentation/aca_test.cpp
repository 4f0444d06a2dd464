// ACA: the incremental DP against brute force, monotone energy, determinism, degenerate
// inputs, and the cost on a sequence of realistic size.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include "aca_reference.h"
#include "motionseg/segmentation/aca.h"
#include "test_data.h"

using namespace motionseg;

namespace {

// Points drawn around `clusters` centres in runs, as a motion alternates behaviours.
Eigen::MatrixXd runFeatures(int n, int clusters, int meanRun, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.35);
  std::uniform_int_distribution<int> run(meanRun / 2, meanRun * 3 / 2);
  Eigen::MatrixXd centres = Eigen::MatrixXd::Zero(3, clusters);
  for (int c = 0; c < clusters; ++c) centres(c % 3, c) = 2.0 + c;
  Eigen::MatrixXd features(3, n);
  int frame = 0, c = 0;
  while (frame < n) {
    int length = run(rng);
    for (int i = 0; i < length && frame < n; ++i, ++frame) {
      double phase = 0.4 * i;  // a periodic movement inside each behaviour
      for (int r = 0; r < 3; ++r) features(r, frame) = centres(r, c) + noise(rng) + 0.5 * std::sin(phase + r);
    }
    c = (c + 1 + int(rng() % (clusters - 1 > 0 ? clusters - 1 : 1))) % clusters;
  }
  return features;
}

std::vector<Segment> chunks(int n, int length, int clusters) {
  std::vector<Segment> segments;
  for (int start = 0, i = 0; start < n; start += length, ++i)
    segments.push_back({start, std::min(n, start + length), i % clusters});
  return segments;
}

void expectPartition(const std::vector<Segment>& segments, int n, int nmin, int nmax) {
  int expected = 0;
  for (const auto& s : segments) {
    ASSERT_EQ(s.start, expected);
    ASSERT_GE(s.end - s.start, std::min(nmin, n));
    ASSERT_LE(s.end - s.start, nmax);
    expected = s.end;
  }
  ASSERT_EQ(expected, n);
}

}  // namespace

TEST(Aca, DynamicProgrammeEqualsBruteForce) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 90; ++trial) {
    const int n = 2 + int(rng() % 7);  // 2..8
    AcaOptions options;
    options.nmin = 1 + int(rng() % 2);
    options.nmax = std::max(2 * options.nmin, 2 + int(rng() % 3));
    Eigen::MatrixXd features(2, n);
    for (int i = 0; i < n; ++i) features.col(i) << double(rng() % 100) / 30.0, double(rng() % 100) / 30.0;
    FrameKernel kernel = gaussianKernel(features, 0.8);
    std::vector<double> weights(n);
    for (double& w : weights) w = 1 + int(rng() % 3);
    // Centres: a random partition into up to four segments, labelled 0/1 at random (both
    // used), so a cluster's mean spans several segments; every third trial one cluster only.
    std::vector<Segment> centres;
    for (int start = 0; start < n;) {
      int end = std::min(n, start + 1 + int(rng() % 3));
      centres.push_back({start, end, int(rng() % 2)});
      start = end;
    }
    if (centres.size() == 1) centres = {{0, 1, 0}, {1, n, 1}};
    centres.back().cluster = 1 - centres.front().cluster;
    if (trial % 3 == 0) centres = {{0, n, 0}};

    // Enumerate every segmentation with lengths in [nmin, nmax] and every labelling.
    double bruteBest = INFINITY;
    std::vector<int> ends;
    std::function<void(int)> enumerate = [&](int start) {
      if (start == n) {
        int m = int(ends.size());
        for (int labels = 0; labels < (1 << m); ++labels) {
          double total = 0;
          bool valid = true;
          int from = 0;
          for (int i = 0; i < m; ++i) {
            int cluster = (labels >> i) & 1;
            if (cluster == 1 && centres.size() == 1) valid = false;
            if (!valid) break;
            total += test::distanceToMean(kernel, weights, from, ends[i], centres, cluster);
            from = ends[i];
          }
          if (valid) bruteBest = std::min(bruteBest, total);
        }
        return;
      }
      for (int length = options.nmin; length <= options.nmax && start + length <= n; ++length) {
        ends.push_back(start + length);
        enumerate(start + length);
        ends.pop_back();
      }
    };
    enumerate(0);

    AcaStep step = acaDynamicProgramming(kernel, weights, centres, options);
    expectPartition(step.segments, n, options.nmin, options.nmax);
    EXPECT_NEAR(step.objective, bruteBest, 1e-9) << "trial " << trial << " n " << n;
    // The reported segmentation really has the reported objective.
    double check = 0;
    for (const auto& s : step.segments)
      check += test::distanceToMean(kernel, weights, s.start, s.end, centres, s.cluster);
    EXPECT_NEAR(check, step.objective, 1e-9);
  }
}

TEST(Aca, EnergyEqualsTheDefinition) {
  Eigen::MatrixXd features = runFeatures(40, 3, 8, 3);
  FrameKernel kernel = gaussianKernel(features, 1.0);
  std::vector<double> weights(40, 1.0);
  weights[5] = 3;
  auto segments = chunks(40, 7, 3);
  double direct = 0;
  for (const auto& s : segments) direct += test::distanceToMean(kernel, weights, s.start, s.end, segments, s.cluster);
  EXPECT_NEAR(acaEnergy(kernel, weights, segments), direct, 1e-9);
}

TEST(Aca, EnergyNeverRisesOnRandomData) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const int n = 150 + 20 * int(seed);
    Eigen::MatrixXd features = runFeatures(n, 4, 30, seed);
    FrameKernel kernel = gaussianKernel(features, 1.2);
    std::vector<double> weights(n);
    std::mt19937 rng(seed);
    for (double& w : weights) w = 1 + int(rng() % 5);
    AcaOptions options;
    options.nmax = 20;
    options.nmin = seed % 2 ? 1 : 3;
    AcaResult result = alignedClusterAnalysis(kernel, weights, chunks(n, 13, 4), options);
    ASSERT_GE(result.energy.size(), 2u);
    for (std::size_t i = 1; i < result.energy.size(); ++i)
      EXPECT_LE(result.energy[i], result.energy[i - 1] + 1e-9) << "seed " << seed << " iteration " << i;
    expectPartition(result.segments, n, options.nmin, options.nmax);
    // The result is the last kept iteration, so its energy closes the trace.
    EXPECT_NEAR(acaEnergy(kernel, weights, result.segments), result.energy.back(), 1e-9);
    EXPECT_LT(result.energy.back(), result.energy.front());
    // Each energy entry is that of the segmentation traced with it; the last one is the result.
    ASSERT_EQ(result.trace.size(), result.energy.size());
    for (std::size_t i = 0; i < result.trace.size(); ++i) {
      expectPartition(result.trace[i], n, options.nmin, options.nmax);
      EXPECT_NEAR(acaEnergy(kernel, weights, result.trace[i]), result.energy[i], 1e-9)
          << "seed " << seed << " entry " << i;
    }
    ASSERT_EQ(result.trace.back().size(), result.segments.size());
    for (std::size_t i = 0; i < result.segments.size(); ++i) {
      EXPECT_EQ(result.trace.back()[i].start, result.segments[i].start);
      EXPECT_EQ(result.trace.back()[i].cluster, result.segments[i].cluster);
    }
    EXPECT_GE(result.k, 1);
    EXPECT_LE(result.k, 4);
    for (const auto& s : result.segments) EXPECT_LT(s.cluster, result.k);
  }
}

TEST(Aca, EnergyNeverRisesOnRealData) {
  MOTIONSEG_REQUIRE_DATA();
  // AutoPlait's 4-channel reduction of CMU 86_01 (arm and leg channels, one row per frame).
  std::ifstream file(test::dataPath("autoplait_4d/86_01.amc.4d"));
  ASSERT_TRUE(file) << "autoplait_4d/86_01.amc.4d";
  std::vector<std::array<double, 4>> rows;
  std::string line;
  while (std::getline(file, line)) {
    std::istringstream in(line);
    std::array<double, 4> row{};
    if (in >> row[0] >> row[1] >> row[2] >> row[3]) rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 4579u);
  const int step = 6, n = int(rows.size()) / step;
  Eigen::MatrixXd features(4, n);
  for (int i = 0; i < n; ++i)
    for (int r = 0; r < 4; ++r) features(r, i) = rows[std::size_t(i) * step][r];
  // Bandwidth: the mean distance to the 20th nearest frame, as a data-driven scale.
  double scale = 0;
  for (int i = 0; i < n; i += 7) {
    std::vector<double> d;
    for (int j = 0; j < n; ++j) d.push_back((features.col(i) - features.col(j)).norm());
    std::nth_element(d.begin(), d.begin() + 20, d.end());
    scale += d[20];
  }
  scale /= (n + 6) / 7;
  FrameKernel kernel = gaussianKernel(features, scale);
  std::vector<double> weights(n, double(step));
  AcaOptions options;
  options.nmax = 40;
  options.nmin = 2;
  AcaResult result = alignedClusterAnalysis(kernel, weights, chunks(n, 25, 5), options);
  for (std::size_t i = 1; i < result.energy.size(); ++i)
    EXPECT_LE(result.energy[i], result.energy[i - 1] + 1e-9) << "iteration " << i;
  EXPECT_LT(result.energy.back(), result.energy.front());
  expectPartition(result.segments, n, options.nmin, options.nmax);
}

TEST(Aca, DeterministicAndIndependentOfProgress) {
  Eigen::MatrixXd features = runFeatures(200, 3, 25, 11);
  FrameKernel kernel = gaussianKernel(features, 1.0);
  AcaOptions options;
  options.nmax = 25;
  std::vector<double> seen;
  AcaResult a = alignedClusterAnalysis(kernel, {}, chunks(200, 17, 3), options, [&](double f) { seen.push_back(f); });
  AcaResult b = alignedClusterAnalysis(kernel, {}, chunks(200, 17, 3), options);
  ASSERT_EQ(a.segments.size(), b.segments.size());
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    EXPECT_EQ(a.segments[i].start, b.segments[i].start);
    EXPECT_EQ(a.segments[i].end, b.segments[i].end);
    EXPECT_EQ(a.segments[i].cluster, b.segments[i].cluster);
  }
  EXPECT_EQ(a.energy, b.energy);
  ASSERT_FALSE(seen.empty());
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
}

TEST(Aca, RecoversPlantedBehaviours) {
  // Three behaviours in long runs; the initial guess is chunks that ignore them.
  const int n = 300;
  Eigen::MatrixXd features(1, n);
  std::vector<int> truth(n);
  for (int i = 0; i < n; ++i) {
    truth[i] = (i / 50) % 3;
    features(0, i) = 4.0 * truth[i] + 0.3 * std::sin(0.7 * i);
  }
  FrameKernel kernel = gaussianKernel(features, 1.0);
  AcaOptions options;
  options.nmax = 30;
  AcaResult result = alignedClusterAnalysis(kernel, {}, chunks(n, 20, 3), options);
  // Every output segment lies inside one behaviour, and each behaviour maps to one cluster.
  std::vector<int> clusterOf(3, -1);
  for (const auto& s : mergeSameClusterRuns(result.segments)) {
    for (int f = s.start; f < s.end; ++f) ASSERT_EQ(truth[f], truth[s.start]) << "segment crosses a cut";
    if (clusterOf[truth[s.start]] < 0) clusterOf[truth[s.start]] = s.cluster;
    EXPECT_EQ(clusterOf[truth[s.start]], s.cluster);
  }
  EXPECT_EQ(result.k, 3);
}

TEST(Aca, DegenerateInputs) {
  AcaOptions options;  // nmax 60
  // Shorter than nmax, single cluster.
  Eigen::MatrixXd features = runFeatures(25, 2, 10, 5);
  FrameKernel kernel = gaussianKernel(features, 1.0);
  AcaResult single = alignedClusterAnalysis(kernel, {}, {{0, 25, 4}}, options);
  expectPartition(single.segments, 25, 1, 60);
  EXPECT_EQ(single.k, 1);
  for (double e : single.energy) EXPECT_TRUE(std::isfinite(e));
  // Constant kernel: every segment is at distance 0 of every centre; any answer, but one.
  FrameKernel constant;
  constant.n = 50;
  constant.values.assign(2500, 1.0f);
  AcaResult flat = alignedClusterAnalysis(constant, {}, chunks(50, 10, 2), options);
  expectPartition(flat.segments, 50, 1, 60);
  for (double e : flat.energy) EXPECT_NEAR(e, 0.0, 1e-12);
  // One frame, and nothing at all.
  FrameKernel one;
  one.n = 1;
  one.values = {1.0f};
  AcaResult tiny = alignedClusterAnalysis(one, {}, {{0, 1, 0}}, options);
  ASSERT_EQ(tiny.segments.size(), 1u);
  EXPECT_EQ(tiny.segments[0].end, 1);
  FrameKernel none;
  EXPECT_TRUE(alignedClusterAnalysis(none, {}, {}, options).segments.empty());
  // A sequence shorter than nmin becomes one segment.
  AcaOptions longMin;
  longMin.nmin = 30;
  AcaResult shortSeq = alignedClusterAnalysis(kernel, {}, chunks(25, 5, 2), longMin);
  ASSERT_EQ(shortSeq.segments.size(), 1u);
  // Initial segments longer than nmax or shorter than nmin are made feasible.
  AcaOptions narrow;
  narrow.nmin = 3;
  narrow.nmax = 6;
  AcaResult fixedUp = alignedClusterAnalysis(kernel, {}, {{0, 1, 0}, {1, 20, 1}, {20, 22, 0}, {22, 25, 1}}, narrow);
  expectPartition(fixedUp.segments, 25, 3, 6);
  // nmax 1: every frame its own segment (kernel k-means on frames).
  AcaOptions frames;
  frames.nmax = 1;
  AcaResult perFrame = alignedClusterAnalysis(kernel, {}, chunks(25, 5, 2), frames);
  ASSERT_EQ(perFrame.segments.size(), 25u);
  for (std::size_t i = 1; i < perFrame.energy.size(); ++i)
    EXPECT_LE(perFrame.energy[i], perFrame.energy[i - 1] + 1e-12);
  // Bad input is refused, not guessed at.
  EXPECT_THROW(alignedClusterAnalysis(kernel, {}, {{0, 20, 0}}, options), std::invalid_argument);
  EXPECT_THROW(alignedClusterAnalysis(kernel, {}, {{0, 10, 0}, {12, 25, 0}}, options), std::invalid_argument);
  EXPECT_THROW(alignedClusterAnalysis(kernel, std::vector<double>(25, 0.0), {{0, 25, 0}}, options),
               std::invalid_argument);
  AcaOptions bad;
  bad.nmin = 4;
  bad.nmax = 7;
  EXPECT_THROW(alignedClusterAnalysis(kernel, {}, {{0, 25, 0}}, bad), std::invalid_argument);
}

TEST(Aca, TimeOnAThousandReducedFrames) {
  // The size of CMU 86_09 after timing reduction; the pipeline budget is 1 s in all.
  const int n = 1000;
  Eigen::MatrixXd features = runFeatures(n, 5, 120, 21);
  FrameKernel kernel = gaussianKernel(features, 1.0);
  std::vector<double> weights(n, 4.8);
  AcaOptions options;  // nmax 60
  auto begin = std::chrono::steady_clock::now();
  AcaResult result = alignedClusterAnalysis(kernel, weights, chunks(n, 40, 5), options);
  double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  std::printf("ACA n=%d nmax=%d: %d iterations, %.1f ms (%.1f ms per iteration)\n", n, options.nmax, result.iterations,
              ms, ms / std::max(1, result.iterations));
  expectPartition(result.segments, n, 1, 60);
  EXPECT_LT(ms / std::max(1, result.iterations), 400.0);
}

TEST(Aca, CentreSampleKeepsEverySegmentWhenTheyFit) {
  const std::vector<Segment> segmentation = chunks(100, 10, 3);
  for (int frames : {0, 100, 1000}) {
    const std::vector<Segment> sample = centreSample(segmentation, frames);
    ASSERT_EQ(sample.size(), segmentation.size());
    for (std::size_t i = 0; i < sample.size(); ++i) EXPECT_EQ(sample[i].start, segmentation[i].start);
  }
}

TEST(Aca, CentreSampleSharesTheBudgetAndSpreadsItThroughTheTake) {
  // Cluster 0: 40 segments of 10 frames; cluster 1: 40 of 10; cluster 2: two of 5 frames.
  std::vector<Segment> segmentation;
  for (int i = 0; i < 80; ++i) segmentation.push_back({10 * i, 10 * i + 10, i % 2});
  segmentation.push_back({800, 805, 2});
  segmentation.push_back({805, 810, 2});
  const std::vector<Segment> sample = centreSample(segmentation, 210);
  std::vector<int> frames(3, 0), count(3, 0);
  for (std::size_t i = 0; i < sample.size(); ++i) {
    frames[sample[i].cluster] += sample[i].end - sample[i].start;
    ++count[sample[i].cluster];
    if (i > 0) EXPECT_LT(sample[i - 1].start, sample[i].start);  // in time order
  }
  // The small cluster keeps both members; the other two share the remaining 200 frames.
  EXPECT_EQ(count[2], 2);
  EXPECT_EQ(frames[0], 100);
  EXPECT_EQ(frames[1], 100);
  // Evenly spaced: the members of cluster 0 reach from the first quarter of the take to the last.
  int first = 1 << 30, last = 0;
  for (const Segment& s : sample)
    if (s.cluster == 0) first = std::min(first, s.start), last = std::max(last, s.start);
  EXPECT_LT(first, 200);
  EXPECT_GT(last, 600);
  // A budget below one segment per cluster still keeps one of each.
  const std::vector<Segment> tiny = centreSample(segmentation, 3);
  std::vector<int> kept(3, 0);
  for (const Segment& s : tiny) ++kept[s.cluster];
  EXPECT_EQ(kept, (std::vector<int>{1, 1, 1}));
}

TEST(Aca, DynamicProgrammeAgainstASampleEqualsBruteForce) {
  std::mt19937 rng(17);
  int sampled = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 4 + int(rng() % 5);  // 4..8
    AcaOptions options;
    options.nmax = 3;
    options.centreFrames = 2 + int(rng() % 3);  // fewer frames than the centres' segments hold
    Eigen::MatrixXd features(2, n);
    for (int i = 0; i < n; ++i) features.col(i) << double(rng() % 100) / 30.0, double(rng() % 100) / 30.0;
    // Both kinds of kernel: the DP reads them through the same columns.
    const FrameKernel kernel = trial % 2 ? gaussianKernel(features, 0.8) : onDemandGaussianKernel(features, 0.8);
    std::vector<double> weights(n);
    for (double& w : weights) w = 1 + int(rng() % 3);
    std::vector<Segment> centres;
    for (int start = 0, i = 0; start < n; ++i) {
      const int end = std::min(n, start + 1 + int(rng() % 2));
      centres.push_back({start, end, i % 2});
      start = end;
    }
    const std::vector<Segment> sample = centreSample(centres, options.centreFrames);
    if (sample.size() == centres.size()) continue;  // the budget held them all
    ++sampled;

    double bruteBest = INFINITY;
    std::vector<int> ends;
    std::function<void(int)> enumerate = [&](int start) {
      if (start == n) {
        const int m = int(ends.size());
        for (int labels = 0; labels < (1 << m); ++labels) {
          double total = 0;
          for (int i = 0, from = 0; i < m; from = ends[i], ++i)
            total += test::distanceToMean(kernel, weights, from, ends[i], sample, (labels >> i) & 1);
          bruteBest = std::min(bruteBest, total);
        }
        return;
      }
      for (int length = 1; length <= options.nmax && start + length <= n; ++length) {
        ends.push_back(start + length);
        enumerate(start + length);
        ends.pop_back();
      }
    };
    enumerate(0);
    const AcaStep step = acaDynamicProgramming(kernel, weights, centres, options);
    expectPartition(step.segments, n, 1, options.nmax);
    EXPECT_NEAR(step.objective, bruteBest, 1e-6) << "trial " << trial;
  }
  EXPECT_GE(sampled, 30);
}

TEST(Aca, SampledCentresFindPlantedBehavioursAndNeverRaiseTheEnergy) {
  // Three behaviours in runs of 40-60 frames over 1,200 frames: the centres from 300 frames of
  // members (about a quarter) still give every behaviour its own cluster.
  const int n = 1200;
  Eigen::MatrixXd features(1, n);
  std::vector<int> truth(n);
  std::mt19937 rng(5);
  for (int i = 0, c = 0; i < n; c = (c + 1 + int(rng() % 2)) % 3) {
    const int length = 40 + int(rng() % 21);
    for (int j = 0; j < length && i < n; ++j, ++i) {
      truth[i] = c;
      features(0, i) = 4.0 * c + 0.3 * std::sin(0.7 * i);
    }
  }
  const FrameKernel kernel = onDemandGaussianKernel(features, 1.0);
  AcaOptions options;
  options.nmax = 30;
  options.centreFrames = 300;
  std::vector<Segment> initial;  // the truth's runs, cut into chunks of 25, one in nine mislabelled
  for (int start = 0; start < n; start += 25)
    initial.push_back({start, std::min(n, start + 25), (start / 25) % 9 == 4 ? (truth[start] + 1) % 3 : truth[start]});
  const AcaResult result = alignedClusterAnalysis(kernel, {}, initial, options);
  for (std::size_t i = 1; i < result.energy.size(); ++i) EXPECT_LT(result.energy[i], result.energy[i - 1]);
  EXPECT_EQ(result.k, 3);
  int wrong = 0;
  std::vector<int> clusterOf(3, -1);
  for (const Segment& s : result.segments)
    for (int f = s.start; f < s.end; ++f) {
      if (clusterOf[truth[f]] < 0) clusterOf[truth[f]] = s.cluster;
      wrong += clusterOf[truth[f]] != s.cluster;
    }
  EXPECT_LT(wrong, n / 50) << "frames off their behaviour's cluster";
}

// The change statistic (change.h): its peak where one behaviour turns smoothly into another, a
// calm take and a take of short actions told apart, splices and short windows respected; and
// cuts placed at the largest change (refine.h placeCutsAtChange).
#include <gtest/gtest.h>

#include <cmath>

#include "motionseg/segmentation/change.h"
#include "motionseg/segmentation/refine.h"

using namespace motionseg;

namespace {

constexpr double kRate = 30;  // frames per second, as the timing reduction's blocks
constexpr double kPi = 3.14159265358979323846;

// Three features of a periodic behaviour: a cycle of `period` seconds at `amplitude` about
// `offset`, sampled at frame f.
Eigen::Vector3d behaviour(int f, double period, double amplitude, double offset) {
  const double phase = 2 * kPi * f / (kRate * period);
  return {offset + amplitude * std::sin(phase), amplitude * std::cos(phase), offset * 0.5};
}

// Behaviours of the given lengths (seconds) one after the other, alternating between two
// kinds, each cross-faded into the next over `fade` seconds by a smoothstep, as a continuous
// capture turns one action into the next without a seam. cuts: the middle of each fade.
Eigen::MatrixXd smoothlyJoined(const std::vector<double>& seconds, double fade, std::vector<int>* cuts = nullptr) {
  std::vector<int> starts{0};
  for (double s : seconds) starts.push_back(starts.back() + int(std::lround(s * kRate)));
  const int n = starts.back(), half = int(std::lround(fade * kRate / 2));
  Eigen::MatrixXd x(3, n);
  const auto kind = [](std::size_t i, int f) {
    return i % 2 == 0 ? behaviour(f, 0.8, 1.0, 0.0) : behaviour(f, 1.3, 0.4, 1.5);
  };
  for (int f = 0; f < n; ++f) {
    std::size_t i = 0;
    while (f >= starts[i + 1]) ++i;
    Eigen::Vector3d value = kind(i, f);
    // Within half a fade of a cut, the neighbour's motion weighs in.
    if (i + 1 < seconds.size() && f >= starts[i + 1] - half) {
      const double u = double(f - (starts[i + 1] - half)) / (2 * half), w = u * u * (3 - 2 * u);
      value = (1 - w) * value + w * kind(i + 1, f);
    } else if (i > 0 && f < starts[i] + half) {
      const double u = double(f - (starts[i] - half)) / (2 * half), w = u * u * (3 - 2 * u);
      value = (1 - w) * kind(i - 1, f) + w * value;
    }
    x.col(f) = value;
  }
  if (cuts) cuts->assign(starts.begin() + 1, starts.end() - 1);
  return x;
}

int largestAround(const std::vector<double>& profile, int centre, int reach) {
  int best = centre;
  for (int t = std::max(0, centre - reach); t < std::min(int(profile.size()), centre + reach); ++t)
    if (profile[t] > profile[best]) best = t;
  return best;
}

}  // namespace

TEST(ChangeProfile, PeaksWhereOneBehaviourTurnsSmoothlyIntoAnother) {
  std::vector<int> cuts;
  const Eigen::MatrixXd x = smoothlyJoined({4, 4}, 0.4, &cuts);
  const double sigma = medianFrameDistance(x);
  for (double window : {0.25, 0.5, 1.0}) {
    const std::vector<double> profile = changeProfile(x, int(window * kRate), sigma);
    ASSERT_EQ(profile.size(), std::size_t(x.cols()));
    // The largest change of the whole take is within 0.25 s of the middle of the cross-fade.
    const int peak = int(std::max_element(profile.begin(), profile.end()) - profile.begin());
    EXPECT_LE(std::abs(peak - cuts[0]), int(0.25 * kRate)) << "window " << window;
    // Inside either behaviour, away from the fade, windows as long as a cycle see one behaviour
    // on both sides (shorter ones see its phases).
    if (window >= 1.0) {
      EXPECT_LT(profile[int(1.5 * kRate)], 0.2 * profile[peak]);
      EXPECT_LT(profile[int(6.5 * kRate)], 0.2 * profile[peak]);
    }
    for (double v : profile) EXPECT_TRUE(v >= 0 && v <= 2);
  }
}

TEST(ChangeProfile, ACalmTakeAndATakeOfShortActionsAreToldApart) {
  // Four behaviours of 10 s against twenty of 0.5-1.5 s: the calmest quarter of the frames
  // sees one behaviour on both sides in the first, and a change within a second in the second.
  const Eigen::MatrixXd calm = smoothlyJoined({10, 10, 10, 10}, 0.4);
  std::vector<double> lengths;
  for (int i = 0; i < 20; ++i) lengths.push_back(0.5 + 0.25 * (i % 5));
  const Eigen::MatrixXd busy = smoothlyJoined(lengths, 0.3);
  const auto calmest = [](const Eigen::MatrixXd& x) {
    return profileQuantile(changeProfile(x, int(kRate), medianFrameDistance(x)), 0.25);
  };
  EXPECT_LT(calmest(calm), 0.05);
  EXPECT_GT(calmest(busy), 0.1);
}

TEST(ChangeProfile, NoWindowReachesAcrossASpliceOrPastTheEnds) {
  std::vector<int> cuts;
  const Eigen::MatrixXd x = smoothlyJoined({3, 3}, 0.4, &cuts);
  const int window = int(0.5 * kRate), n = int(x.cols());
  const std::vector<double> whole = changeProfile(x, window, 1.0);
  // Only where both windows fit is there a value.
  for (int t = 0; t < window; ++t) EXPECT_EQ(whole[t], 0.0);
  for (int t = n - window + 1; t < n; ++t) EXPECT_EQ(whole[t], 0.0);
  EXPECT_GT(whole[cuts[0]], 0.0);
  // With the take spliced at the cut, the two pieces are measured apart: no value within a
  // window of the splice, and the change there is left to the splice.
  const std::vector<double> spliced = changeProfile(x, window, 1.0, {cuts[0]});
  for (int t = cuts[0] - window + 1; t < cuts[0] + window; ++t) EXPECT_EQ(spliced[t], 0.0) << t;
  EXPECT_EQ(spliced[window], whole[window]);
  // Degenerate input: too short, no window, no bandwidth.
  EXPECT_EQ(changeProfile(Eigen::MatrixXd(3, 3), 2, 1.0), std::vector<double>(3, 0.0));
  EXPECT_EQ(changeProfile(x, 1, 1.0), std::vector<double>(std::size_t(n), 0.0));
  EXPECT_EQ(profileQuantile({}, 0.25), 0.0);
  EXPECT_EQ(profileQuantile({0, 0.3, 0, 0.1, 0.2, 0.4}, 0.25), 0.1);  // zeros are undefined, not calm
  EXPECT_EQ(medianFrameDistance(Eigen::MatrixXd::Zero(3, 10)), 1.0);
}

TEST(PlaceCutsAtChange, EachCutGoesToTheLargestChangeWithinReach) {
  // Reduced frame r starts at original frame 4 r; change peaks at r = 7 and r = 15.
  const int n = 24;
  std::vector<int> firstFrame(n);
  for (int r = 0; r < n; ++r) firstFrame[r] = 4 * r;
  std::vector<double> change(n, 0.1);
  change[7] = 0.9;
  change[15] = 0.8;
  change[12] = 0.85;  // larger, but out of the second cut's reach
  std::vector<Segment> segments = {{0, 9, 0}, {9, 17, 1}, {17, n, 0}};
  std::vector<CutEvidence> evidence(2);
  evidence[0].cut = 9;
  evidence[1].cut = 17;
  placeCutsAtChange(change, firstFrame, 8.0, segments, &evidence);
  EXPECT_EQ(segments[0].end, 7);
  EXPECT_EQ(segments[1].start, 7);
  EXPECT_EQ(segments[1].end, 15);
  EXPECT_EQ(segments[2].start, 15);
  EXPECT_EQ(evidence[0].cut, 7);
  EXPECT_EQ(evidence[1].cut, 15);
  // A cut at a splice stays, and none moves across one.
  segments = {{0, 9, 0}, {9, 17, 1}, {17, n, 0}};
  placeCutsAtChange(change, firstFrame, 8.0, segments, nullptr, {8, 17});
  EXPECT_EQ(segments[1].start, 9);
  EXPECT_EQ(segments[2].start, 17);
  // Neighbours of one cluster have no cut to place; no segment is emptied.
  segments = {{0, 8, 0}, {8, 9, 1}, {9, n, 2}};
  placeCutsAtChange(change, firstFrame, 40.0, segments);
  for (const Segment& s : segments) EXPECT_LT(s.start, s.end);
  EXPECT_THROW(placeCutsAtChange({0.1}, firstFrame, 8.0, segments), std::invalid_argument);
}

// The segment helpers the stages share (segments.h).
#include "motionseg/segmentation/segments.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace motionseg {
namespace {

// misfit for n frames of k states: state `truth[i]` fits frame i (0), every other costs `off`.
std::vector<double> misfitOf(const std::vector<int>& truth, int k, double off) {
  std::vector<double> misfit;
  for (int state : truth)
    for (int c = 0; c < k; ++c) misfit.push_back(c == state ? 0.0 : off);
  return misfit;
}

TEST(Segments, TheLeastMisfitPathSwitchesOnlyWhereStayingCostsMore) {
  // 0 0 0 1 0 0 2 2 2 2: a one-frame blip of state 1 costs 1 to stay through, a switch there and
  // back 2 at a cut cost of 1, so it is not taken; four frames of state 2 are.
  const std::vector<int> truth = {0, 0, 0, 1, 0, 0, 2, 2, 2, 2};
  const std::vector<double> cutCost(truth.size(), 1.0);
  const std::vector<int> path = leastMisfitPath(misfitOf(truth, 3, 1.0), 3, cutCost);
  EXPECT_EQ(path, (std::vector<int>{0, 0, 0, 0, 0, 0, 2, 2, 2, 2}));
  // Free cuts follow every frame; dear cuts before frames 5 and 6 move the switch to the next
  // cheap one: staying in 0 through frame 6 and switching before frame 7 costs 2, switching
  // before frame 4 would cost 3 (the cut and frames 4 and 5 under state 2).
  std::vector<double> free(truth.size(), 0.0);
  EXPECT_EQ(leastMisfitPath(misfitOf(truth, 3, 1.0), 3, free), truth);
  std::vector<double> dear = cutCost;
  dear[5] = dear[6] = 10;
  EXPECT_EQ(leastMisfitPath(misfitOf(truth, 3, 1.0), 3, dear), (std::vector<int>{0, 0, 0, 0, 0, 0, 0, 2, 2, 2}));
  EXPECT_TRUE(leastMisfitPath({}, 3, {}).empty());
  EXPECT_THROW(leastMisfitPath({0.0, 1.0}, 3, cutCost), std::invalid_argument);
}

TEST(Segments, TheLeastMisfitPathBreaksTiesTheSameWayEveryTime) {
  // Every state fits every frame alike: the path keeps the lowest state throughout.
  const std::vector<double> flat(4 * 3, 1.0), noCost(4, 0.0);
  EXPECT_EQ(leastMisfitPath(flat, 3, noCost), (std::vector<int>{0, 0, 0, 0}));
  // States 1 and 2 fit frames 2 and 3 equally well, and better than 0: a switch goes to the lower.
  const std::vector<double> tied = {0, 1, 1, 0, 1, 1, 1, 0, 0, 1, 0, 0};
  EXPECT_EQ(leastMisfitPath(tied, 3, std::vector<double>(4, 0.5)), (std::vector<int>{0, 0, 1, 1}));
  // A switch that saves exactly its cost is not taken: the state is kept on a tie.
  const std::vector<double> even = {0, 1, 0, 1, 1, 0};
  EXPECT_EQ(leastMisfitPath(even, 2, {0.0, 1.0, 1.0}), (std::vector<int>{0, 0, 0}));
}

}  // namespace
}  // namespace motionseg

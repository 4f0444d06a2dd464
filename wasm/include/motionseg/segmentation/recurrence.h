// Returns to rest (not in the paper): how often the pose at a frame comes back in the rest of the
// take. Between two actions a performer passes through the poses he keeps returning to (standing,
// arms down); inside one action, between its phases (going down and lying, a kick's wind-up and
// the kick), the body is where it seldom is. So on a take of short actions a cut at a pose that
// seldom recurs is a cut between phases of one action, and its two sides are one behaviour.
//
// Frames: columns (the reduced frames), each with its time in seconds, increasing.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "motionseg/segmentation/segments.h"

namespace motionseg {

// Most frames each frame is compared with (taken evenly through the take), so that the cost is
// O(n * kRecurrenceSamples * d) at any length of take.
constexpr int kRecurrenceSamples = 1500;

// recurrence[i], in [0, 1]: the number of one-second stretches of the take, apart from the second
// either side of frame i, that hold a pose within `near` of frame i's, over that number for the
// take's most recurrent frame (its rest pose). A pose held still counts once per second, not per
// frame: lying on the floor for three seconds counts a few times, where the rest pose between
// actions counts once each time it comes back. `near` is the nearQuantile-quantile of the distances
// between the compared frames, a scale of the take's own.
// poses: one column per frame (the key joints' body-frame positions, features.h, in heights);
// seconds: one per column. Deterministic: distances are summed in a fixed order.
std::vector<double> poseRecurrence(const Eigen::MatrixXd& poses, const std::vector<double>& seconds,
                                   double nearQuantile);

// Each cut (a segment's start, other than a cut in fixedCuts) where no frame within reachSeconds
// of it has a recurrence of at least minRecurrence joins its two segments into one, which takes the
// cluster of the one with more weight (ties: the earlier); then neighbours of one cluster are
// joined. Left to right. segments: a partition of the frames; recurrence and seconds: one per
// frame; weights: the original frames each stands for. joined, if given, receives the frames of
// the cuts that went.
void joinPhasesAwayFromRest(const std::vector<double>& recurrence, const std::vector<double>& seconds,
                            const std::vector<double>& weights, double reachSeconds, double minRecurrence,
                            std::vector<Segment>& segments, const std::vector<int>& fixedCuts = {},
                            std::vector<int>* joined = nullptr);

}  // namespace motionseg

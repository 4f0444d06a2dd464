// The change statistic (not in the paper): how different the motion just before a frame is from
// the motion just after it, as the kernel two-sample distance (squared MMD, Gretton et al. 2012)
// between the frame features of a window on each side. Inside one behaviour the two windows hold
// the same poses and speeds, however fast the body moves; where one action turns into the next
// they do not, with or without a seam.
//
// The pipeline reads it twice (pipeline.h): the take's time scale, from how alike its calmest
// frames' two sides are over a second; and, on a take of short actions, where exactly each cut
// goes, at the largest change near it.
//
// Frames: columns of the features given, evenly spaced in time (the timing reduction's blocks
// before any merging), 0-based; the change at t is the cut between columns t - 1 and t.
#pragma once
#include <Eigen/Core>
#include <vector>

namespace motionseg {

// The median distance between frames (columns) of features, over at most about 400 frames
// taken evenly through the take: the usual bandwidth of a two-sample kernel test, a scale of
// the data's own (so the statistic is free of the features' units). 1 when every frame is alike.
double medianFrameDistance(const Eigen::MatrixXd& features);

// The q-quantile (0 < q <= 1) of the distances between the frames (columns) of features, over at
// most about maxFrames frames taken evenly through the take (every ceil(n / maxFrames)-th from the
// first); 0 with fewer than two frames. medianFrameDistance is q = 0.5 over 400.
double frameDistanceQuantile(const Eigen::MatrixXd& features, double q, int maxFrames);

// profile[t] = squared MMD between columns [t - window, t) and [t, t + window) of features
// (d x n, biased estimate, in [0, 2]) on the Gaussian kernel exp(-|x - y|^2 / (2 sigma^2)),
// where both windows are whole and inside one piece of recording (pieceStarts: increasing columns
// where a new piece begins, as at a splice); 0 elsewhere (near the ends and the splices: a
// clipped window is a poorer estimate). O(n * window * d) time, O(n * window) memory.
std::vector<double> changeProfile(const Eigen::MatrixXd& features, int window, double sigma,
                                  const std::vector<int>& pieceStarts = {});

// How alike the two sides of the calmest frames are: the q-quantile (0 <= q <= 1, the lower
// one) of the profile over the columns where it is defined (> 0); 0 when there are none.
double profileQuantile(const std::vector<double>& profile, double q);

}  // namespace motionseg

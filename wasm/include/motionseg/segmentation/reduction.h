// Timing reduction (paper Section 4): fewer frames, same motion.
//
// Two steps on the combined features (features.h) of the ORIGINAL frames:
// 1. Downsampling: frames are taken in blocks of `step` consecutive frames; each block's
//    feature is the block mean (an average, not a pick, so fast motions do not alias).
// 2. Merging: a run of consecutive blocks whose features stay within `mergeThreshold` of the
//    run's first block (Euclidean feature distance) becomes one reduced frame, up to maxRun
//    blocks per run (as in Zhou's ACA tempoReduce). Its feature is the sample-weighted mean.
// Reduced frame r stands for original frames [start[r], start[r+1]) (the last ends at the
// frame count); weight[r] is that number of original frames, so weights sum to the frame
// count and every result maps back to original frame numbers.
#pragma once
#include <Eigen/Core>
#include <vector>

namespace motionseg {

struct ReductionOptions {
  int downsample = 0;          // block length in original frames; 0 = automatic (~30 fps)
  double mergeThreshold = -1;  // feature units; < 0 = automatic, 0 = no merging
  int maxRun = 5;              // most downsampled blocks one reduced frame may stand for
};

struct TimingReduction {
  int step = 1;                // block length used, original frames
  double mergeThreshold = 0;   // threshold used (automatic value resolved)
  std::vector<int> start;      // first original frame of each reduced frame, increasing
  std::vector<double> weight;  // original frames each reduced frame stands for
  Eigen::MatrixXd features;    // one column per reduced frame
  int reducedCount() const { return int(start.size()); }
};

// step = max(1, round(fps / 30)): about 30 samples per second, enough for human motion, at
// any length of take (the stages after it are linear in the length: ACA's centres are sampled
// past 6,000 reduced frames, aca.h centreSample).
int automaticDownsample(double fps);

// The automatic merge threshold: a quarter of the median distance between consecutive
// downsampled blocks that differ at all. It adapts to how fast this sequence moves, so only
// stretches much slower than usual (holds, turning points) are merged. Exact repeats are left
// out of the median, or a capture that is mostly still would get threshold 0; they merge
// anyway whenever the threshold is above 0.
double automaticMergeThreshold(const Eigen::MatrixXd& blockFeatures);

// features: one column per original frame. breaks: increasing original frames where a reduced
// frame must begin (splices.h), whatever the step and the merging. Throws
// std::invalid_argument on negative options.
TimingReduction reduceTiming(const Eigen::MatrixXd& features, double fps, const ReductionOptions& options,
                             const std::vector<int>& breaks = {});

// Any other per-original-frame matrix reduced the same way: column r is the mean of the
// original columns [start[r], start[r+1]).
Eigen::MatrixXd reduceColumns(const TimingReduction& reduction, const Eigen::MatrixXd& perFrame);

// First original frame of reduced frame r; r == reducedCount() gives `frames` (the end).
int reducedToOriginal(const TimingReduction& reduction, int r, int frames);

}  // namespace motionseg

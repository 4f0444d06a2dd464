// Aligned Cluster Analysis (paper Section 7): kernel k-means over variable-length segments with
// DTAK, by coordinate descent (winner-take-all for G, dynamic programming for E).
// All frame numbers here are REDUCED frames (0-based, end exclusive).
#pragma once
#include <functional>
#include <vector>

#include "motionseg/dtak.h"
#include "motionseg/pipeline.h"

namespace motionseg {

struct AcaOptions {
  int nmax = 60;          // longest segment, reduced frames
  int maxIterations = 20;
};

struct AcaResult {
  std::vector<Segment> segments;  // reduced frames; cover [0, kernel.n)
  int k = 0;                      // clusters still populated (ids renumbered 0..k-1)
  std::vector<double> energy;     // J_aca of the initial segmentation, then after each iteration
  int iterations = 0;
};

// initial: a segmentation of [0, kernel.n) (e.g. from CFSFDP); segments longer than nmax are split.
// progress(fraction) is called during the DP sweeps.
AcaResult alignedClusterAnalysis(const FrameKernel& kernel, const std::vector<double>& weights,
                                 const std::vector<Segment>& initial, const AcaOptions& options,
                                 const std::function<void(double)>& progress = {});

// J_aca (Eq. 14) of a segmentation under the kernel.
double acaEnergy(const FrameKernel& kernel, const std::vector<double>& weights,
                 const std::vector<Segment>& segments);

}  // namespace motionseg

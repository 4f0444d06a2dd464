// Reference formulas for the ACA tests: straight from the paper's definitions, slow and in
// double, to check the incremental dynamic programme against.
#pragma once
#include <vector>

#include "motionseg/segmentation/dtak.h"
#include "motionseg/segmentation/pipeline.h"

namespace motionseg::test {

// dist^2 of segment [start, end) to the mean of `cluster` in `centres` (Eq. 15), with segmentDtak.
inline double distanceToMean(const FrameKernel& kernel, const std::vector<double>& weights, int start, int end,
                             const std::vector<Segment>& centres, int cluster) {
  double cross = 0, within = 0;
  int members = 0;
  for (const auto& a : centres) {
    if (a.cluster != cluster) continue;
    ++members;
    cross += segmentDtak(kernel, weights, start, end, a.start, a.end);
    for (const auto& b : centres)
      if (b.cluster == cluster) within += segmentDtak(kernel, weights, a.start, a.end, b.start, b.end);
  }
  return segmentDtak(kernel, weights, start, end, start, end) - 2 * cross / members +
         within / (double(members) * members);
}

}  // namespace motionseg::test

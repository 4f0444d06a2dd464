// Splice detection, see splices.h.
#include "motionseg/segmentation/splices.h"

#include <algorithm>
#include <cmath>

namespace motionseg {

double stepAround(const std::vector<double>& poseStep, int f, int around) {
  const int frames = int(poseStep.size());
  double largest = 0;
  for (int g = std::max(1, f - around); g <= std::min(frames - 1, f + around); ++g)
    if (g != f) largest = std::max(largest, poseStep[std::size_t(g)]);
  return largest;
}

std::vector<int> detectSplices(const std::vector<double>& poseStep, double fps, const SpliceOptions& options) {
  const int frames = int(poseStep.size());
  const int around = std::max(1, int(std::lround(options.aroundSeconds * (fps > 0 ? fps : 120.0))));
  std::vector<int> splices;
  for (int f = 1; f < frames; ++f) {
    const double step = poseStep[std::size_t(f)];
    if (step >= options.minStep && step > options.spikeRatio * stepAround(poseStep, f, around)) splices.push_back(f);
  }
  return splices;
}

}  // namespace motionseg

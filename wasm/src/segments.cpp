// Segment-list helpers shared by the stages (pipeline.h).
#include <algorithm>

#include "motionseg/pipeline.h"

namespace motionseg {

std::vector<Segment> mergeSameClusterRuns(const std::vector<Segment>& segments) {
  std::vector<Segment> merged;
  for (const auto& segment : segments) {
    if (!merged.empty() && merged.back().cluster == segment.cluster && merged.back().end == segment.start)
      merged.back().end = segment.end;
    else
      merged.push_back(segment);
  }
  return merged;
}

void renumberByAppearance(std::vector<Segment>& segments) {
  std::vector<int> renumber;
  int next = 0;
  for (Segment& s : segments) {
    if (s.cluster >= int(renumber.size())) renumber.resize(s.cluster + 1, -1);
    if (renumber[s.cluster] < 0) renumber[s.cluster] = next++;
    s.cluster = renumber[s.cluster];
  }
}

}  // namespace motionseg

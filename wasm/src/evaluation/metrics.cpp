// Scores of a segmentation against ground truth (paper Section 8.2, Eqs. 18-21); the exact
// definitions, edge cases included, are in metrics.h.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>

#include "evaluation/hungarian.h"
#include "motionseg/error.h"
#include "motionseg/evaluation/metrics.h"

namespace motionseg {
namespace {

void requirePartition(const std::vector<Segment>& result, int frames) {
  std::string why;
  if (!tilesFrames(result, frames, &why)) throw std::invalid_argument("evaluate: " + why);
}

// Maximum bipartite matching by augmenting paths (Kuhn); adjacency lists in ascending order,
// so the matching found is deterministic. Returns, per right vertex, its left partner or -1.
std::vector<int> maximumMatching(const std::vector<std::vector<int>>& adjacency, int rightCount) {
  std::vector<int> matchOfRight(rightCount, -1);
  std::vector<char> visited;
  std::function<bool(int)> augment = [&](int left) {
    for (int right : adjacency[left]) {
      if (visited[right]) continue;
      visited[right] = 1;
      if (matchOfRight[right] < 0 || augment(matchOfRight[right])) {
        matchOfRight[right] = left;
        return true;
      }
    }
    return false;
  };
  for (int left = 0; left < int(adjacency.size()); ++left) {
    visited.assign(rightCount, 0);
    augment(left);
  }
  return matchOfRight;
}

// Scores::tolerantAccuracy: the majority label of each cluster over the frames outside the
// truth's transition ranges, and the share of those frames that carry it.
double tolerantAccuracy(const std::vector<Segment>& result, const std::vector<TruthSegment>& truth,
                        const std::vector<Segment>& truthSegments, int clusterSlots, int labels, int frames) {
  std::vector<int> labelOf(std::size_t(frames), -1);  // -1: unlabelled, or inside a transition range
  for (std::size_t t = 0; t < truth.size(); ++t)
    std::fill(labelOf.begin() + truth[t].start, labelOf.begin() + truth[t].end, truthSegments[t].cluster);
  for (const TruthSegment& segment : truth)
    if (segment.endCutLo >= 0 && segment.endCutHi >= 0)
      for (int f = std::max(0, segment.endCutLo); f < std::min(frames, segment.endCutHi); ++f) labelOf[f] = -1;
  std::vector<double> confusion(std::size_t(clusterSlots) * labels, 0.0);
  std::size_t r = 0;
  for (int frame = 0; frame < frames; ++frame) {
    if (result[r].end == frame) ++r;
    if (labelOf[frame] >= 0) confusion[std::size_t(result[r].cluster) * labels + labelOf[frame]] += 1;
  }
  double kept = 0, majority = 0;
  for (int c = 0; c < clusterSlots; ++c) {
    const auto row = confusion.begin() + std::ptrdiff_t(c) * labels;
    kept += std::accumulate(row, row + labels, 0.0);
    majority += *std::max_element(row, row + labels);
  }
  return kept > 0 ? majority / kept : 1.0;
}

}  // namespace

std::vector<Segment> segmentsFromLabels(const std::vector<TruthSegment>& rows, std::vector<std::string>* labels) {
  std::map<std::string, int> index;
  std::vector<Segment> segments;
  segments.reserve(rows.size());
  if (labels) labels->clear();
  for (const TruthSegment& row : rows) {
    const auto inserted = index.emplace(row.label, int(index.size()));
    if (inserted.second && labels) labels->push_back(row.label);
    segments.push_back({row.start, row.end, inserted.first->second});
  }
  return segments;
}

Scores evaluate(const std::vector<Segment>& result, const std::vector<TruthSegment>& truth, int frames, double fps) {
  if (frames <= 0) throw std::invalid_argument("evaluate: the sequence has no frames");
  requirePartition(result, frames);
  if (truth.empty()) throw InputError("labels", 0, "expected at least one labelled stretch");
  for (std::size_t i = 0; i < truth.size(); ++i)
    if (truth[i].start < 0 || truth[i].end <= truth[i].start || (i > 0 && truth[i].start < truth[i - 1].end))
      throw InputError("labels", 0, "the labelled stretches must be in frame order, none overlapping");
  if (truth.back().end > frames)
    throw InputError("labels", 0,
                     "the labels cover frames 1.." + std::to_string(truth.back().end) + " but the motion has " +
                         std::to_string(frames) + " frames");

  Scores scores;
  const std::vector<Segment> truthSegments = segmentsFromLabels(truth, &scores.labels);
  scores.kTrue = int(scores.labels.size());

  int clusterSlots = 0;
  for (const auto& segment : result) clusterSlots = std::max(clusterSlots, segment.cluster + 1);
  std::vector<char> present(clusterSlots, 0);
  for (const auto& segment : result) present[segment.cluster] = 1;
  for (char p : present) scores.k += p;

  // Eq. 18: frames shared by each (cluster, label) pair, by sweeping the result over each labelled
  // stretch (unlabelled frames count for nothing).
  std::vector<double> confusion(std::size_t(clusterSlots) * scores.kTrue, 0.0);
  double labelledFrames = 0;
  std::size_t r = 0;
  for (std::size_t t = 0; t < truth.size(); ++t) {
    labelledFrames += truth[t].end - truth[t].start;
    while (result[r].end <= truth[t].start) ++r;
    for (int frame = truth[t].start; frame < truth[t].end;) {
      const int until = std::min(result[r].end, truth[t].end);
      confusion[std::size_t(result[r].cluster) * scores.kTrue + truthSegments[t].cluster] += until - frame;
      frame = until;
      if (result[r].end == frame && frame < truth[t].end) ++r;
    }
  }
  // Eq. 19 with a one-to-one (possibly rectangular) assignment.
  std::vector<int> assignment = maximumAssignment(confusion, clusterSlots, scores.kTrue);
  double matched = 0;
  scores.clusterToLabel.assign(clusterSlots, -1);
  for (int c = 0; c < clusterSlots; ++c) {
    if (!present[c] || assignment[c] < 0) continue;
    const double shared = confusion[std::size_t(c) * scores.kTrue + assignment[c]];
    // A pairing that shares no frame is an artefact of one-to-one matching, not a meaning.
    if (shared > 0) scores.clusterToLabel[c] = assignment[c];
    matched += shared;
  }
  scores.accuracy = matched / labelledFrames;
  scores.tolerantAccuracy = tolerantAccuracy(result, truth, truthSegments, clusterSlots, scores.kTrue, frames);

  // Eqs. 20-21.
  std::vector<int>& reported = scores.cutFrames;
  for (std::size_t i = 1; i < result.size(); ++i)
    if (result[i].cluster != result[i - 1].cluster) reported.push_back(result[i].start);
  const int tolerance = int(std::lround(0.5 * fps));
  std::vector<std::vector<int>> candidates;
  for (std::size_t i = 0; i + 1 < truth.size(); ++i) {
    const TruthSegment& ending = truth[i];
    const TruthSegment& next = truth[i + 1];
    CutWindow window;
    if (next.start == ending.end) {
      const bool hasRange = ending.endCutLo >= 0 && ending.endCutHi >= 0;
      window = {ending.end, hasRange ? ending.endCutLo : ending.end - tolerance,
                hasRange ? ending.endCutHi : ending.end + tolerance};
    } else if (next.label != ending.label) {
      // Unlabelled frames between two behaviours: the change is somewhere in them.
      window = {(ending.end + next.start) / 2, ending.end - tolerance, next.start + tolerance};
    } else {
      continue;  // one behaviour, its annotation interrupted: no cut
    }
    scores.trueCutWindows.push_back(window);
    candidates.emplace_back();
    for (int j = 0; j < int(reported.size()); ++j)
      if (reported[j] >= window.lo && reported[j] <= window.hi) candidates.back().push_back(j);
  }
  scores.cuts = int(reported.size());
  scores.trueCuts = int(scores.trueCutWindows.size());
  scores.cutMatch = maximumMatching(candidates, scores.cuts);
  scores.correctCuts = int(std::count_if(scores.cutMatch.begin(), scores.cutMatch.end(), [](int t) { return t >= 0; }));
  scores.precision = scores.cuts > 0 ? double(scores.correctCuts) / scores.cuts : (scores.trueCuts == 0 ? 1.0 : 0.0);
  scores.recall = scores.trueCuts > 0 ? double(scores.correctCuts) / scores.trueCuts : 1.0;
  std::vector<double> errors;
  if (!reported.empty()) {
    for (const CutWindow& window : scores.trueCutWindows) {
      // reported is increasing: the nearest cut is the first at or after the true one, or the one before.
      const auto after = std::lower_bound(reported.begin(), reported.end(), window.frame);
      int offset = after != reported.end() ? *after - window.frame : std::numeric_limits<int>::max();
      if (after != reported.begin() && window.frame - *(after - 1) <= offset) offset = *(after - 1) - window.frame;
      scores.trueCutOffsets.push_back(offset);
      if (fps > 0) errors.push_back(std::abs(offset) / fps);
    }
  }
  scores.medianCutError = median(std::move(errors));
  return scores;
}

double median(std::vector<double> values) {
  if (values.empty()) return -1;
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

double matchedAccuracy(const std::vector<double>& confusion, int clusters, int labels) {
  if (clusters < 0 || labels < 0 || confusion.size() != std::size_t(clusters) * std::size_t(labels))
    throw std::invalid_argument("matchedAccuracy: the confusion must be clusters x labels");
  double total = 0;
  for (double frames : confusion) total += frames;
  if (!(total > 0)) return 0;
  const std::vector<int> assigned = maximumAssignment(confusion, clusters, labels);
  double matched = 0;
  for (int c = 0; c < clusters; ++c)
    if (assigned[std::size_t(c)] >= 0)
      matched += confusion[std::size_t(c) * std::size_t(labels) + std::size_t(assigned[std::size_t(c)])];
  return matched / total;
}

Scores evaluateTogether(const std::vector<std::vector<Segment>>& results,
                        const std::vector<std::vector<TruthSegment>>& truths, const std::vector<int>& frames,
                        double fps) {
  if (results.size() != truths.size() || results.size() != frames.size() || results.empty())
    throw std::invalid_argument("evaluateTogether: one result, truth and length per take");
  std::vector<Segment> result;
  std::vector<TruthSegment> truth;
  int offset = 0;
  for (std::size_t t = 0; t < results.size(); ++t) {
    for (Segment s : results[t]) result.push_back({s.start + offset, s.end + offset, s.cluster});
    for (TruthSegment s : truths[t]) {
      s.start += offset;
      s.end += offset;
      // The end of a take is no cut: its last stretch's range is left open.
      if (s.endCutLo >= 0) s.endCutLo += offset, s.endCutHi += offset;
      truth.push_back(s);
    }
    offset += frames[t];
  }
  return evaluate(result, truth, offset, fps);
}

std::map<std::pair<std::string, std::string>, int> sharedFrames(const std::vector<TruthSegment>& named,
                                                                const std::vector<TruthSegment>& truth) {
  std::map<std::pair<std::string, std::string>, int> shared;
  std::size_t n = 0;
  for (const TruthSegment& t : truth) {
    while (n < named.size() && named[n].end <= t.start) ++n;
    for (std::size_t m = n; m < named.size() && named[m].start < t.end; ++m) {
      const int frames = std::min(t.end, named[m].end) - std::max(t.start, named[m].start);
      if (frames > 0) shared[{named[m].label, t.label}] += frames;
    }
  }
  return shared;
}

NameScores evaluateNames(const std::vector<TruthSegment>& named, const std::vector<TruthSegment>& truth,
                         const std::vector<std::string>& known) {
  NameScores scores;
  const auto isKnown = [&](const std::string& label) {
    return std::find(known.begin(), known.end(), label) != known.end();
  };
  for (const TruthSegment& t : truth) (isKnown(t.label) ? scores.knownFrames : scores.unknownFrames) += t.end - t.start;
  double right = 0, knownRight = 0, unknownRight = 0;
  for (const auto& [pair, frames] : sharedFrames(named, truth)) {
    const auto& [name, label] = pair;
    if (isKnown(label) && name == label) knownRight += frames;
    if (!isKnown(label) && name.empty()) unknownRight += frames;
  }
  right = knownRight + unknownRight;
  const int labelled = scores.knownFrames + scores.unknownFrames;
  scores.accuracy = labelled > 0 ? right / labelled : 1;
  if (scores.knownFrames > 0) scores.knownAccuracy = knownRight / scores.knownFrames;
  if (scores.unknownFrames > 0) scores.unknownAccuracy = unknownRight / scores.unknownFrames;
  return scores;
}

}  // namespace motionseg

// Linking clusters of separate parts (linking.h).
#include "motionseg/segmentation/linking.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

namespace motionseg {
namespace {

// A cluster's variance on a row never counts as less than this (the row's variance over
// everything compared being about 1): a cluster that holds a row still (the trunk upright
// through a walk) would otherwise call a frame a hair off it far away, and a handful of takes
// of one performer say little about how another spreads. Measured: docs/library.md.
constexpr double kVarianceFloor = 0.1;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

int clusterCount(const std::vector<int>& cluster) {
  int count = 0;
  for (int c : cluster) count = std::max(count, c + 1);
  return count;
}

}  // namespace

void Moments::add(const Moments& other) {
  if (other.count <= 0) return;
  if (count <= 0) {
    *this = other;
    return;
  }
  const double total = count + other.count;
  const Eigen::VectorXd joined = (count * mean + other.count * other.mean) / total;
  variance = (count * (variance.array() + (mean - joined).array().square()) +
              other.count * (other.variance.array() + (other.mean - joined).array().square())) /
             total;
  mean = joined;
  count = total;
}

Eigen::MatrixXd unitVarianceRows(Eigen::MatrixXd points) {
  for (Eigen::Index r = 0; r < points.rows(); ++r) {
    const double mean = points.row(r).mean();
    const double deviation = std::sqrt((points.row(r).array() - mean).square().mean());
    if (deviation > 1e-12) points.row(r) /= deviation;
  }
  return points;
}

Moments momentsOfColumns(const Eigen::MatrixXd& points, const std::vector<double>& weights, int start, int end) {
  Moments m;
  const Eigen::Index from = std::max<Eigen::Index>(0, start), to = std::min<Eigen::Index>(points.cols(), end);
  if (to <= from) return m;
  Eigen::ArrayXd w = Eigen::ArrayXd::Ones(to - from);
  if (!weights.empty()) w = Eigen::Map<const Eigen::ArrayXd>(weights.data() + from, to - from);
  m.count = w.sum();
  if (!(m.count > 0)) return Moments{};
  const auto block = points.middleCols(from, to - from).array();
  m.mean = ((block.rowwise() * w.transpose()).rowwise().sum() / m.count).matrix();
  m.variance =
      (((block.colwise() - m.mean.array()).square().rowwise() * w.transpose()).rowwise().sum() / m.count).matrix();
  return m;
}

double momentsDistance(const Moments& a, const Moments& b, double rowsKept) {
  if (a.count <= 0 || b.count <= 0) return kInfinity;
  const Eigen::ArrayXd squaredGap = (a.mean - b.mean).array().square();
  const Eigen::ArrayXd aUnderB = (a.variance.array() + squaredGap) / (b.variance.array() + kVarianceFloor);
  const Eigen::ArrayXd bUnderA = (b.variance.array() + squaredGap) / (a.variance.array() + kVarianceFloor);
  Eigen::ArrayXd perRow = (aUnderB + bUnderA) / 2;
  const Eigen::Index kept =
      std::clamp<Eigen::Index>(Eigen::Index(std::lround(rowsKept * double(perRow.size()))), 1, perRow.size());
  if (kept == perRow.size()) return std::sqrt(perRow.mean());
  // Sorted whole, so that the sum runs in one order on every standard library (native = WASM).
  std::sort(perRow.data(), perRow.data() + perRow.size());
  return std::sqrt(perRow.head(kept).mean());
}

double bestSeparation(std::vector<SeparationSample> samples) {
  double ownTotal = 0, otherTotal = 0;
  for (const SeparationSample& s : samples) (s.own ? ownTotal : otherTotal) += s.weight;
  std::sort(samples.begin(), samples.end(), [](const SeparationSample& a, const SeparationSample& b) {
    return a.value < b.value || (a.value == b.value && a.own > b.own);
  });
  if (ownTotal == 0 && otherTotal == 0) return kInfinity;
  if (otherTotal == 0) return std::nextafter(samples.back().value, kInfinity);
  if (ownTotal == 0) return samples.front().value / 2;
  // The threshold after sample i rejects the own samples after it and accepts the other samples
  // up to it; before every sample it rejects every own one.
  double ownAfter = 1.0, otherBefore = 0.0, fewest = 1.0;
  std::size_t bestAfter = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (samples[i].own)
      ownAfter -= samples[i].weight / ownTotal;
    else
      otherBefore += samples[i].weight / otherTotal;
    if (ownAfter + otherBefore < fewest - 1e-12) fewest = ownAfter + otherBefore, bestAfter = i + 1;
  }
  if (bestAfter == 0) return samples.front().value / 2;
  if (bestAfter == samples.size()) return std::nextafter(samples.back().value, kInfinity);
  const double below = samples[bestAfter - 1].value, above = samples[bestAfter].value;
  return below > 0 ? std::sqrt(below * above) : above / 2;
}

double separatingThreshold(const std::vector<Moments>& segments, const std::vector<int>& cluster,
                           const std::vector<std::vector<int>>& comparedWith) {
  if (segments.size() != cluster.size() || segments.size() != comparedWith.size())
    throw std::invalid_argument("separatingThreshold: one cluster and comparison list per segment");
  const int clusters = clusterCount(cluster);
  std::vector<Moments> models(static_cast<std::size_t>(clusters));
  std::vector<int> members(static_cast<std::size_t>(clusters), 0);
  for (std::size_t s = 0; s < segments.size(); ++s) {
    models[std::size_t(cluster[s])].add(segments[s]);
    ++members[std::size_t(cluster[s])];
  }
  std::vector<SeparationSample> samples;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const int own = cluster[s];
    if (members[std::size_t(own)] >= 2) {
      Moments rest;
      for (std::size_t t = 0; t < segments.size(); ++t)
        if (t != s && cluster[t] == own) rest.add(segments[t]);
      samples.push_back({momentsDistance(segments[s], rest), segments[s].count, true});
    }
    double nearest = kInfinity;
    for (int c : comparedWith[s])
      if (c != own) nearest = std::min(nearest, momentsDistance(segments[s], models[std::size_t(c)]));
    if (std::isfinite(nearest)) samples.push_back({nearest, segments[s].count, false});
  }
  return bestSeparation(std::move(samples));
}

std::vector<int> linkClusters(const std::vector<Moments>& segments, std::vector<int> cluster,
                              const std::vector<int>& part, double threshold, int targetClusters) {
  if (segments.size() != cluster.size() || segments.size() != part.size())
    throw std::invalid_argument("linkClusters: one cluster and part per segment");
  const int clusters = clusterCount(cluster);
  std::vector<Moments> model(static_cast<std::size_t>(clusters));
  std::vector<std::set<int>> parts(static_cast<std::size_t>(clusters));
  for (std::size_t s = 0; s < cluster.size(); ++s) {
    model[std::size_t(cluster[s])].add(segments[s]);
    parts[std::size_t(cluster[s])].insert(part[s]);
  }
  std::vector<char> alive(static_cast<std::size_t>(clusters), 0);
  int aliveCount = 0;
  for (int c = 0; c < clusters; ++c) aliveCount += alive[std::size_t(c)] = model[std::size_t(c)].count > 0;
  // Every pair's distance, kept up to date as clusters join: the row of the joined one only.
  std::vector<double> cost(std::size_t(clusters) * std::size_t(clusters), kInfinity);
  auto at = [&](int a, int b) -> double& { return cost[std::size_t(a) * std::size_t(clusters) + std::size_t(b)]; };
  for (int a = 0; a < clusters; ++a)
    for (int b = a + 1; b < clusters; ++b)
      if (alive[std::size_t(a)] && alive[std::size_t(b)])
        at(a, b) = at(b, a) = momentsDistance(model[std::size_t(a)], model[std::size_t(b)]);
  const auto shareAPart = [&](int a, int b) {
    const std::set<int>& pa = parts[std::size_t(a)];
    return std::any_of(parts[std::size_t(b)].begin(), parts[std::size_t(b)].end(),
                       [&](int p) { return pa.count(p) > 0; });
  };
  bool withinParts = false;  // a target count, once no pair across parts is left
  std::vector<int> joinedInto(static_cast<std::size_t>(clusters));
  for (int c = 0; c < clusters; ++c) joinedInto[std::size_t(c)] = c;
  for (;;) {
    const bool toTarget = targetClusters > 0 && aliveCount > targetClusters;
    if (targetClusters > 0 && !toTarget) break;
    double best = toTarget ? kInfinity : threshold;
    int bestA = -1, bestB = -1;
    for (int a = 0; a < clusters; ++a) {
      if (!alive[std::size_t(a)]) continue;
      for (int b = a + 1; b < clusters; ++b)
        if (alive[std::size_t(b)] && at(a, b) <= best && (withinParts || !shareAPart(a, b)))
          best = at(a, b), bestA = a, bestB = b;
    }
    if (bestA < 0) {
      if (!toTarget || withinParts) break;
      withinParts = true;
      continue;
    }
    model[std::size_t(bestA)].add(model[std::size_t(bestB)]);
    parts[std::size_t(bestA)].insert(parts[std::size_t(bestB)].begin(), parts[std::size_t(bestB)].end());
    alive[std::size_t(bestB)] = 0;
    --aliveCount;
    joinedInto[std::size_t(bestB)] = bestA;
    for (int c = 0; c < clusters; ++c)
      if (alive[std::size_t(c)] && c != bestA)
        at(bestA, c) = at(c, bestA) = momentsDistance(model[std::size_t(bestA)], model[std::size_t(c)]);
  }
  std::map<int, int> renumber;
  for (int& c : cluster) {
    while (joinedInto[std::size_t(c)] != c) c = joinedInto[std::size_t(c)];
    c = renumber.emplace(c, int(renumber.size())).first->second;
  }
  return cluster;
}

std::vector<int> linkParts(const std::vector<Moments>& segments, const std::vector<int>& cluster,
                           const std::vector<int>& part, int targetClusters, double* threshold) {
  if (segments.size() != cluster.size() || segments.size() != part.size())
    throw std::invalid_argument("linkParts: one cluster and part per segment");
  std::map<int, std::vector<int>> clustersOfPart;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    std::vector<int>& list = clustersOfPart[part[s]];
    if (std::find(list.begin(), list.end(), cluster[s]) == list.end()) list.push_back(cluster[s]);
  }
  std::vector<std::vector<int>> comparedWith;
  for (std::size_t s = 0; s < segments.size(); ++s) comparedWith.push_back(clustersOfPart[part[s]]);
  const double learnt = separatingThreshold(segments, cluster, comparedWith);
  if (threshold) *threshold = learnt;
  return linkClusters(segments, cluster, part, learnt, targetClusters);
}

}  // namespace motionseg

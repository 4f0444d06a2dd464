// The change statistic, see change.h.
#include "motionseg/segmentation/change.h"

#include <algorithm>

#include "model/fixed_order_math.h"
#include "motionseg/segmentation/features.h"

namespace motionseg {
namespace {
constexpr int kMedianFrames = 400;
}

double medianFrameDistance(const Eigen::MatrixXd& features) {
  const int n = int(features.cols());
  if (n < 2) return 1;
  const int stride = std::max(1, n / kMedianFrames);
  std::vector<int> columns;
  for (int j = 0; j < n; j += stride) columns.push_back(j);
  const int m = int(columns.size());
  const FrameDistances distances(features, columns);
  std::vector<double> all;
  std::vector<double> row(static_cast<std::size_t>(m));
  all.reserve(std::size_t(m) * std::size_t(m - 1) / 2);
  for (int i = 0; i + 1 < m; ++i) {
    distances.euclidean(i, i + 1, m, row.data());
    all.insert(all.end(), row.begin(), row.begin() + (m - i - 1));
  }
  // The value at the middle rank is the same whichever way nth_element orders the rest.
  std::nth_element(all.begin(), all.begin() + std::ptrdiff_t(all.size() / 2), all.end());
  const double median = all[all.size() / 2];
  return median > 1e-12 ? median : 1.0;
}

std::vector<double> changeProfile(const Eigen::MatrixXd& features, int window, double sigma,
                                  const std::vector<int>& pieceStarts) {
  const int n = int(features.cols());
  std::vector<double> profile(std::size_t(std::max(0, n)), 0.0);
  if (n < 4 || window < 2 || !(sigma > 0)) return profile;
  // Every pair of columns a window pair holds lies within the band j - i < 2 * window, and each
  // block of pairs is a sum of row ranges: band[i * width + m] = sum of k(x_i, x_j) for j in
  // [i, i + m], so that the profile costs O(window) a column, not O(window^2).
  const int width = 2 * window;
  std::vector<double> band(std::size_t(n) * std::size_t(width), 0.0);
  std::vector<double> squared(static_cast<std::size_t>(width));
  const FrameDistances distances(features);
  const double scale = -1.0 / (2.0 * sigma * sigma);
  for (int i = 0; i < n; ++i) {
    const int last = std::min(n, i + width);
    distances.squared(i, i, last, squared.data());
    double sum = 0;
    for (int j = i; j < last; ++j) {
      sum += detail::fixedExpNormal(std::max(squared[std::size_t(j - i)] * scale, -708.0));
      band[std::size_t(i) * width + std::size_t(j - i)] = sum;
    }
  }
  // sum of k(x_i, x_j) for j in [c, d), i <= c <= d <= i + width.
  const auto rowRange = [&](int i, int c, int d) {
    const double* row = &band[std::size_t(i) * width];
    return d > c ? row[d - 1 - i] - (c > i ? row[c - 1 - i] : 0.0) : 0.0;
  };
  // The mean kernel value within [a, b) (both ends of every pair inside), and between [a, t) and [t, b).
  const auto withinMean = [&](int a, int b) {
    double sum = 0;
    for (int i = a; i < b; ++i) sum += 2 * rowRange(i, i + 1, b) + rowRange(i, i, i + 1);
    return sum / (double(b - a) * double(b - a));
  };
  const auto betweenMean = [&](int a, int t, int b) {
    double sum = 0;
    for (int i = a; i < t; ++i) sum += rowRange(i, t, b);
    return sum / (double(t - a) * double(b - t));
  };
  auto nextPiece = pieceStarts.begin();
  int pieceStart = 0;
  for (int t = 1; t < n; ++t) {
    while (nextPiece != pieceStarts.end() && *nextPiece <= t) pieceStart = *nextPiece++;
    const int pieceEnd = nextPiece != pieceStarts.end() ? *nextPiece : n;
    const int a = t - window, b = t + window;
    // Both windows whole and inside one piece of recording: a splice is not a change of motion.
    if (a < pieceStart || b > pieceEnd) continue;
    profile[std::size_t(t)] = std::max(0.0, withinMean(a, t) + withinMean(t, b) - 2 * betweenMean(a, t, b));
  }
  return profile;
}

double profileQuantile(const std::vector<double>& profile, double q) {
  std::vector<double> defined;
  for (double value : profile)
    if (value > 0) defined.push_back(value);
  if (defined.empty()) return 0;
  const std::size_t rank = std::size_t(std::clamp(q, 0.0, 1.0) * double(defined.size() - 1));
  std::nth_element(defined.begin(), defined.begin() + std::ptrdiff_t(rank), defined.end());
  return defined[rank];
}

}  // namespace motionseg

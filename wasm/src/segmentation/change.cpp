// The change statistic, see change.h.
#include "motionseg/segmentation/change.h"

#include <algorithm>

#include "model/fixed_order_math.h"
#include "motionseg/segmentation/features.h"

namespace motionseg {
namespace {
constexpr int kMedianFrames = 400;
}  // namespace

double frameDistanceQuantile(const Eigen::MatrixXd& features, double q, int maxFrames) {
  const int n = int(features.cols());
  if (n < 2) return 0;
  const int stride = (n + maxFrames - 1) / maxFrames;
  std::vector<int> columns;
  for (int j = 0; j < n; j += stride) columns.push_back(j);
  const int m = int(columns.size());
  if (m < 2) return 0;
  const FrameDistances distances(features, columns);
  std::vector<double> all;
  std::vector<double> row(static_cast<std::size_t>(m));
  all.reserve(std::size_t(m) * std::size_t(m - 1) / 2);
  for (int i = 0; i + 1 < m; ++i) {
    distances.euclidean(i, i + 1, m, row.data());
    all.insert(all.end(), row.begin(), row.begin() + (m - i - 1));
  }
  // The value at a rank is the same whichever way nth_element orders the rest.
  const std::size_t rank = std::min(all.size() - 1, std::size_t(q * double(all.size())));
  std::nth_element(all.begin(), all.begin() + std::ptrdiff_t(rank), all.end());
  return all[rank];
}

double medianFrameDistance(const Eigen::MatrixXd& features) {
  const double median = frameDistanceQuantile(features, 0.5, kMedianFrames);
  return median > 1e-12 ? median : 1.0;
}

namespace {

// The Gaussian kernel between columns within `width` of each other, as running sums along each
// row: row(i)[m] = sum of k(x_i, x_j) for j in [i, i + m], so that every block of pairs the
// change statistic needs is a sum of row ranges, O(window) a column rather than O(window^2).
// The per-row and per-column work is in functions of their own, never inlined: V8 optimises a
// function after a few calls, which it cannot do inside one long call (as aca.cpp's
// advanceTables).
class KernelBand {
 public:
  KernelBand(const Eigen::MatrixXd& features, int width, double sigma)
      : n_(int(features.cols())),
        width_(width),
        scale_(-1.0 / (2.0 * sigma * sigma)),
        distances_(features),
        sums_(std::size_t(n_) * std::size_t(width), 0.0),
        squared_(static_cast<std::size_t>(width)) {
    for (int i = 0; i < n_; ++i) fillRow(i);
  }

  // Squared MMD between [a, t) and [t, b), both within `width` columns of each other.
  __attribute__((noinline)) double change(int a, int t, int b) const {
    return std::max(0.0, withinMean(a, t) + withinMean(t, b) - 2 * betweenMean(a, t, b));
  }

 private:
  __attribute__((noinline)) void fillRow(int i) {
    const int last = std::min(n_, i + width_);
    distances_.squared(i, i, last, squared_.data());
    double* row = &sums_[std::size_t(i) * width_];
    double sum = 0;
    for (int j = i; j < last; ++j) {
      sum += detail::fixedExpNormal(std::max(squared_[std::size_t(j - i)] * scale_, -708.0));
      row[j - i] = sum;
    }
  }
  // sum of k(x_i, x_j) for j in [c, d), i <= c <= d <= i + width.
  double rowRange(int i, int c, int d) const {
    const double* row = &sums_[std::size_t(i) * width_];
    return d > c ? row[d - 1 - i] - (c > i ? row[c - 1 - i] : 0.0) : 0.0;
  }
  // The mean kernel value over the pairs within [a, b), and between [a, t) and [t, b).
  double withinMean(int a, int b) const {
    double sum = 0;
    for (int i = a; i < b; ++i) sum += 2 * rowRange(i, i + 1, b) + rowRange(i, i, i + 1);
    return sum / (double(b - a) * double(b - a));
  }
  double betweenMean(int a, int t, int b) const {
    double sum = 0;
    for (int i = a; i < t; ++i) sum += rowRange(i, t, b);
    return sum / (double(t - a) * double(b - t));
  }

  int n_, width_;
  double scale_;
  FrameDistances distances_;
  std::vector<double> sums_, squared_;
};

}  // namespace

std::vector<double> changeProfile(const Eigen::MatrixXd& features, int window, double sigma,
                                  const std::vector<int>& pieceStarts) {
  const int n = int(features.cols());
  std::vector<double> profile(std::size_t(std::max(0, n)), 0.0);
  if (n < 4 || window < 2 || !(sigma > 0)) return profile;
  // Every pair of columns a window pair holds lies within 2 * window of each other.
  const KernelBand band(features, 2 * window, sigma);
  auto nextPiece = pieceStarts.begin();
  int pieceStart = 0;
  for (int t = 1; t < n; ++t) {
    while (nextPiece != pieceStarts.end() && *nextPiece <= t) pieceStart = *nextPiece++;
    const int pieceEnd = nextPiece != pieceStarts.end() ? *nextPiece : n;
    const int a = t - window, b = t + window;
    // Both windows whole and inside one piece of recording: a splice is not a change of motion.
    if (a < pieceStart || b > pieceEnd) continue;
    profile[std::size_t(t)] = band.change(a, t, b);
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

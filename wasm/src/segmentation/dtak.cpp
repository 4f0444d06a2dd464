// Gaussian frame kernel (Eq. 9) and the dynamic time alignment kernel (Eqs. 12-13).
#include "motionseg/segmentation/dtak.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "model/fixed_order_math.h"
#include "motionseg/error.h"
#include "motionseg/segmentation/features.h"

namespace motionseg {

namespace {

void checkKernelInput(const Eigen::MatrixXd& features, double sigma) {
  if (!(sigma > 0) || !std::isfinite(sigma))
    throw std::invalid_argument("gaussianKernel: sigma must be positive and finite");
  if (!features.allFinite()) throw std::invalid_argument("gaussianKernel: features are not finite");
}

}  // namespace

FrameKernel gaussianKernel(const Eigen::MatrixXd& features, double sigma) {
  checkKernelInput(features, sigma);
  if (features.cols() > kMaxKernelFrames)
    throw InputError("motion", 0,
                     "too many reduced frames for the frame kernel: " + std::to_string(features.cols()) + " (at most " +
                         std::to_string(kMaxKernelFrames) + ")");
  FrameKernel kernel;
  kernel.n = int(features.cols());
  const int n = kernel.n;
  kernel.values.assign(std::size_t(n) * n, 0.0f);
  const double scale = -1.0 / (2.0 * sigma * sigma);
  const FrameDistances distances(features);
  std::vector<double> squared(n);
  for (int i = 0; i < n; ++i) {
    kernel.values[std::size_t(i) * n + i] = 1.0f;
    if (i + 1 == n) break;
    const int count = n - i - 1;
    distances.squared(i, i + 1, n, squared.data());
    // Row i to the right of the diagonal, contiguous so the exps vectorise (the clamp in a loop
    // of its own: GCC vectorises neither when they share one), then mirrored. Below -708 the
    // float is 0 either way (exp(-104) already rounds to 0 as a float).
    for (int j = 0; j < count; ++j) squared[j] = std::max(squared[j] * scale, -708.0);
    float* right = &kernel.values[std::size_t(i) * n + i + 1];
    for (int j = 0; j < count; ++j) right[j] = float(detail::fixedExpNormal(squared[j]));
    for (int j = 0; j < count; ++j) kernel.values[std::size_t(i + 1 + j) * n + i] = right[j];
  }
  return kernel;
}

// out[t * columns + j] = k(y_t, x_j) for `count` frames y_t (points[r * pointStride + t] is
// feature r of y_t) and `columns` frames x_j (features[r * stride + j]), all in float: the
// squared distances, features summed in order 0..d-1 in a register per 8 frames x_j, then
// fixedExpFloat. The columns are taken in blocks whose features stay in L1 while every y_t
// passes over them. A frame against itself gives exactly 1 (a squared distance of 0, and
// fixedExpFloat(-0) = 1). Exact IEEE operations only (contraction is off), so the AVX2 clone,
// the baseline and WebAssembly give the same bits.
typedef float EightFloats __attribute__((vector_size(32), aligned(alignof(float))));
#if defined(__x86_64__) && defined(__GNUC__) && defined(__linux__)
__attribute__((target_clones("avx2", "default")))
#endif
void gaussianRows(const float* points, std::size_t pointStride, int count, const float* features, std::size_t stride,
                  int rows, int columns, float scale, float* out) {
  constexpr int kBlock = 128;
  for (int first = 0; first < columns; first += kBlock) {
    const int last = std::min(columns, first + kBlock);
    for (int t = 0; t < count; ++t) {
      const float* a = points + t;  // feature r at a[r * pointStride]
      float* sum = out + std::size_t(t) * columns;
      int j = first;
      for (; j + 8 <= last; j += 8) {
        EightFloats total = {};
        for (int r = 0; r < rows; ++r) {
          EightFloats b;
          __builtin_memcpy(&b, features + std::size_t(r) * stride + j, sizeof b);
          const EightFloats diff = a[r * pointStride] - b;
          total += diff * diff;
        }
        __builtin_memcpy(sum + j, &total, sizeof total);
      }
      for (; j < last; ++j) {
        float total = 0;
        for (int r = 0; r < rows; ++r) {
          const float diff = a[r * pointStride] - features[std::size_t(r) * stride + j];
          total += diff * diff;
        }
        sum[j] = total;
      }
    }
  }
  for (int t = 0; t < count; ++t) {
    float* row = out + std::size_t(t) * columns;
    for (int j = 0; j < columns; ++j) row[j] = std::max(row[j] * scale, -87.0f);
    for (int j = 0; j < columns; ++j) row[j] = detail::fixedExpFloat(row[j]);
  }
}

// Frames' features in float, feature-major, so gaussianRows takes many frames per SIMD
// instruction (twice as many as in double).
class FloatFrames {
 public:
  explicit FloatFrames(const Eigen::MatrixXd& features)
      : rows_(int(features.rows())), frames_(int(features.cols())), values_(std::size_t(rows_) * frames_) {
    for (int r = 0; r < rows_; ++r)
      for (int j = 0; j < frames_; ++j) values_[std::size_t(r) * frames_ + j] = float(features(r, j));
  }
  // The frames[j] of `all`.
  FloatFrames(const FloatFrames& all, const std::vector<int>& frames)
      : rows_(all.rows_), frames_(int(frames.size())), values_(std::size_t(rows_) * frames_) {
    for (int r = 0; r < rows_; ++r)
      for (int j = 0; j < frames_; ++j)
        values_[std::size_t(r) * frames_ + j] = all.values_[std::size_t(r) * all.frames_ + frames[j]];
  }
  // out[t * count + j] = k(y_t, x_{first + j}) for j < count, y_t being frame i + t of `from`,
  // t < points.
  void kernelRows(const FloatFrames& from, int i, int points, int first, int count, float scale, float* out) const {
    gaussianRows(from.values_.data() + i, from.frames_, points, values_.data() + first, frames_, rows_, count, scale,
                 out);
  }

 private:
  int rows_, frames_;
  std::vector<float> values_;
};

struct FrameKernel::OnDemand {
  FloatFrames all;  // every reduced frame
  float scale;      // -1 / (2 sigma^2)
};

FrameKernel onDemandGaussianKernel(const Eigen::MatrixXd& features, double sigma) {
  checkKernelInput(features, sigma);
  FrameKernel kernel;
  kernel.n = int(features.cols());
  if (kernel.n > 0)
    kernel.lazy = std::make_shared<const FrameKernel::OnDemand>(
        FrameKernel::OnDemand{FloatFrames(features), float(-1.0 / (2.0 * sigma * sigma))});
  return kernel;
}

float FrameKernel::operator()(int i, int j) const {
  if (!lazy) return values[std::size_t(i) * n + j];
  float value;
  lazy->all.kernelRows(lazy->all, i, 1, j, 1, lazy->scale, &value);
  return value;
}

const float* FrameKernel::row(int x, int first, int last, std::vector<float>& scratch) const {
  if (!lazy) return &values[std::size_t(x) * n + first];
  scratch.resize(last - first);
  lazy->all.kernelRows(lazy->all, x, 1, first, last - first, lazy->scale, scratch.data());
  return scratch.data();
}

struct KernelColumns::Chosen {
  FloatFrames frames;
};

KernelColumns::KernelColumns(const FrameKernel& kernel, std::vector<int> frames)
    : kernel_(kernel), frames_(std::move(frames)) {
  if (kernel_.lazy) chosen_ = std::make_shared<const Chosen>(Chosen{FloatFrames(kernel_.lazy->all, frames_)});
}

void KernelColumns::rows(int x, int count, float* out) const {
  const int columns = size();
  if (!chosen_) {
    for (int t = 0; t < count; ++t) {
      const float* values = &kernel_.values[std::size_t(x + t) * kernel_.n];
      for (int j = 0; j < columns; ++j) out[std::size_t(t) * columns + j] = values[frames_[j]];
    }
    return;
  }
  chosen_->frames.kernelRows(kernel_.lazy->all, x, count, 0, columns, kernel_.lazy->scale, out);
}

double dtak(const Eigen::MatrixXd& crossKernel) {
  const int nx = int(crossKernel.rows()), ny = int(crossKernel.cols());
  if (nx == 0 || ny == 0) return 0.0;
  // One row of U at a time: row i needs only row i-1.
  std::vector<double> row(ny);
  for (int i = 0; i < nx; ++i) {
    double left = 0, diagonal = 0;
    for (int j = 0; j < ny; ++j) {
      double k = crossKernel(i, j);
      double up = row[j];
      double value;
      if (i == 0 && j == 0)
        value = 2 * k;
      else if (i == 0)
        value = left + k;
      else if (j == 0)
        value = up + k;
      else
        value = std::max({up + k, diagonal + 2 * k, left + k});
      diagonal = up;
      row[j] = left = value;
    }
  }
  return row[ny - 1] / (nx + ny);
}

double segmentDtak(const FrameKernel& kernel, const std::vector<double>& weights, int xStart, int xEnd, int yStart,
                   int yEnd) {
  if (xStart < 0 || yStart < 0 || xEnd > kernel.n || yEnd > kernel.n || xStart > xEnd || yStart > yEnd)
    throw std::invalid_argument("segmentDtak: segment outside the kernel");
  if (!weights.empty() && int(weights.size()) != kernel.n)
    throw std::invalid_argument("segmentDtak: one weight per reduced frame expected");
  if (xStart == xEnd || yStart == yEnd) return 0.0;
  auto weight = [&](int frame) { return weights.empty() ? 1.0 : weights[frame]; };
  const int ny = yEnd - yStart;
  std::vector<double> row(ny);
  std::vector<float> scratch;
  double totalWeight = 0;
  for (int y = yStart; y < yEnd; ++y) totalWeight += weight(y);
  for (int x = xStart; x < xEnd; ++x) {
    const double a = weight(x);
    totalWeight += a;
    const float* kernelRow = kernel.row(x, yStart, yEnd, scratch);
    double left = 0, diagonal = 0;
    for (int j = 0; j < ny; ++j) {
      const double k = kernelRow[j], b = weight(yStart + j);
      const double up = row[j];
      double value;
      if (x == xStart && j == 0)
        value = (a + b) * k;
      else if (x == xStart)
        value = left + b * k;
      else if (j == 0)
        value = up + a * k;
      else
        value = std::max({up + a * k, diagonal + (a + b) * k, left + b * k});
      diagonal = up;
      row[j] = left = value;
    }
  }
  return row[ny - 1] / totalWeight;
}

}  // namespace motionseg

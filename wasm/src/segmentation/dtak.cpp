// Gaussian frame kernel (Eq. 9) and the dynamic time alignment kernel (Eqs. 12-13).
#include "motionseg/segmentation/dtak.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/fixed_order_math.h"
#include "motionseg/error.h"
#include "motionseg/segmentation/features.h"

namespace motionseg {

FrameKernel gaussianKernel(const Eigen::MatrixXd& features, double sigma) {
  if (!(sigma > 0) || !std::isfinite(sigma))
    throw std::invalid_argument("gaussianKernel: sigma must be positive and finite");
  if (features.cols() > kMaxKernelFrames)
    throw InputError("motion", 0,
                     "too many reduced frames for the frame kernel: " + std::to_string(features.cols()) + " (at most " +
                         std::to_string(kMaxKernelFrames) + "); increase --downsample");
  if (!features.allFinite()) throw std::invalid_argument("gaussianKernel: features are not finite");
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
    double* sum = squared.data() + i + 1;
    const int count = n - i - 1;
    distances.squared(i, i + 1, n, sum);
    // Row i to the right of the diagonal, contiguous so the exps vectorise (the clamp in a loop
    // of its own: GCC vectorises neither when they share one), then mirrored. Below -708 the
    // float is 0 either way (exp(-104) already rounds to 0 as a float).
    for (int j = 0; j < count; ++j) sum[j] = std::max(sum[j] * scale, -708.0);
    float* right = &kernel.values[std::size_t(i) * n + i + 1];
    for (int j = 0; j < count; ++j) right[j] = float(detail::fixedExpNormal(sum[j]));
    for (int j = 0; j < count; ++j) kernel.values[std::size_t(i + 1 + j) * n + i] = right[j];
  }
  return kernel;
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
  double totalWeight = 0;
  for (int y = yStart; y < yEnd; ++y) totalWeight += weight(y);
  for (int x = xStart; x < xEnd; ++x) {
    const double a = weight(x);
    totalWeight += a;
    const float* kernelRow = &kernel.values[std::size_t(x) * kernel.n];
    double left = 0, diagonal = 0;
    for (int j = 0; j < ny; ++j) {
      const double k = kernelRow[yStart + j], b = weight(yStart + j);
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

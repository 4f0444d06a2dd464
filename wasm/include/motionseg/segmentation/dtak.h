// Frame kernel and Dynamic Time Alignment Kernel (paper Section 7.2, Eqs. 9, 12-13).
// Frame numbers are REDUCED frames (0-based, end exclusive) unless stated otherwise.
#pragma once
#include <Eigen/Core>
#include <memory>
#include <vector>

namespace motionseg {

// Most reduced frames gaussianKernel accepts: the n x n float matrix then takes at most
// 576 MB (12000^2 * 4 bytes), leaving room under the 1 GB budget (and wasm32's 4 GB). The
// pipeline builds it up to 6,000 reduced frames and uses onDemandGaussianKernel past them.
constexpr int kMaxKernelFrames = 12000;

// Gaussian similarity between reduced frames (Eq. 9), symmetric, values in [0, 1], float (to
// halve memory). Either the whole n x n matrix in `values` (gaussianKernel; tests fill it by
// hand), or `values` empty and each value computed when asked (onDemandGaussianKernel, for
// takes too long for the matrix).
struct FrameKernel {
  struct OnDemand;
  int n = 0;
  std::vector<float> values;             // row-major n x n, or empty
  std::shared_ptr<const OnDemand> lazy;  // set when values is empty and n > 0
  float operator()(int i, int j) const;
  // Row x over columns [first, last): a pointer into values, or those values computed into
  // scratch (valid until scratch changes).
  const float* row(int x, int first, int last, std::vector<float>& scratch) const;
};

// A fixed set of frames whose kernel values against other frames are wanted together, as ACA
// wants them against its centres' member frames: O(frames) per row either way. The kernel must
// outlive it.
class KernelColumns {
 public:
  KernelColumns(const FrameKernel& kernel, std::vector<int> frames);
  int size() const { return int(frames_.size()); }
  int frame(int j) const { return frames_[j]; }
  // out[t * size() + j] = kernel(x + t, frame(j)) for t < count and every j: count rows at once
  // (on demand, each frame's features are then read once for all of them).
  void rows(int x, int count, float* out) const;

 private:
  struct Chosen;
  const FrameKernel& kernel_;
  std::vector<int> frames_;
  std::shared_ptr<const Chosen> chosen_;  // the frames' features, when computed on demand
};

// features: one column per reduced frame. sigma: the Gaussian bandwidth in feature units
// (> 0): k_ij = exp(-|x_i - x_j|^2 / (2 sigma^2)), k_ii = 1. Pairwise distances are summed
// in a fixed order, so native and WASM builds give the same bits. Throws InputError("motion",
// 0, ...) when there are more than kMaxKernelFrames columns, std::invalid_argument when
// sigma <= 0 or a feature is not finite.
FrameKernel gaussianKernel(const Eigen::MatrixXd& features, double sigma);

// The same kernel kept as the features (O(n d) memory, no frame limit), each value computed
// when asked, in O(d), all in float (twice the SIMD width of double; the values agree with
// gaussianKernel's to ~1e-6), the same bits natively and in WebAssembly. Same
// invalid_argument cases.
FrameKernel onDemandGaussianKernel(const Eigen::MatrixXd& features, double sigma);

// DTAK of two sequences given their cross kernel k (rows: X frames, columns: Y frames):
// u_11 = 2 k_11, u_ij = max(u_{i-1,j} + k_ij, u_{i-1,j-1} + 2 k_ij, u_{i,j-1} + k_ij),
// tau = u_{nx,ny} / (nx + ny). An empty side gives 0.
double dtak(const Eigen::MatrixXd& crossKernel);

// DTAK between segments [xStart, xEnd) and [yStart, yEnd) of one reduced sequence.
// weights (may be empty = all 1; else one positive value per reduced frame): how many
// original-rate samples each reduced frame stands for. Weighted recursion, with a = w(x_i)
// and b = w(y_j):
//   u_ij = max(u_{i-1,j} + a k_ij, u_{i-1,j-1} + (a + b) k_ij, u_{i,j-1} + b k_ij),
//   u_11 = (a + b) k_11, tau = u_{nx,ny} / (sum of x weights + sum of y weights).
// A step is weighted by the frames it advances over, so tau is the weighted mean of k along
// the best path, in [0, 1], and equals Eqs. 12-13 when every weight is 1.
double segmentDtak(const FrameKernel& kernel, const std::vector<double>& weights, int xStart, int xEnd, int yStart,
                   int yEnd);

}  // namespace motionseg

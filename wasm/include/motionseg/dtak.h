// Frame kernel and Dynamic Time Alignment Kernel (paper Section 7.2, Eqs. 9, 12-13).
#pragma once
#include <Eigen/Core>
#include <vector>

namespace motionseg {

// Gaussian similarity between reduced frames (Eq. 9), symmetric, values in [0, 1].
// Stored as float (n x n, row-major) to halve memory; computed in double.
struct FrameKernel {
  int n = 0;
  std::vector<float> values;
  float operator()(int i, int j) const { return values[std::size_t(i) * n + j]; }
};

// features: one column per reduced frame. sigma: the Gaussian bandwidth in feature units.
FrameKernel gaussianKernel(const Eigen::MatrixXd& features, double sigma);

// DTAK of two sequences given their cross kernel k (rows: X frames, columns: Y frames):
// u_11 = 2 k_11, u_ij = max(u_{i-1,j} + k_ij, u_{i-1,j-1} + 2 k_ij, u_{i,j-1} + k_ij),
// tau = u_{nx,ny} / (nx + ny).
double dtak(const Eigen::MatrixXd& crossKernel);

// DTAK between segments [xStart, xEnd) and [yStart, yEnd) of one reduced sequence.
// weights (may be empty = all 1): how many original-rate samples each reduced frame stands for.
double segmentDtak(const FrameKernel& kernel, const std::vector<double>& weights, int xStart,
                   int xEnd, int yStart, int yEnd);

}  // namespace motionseg

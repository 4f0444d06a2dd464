// Hungarian method on a square cost matrix padded from the rectangular gains: padding cells
// cost the same as a zero gain, so an unmatched row or column simply gains nothing.
#include "evaluation/hungarian.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace motionseg {

std::vector<int> maximumAssignment(const std::vector<double>& gain, int rows, int cols) {
  if (rows < 0 || cols < 0 || gain.size() != std::size_t(rows) * std::size_t(cols))
    throw std::invalid_argument("maximumAssignment: gain matrix size does not match rows x cols");
  const int n = std::max(rows, cols);
  if (n == 0) return {};
  double maxGain = 0;
  for (double g : gain) maxGain = std::max(maxGain, g);
  // Minimise cost = maxGain - gain (>= 0); padding costs maxGain, i.e. gain 0.
  auto cost = [&](int r, int c) {
    return (r < rows && c < cols) ? maxGain - gain[std::size_t(r) * cols + c] : maxGain;
  };
  const double inf = std::numeric_limits<double>::infinity();
  // 1-based arrays with column 0 as the virtual start, as in the classic O(n^3) formulation:
  // u/v are the row/column potentials, match[c] the row holding column c.
  std::vector<double> u(n + 1, 0), v(n + 1, 0), minSlack(n + 1);
  std::vector<int> match(n + 1, 0), way(n + 1, 0);
  std::vector<char> used(n + 1);
  for (int r = 1; r <= n; ++r) {
    match[0] = r;
    int column = 0;
    std::fill(minSlack.begin(), minSlack.end(), inf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[column] = 1;
      int row = match[column], next = 0;
      double delta = inf;
      for (int c = 1; c <= n; ++c) {
        if (used[c]) continue;
        double slack = cost(row - 1, c - 1) - u[row] - v[c];
        if (slack < minSlack[c]) {
          minSlack[c] = slack;
          way[c] = column;
        }
        if (minSlack[c] < delta) {
          delta = minSlack[c];
          next = c;
        }
      }
      for (int c = 0; c <= n; ++c) {
        if (used[c]) {
          u[match[c]] += delta;
          v[c] -= delta;
        } else {
          minSlack[c] -= delta;
        }
      }
      column = next;
    } while (match[column] != 0);
    do {
      int previous = way[column];
      match[column] = match[previous];
      column = previous;
    } while (column != 0);
  }
  std::vector<int> assignment(rows, -1);
  for (int c = 1; c <= n; ++c)
    if (match[c] >= 1 && match[c] <= rows && c <= cols) assignment[match[c] - 1] = c - 1;
  return assignment;
}

}  // namespace motionseg

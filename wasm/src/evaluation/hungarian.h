// Optimal one-to-one assignment (Hungarian method, Kuhn-Munkres with potentials), internal.
#pragma once
#include <vector>

namespace motionseg {

// Rectangular rows x cols matrix of gains, row-major. Returns, per row, the column assigned
// to it (-1 when rows > cols and the row is left out) so that the total gain is maximal; with
// rows <= cols every row gets a distinct column, otherwise every column gets a distinct row.
// O(max(rows, cols)^3). Deterministic: the same input always gives the same assignment.
std::vector<int> maximumAssignment(const std::vector<double>& gain, int rows, int cols);

}  // namespace motionseg

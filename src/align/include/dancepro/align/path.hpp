// DTW paths and the views of them that later stages use (DESIGN §5.5, §6.2).
//
// A path of a rows × cols cost matrix runs from (0, 0) to (rows − 1, cols − 1) in steps (1, 1),
// (0, 1) and (1, 0): it is monotone and continuous, visits every row and every column, and has
// between max(rows, cols) and rows + cols − 1 cells. Rows are motion frames, columns music frames.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace dancepro::align {

struct PathStep {
  std::int64_t row = 0;  // motion frame i
  std::int64_t col = 0;  // music frame j

  friend bool operator==(const PathStep&, const PathStep&) = default;
};
using Path = std::vector<PathStep>;

// Throws dancepro::Error unless `path` is a DTW path of a rows × cols matrix (see above).
void check_path(const Path& path, std::int64_t rows, std::int64_t cols);

// The path as a rows × cols float32 matrix (row-major), the form the enhancement network takes.
enum class PathMatrix {
  Indicator,         // P[i, j] = 1 on the path, else 0
  ColumnNormalised,  // W[:, j] = P[:, j] / Σ_i P[i, j] (the authors' cal_new_correlation): every
                     // music frame averages the motion frames matched to it; columns sum to 1
};
using PathMatrixF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// W's entries are 1.0f / count in float32, as the CUDA kernel writes them. Checks the path.
PathMatrixF path_matrix(const Path& path, std::int64_t rows, std::int64_t cols,
                        PathMatrix kind = PathMatrix::ColumnNormalised);

// m̂(j) = mean{ i : (i, j) on the path } for j = 0 … cols − 1: the predicted motion frame of each
// music frame for TimeError (DESIGN §6.2); the same reduction as the column-normalised matrix.
// Checks the path.
std::vector<double> mean_row_per_column(const Path& path, std::int64_t rows, std::int64_t cols);

}  // namespace dancepro::align

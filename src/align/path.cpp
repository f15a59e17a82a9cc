#include "dancepro/align/path.hpp"

#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::align {
namespace {

std::string cell(const PathStep& step) {
  return "(" + std::to_string(step.row) + ", " + std::to_string(step.col) + ")";
}

// The path's rows in column j are the contiguous range [first, first + count); a monotone path
// meets each column in one run, which is what makes these two numbers enough.
struct ColumnRun {
  std::int64_t first = 0;
  std::int64_t count = 0;
};

std::vector<ColumnRun> column_runs(const Path& path, std::int64_t cols) {
  std::vector<ColumnRun> runs(static_cast<std::size_t>(cols));
  for (const PathStep& step : path) {
    ColumnRun& run = runs[static_cast<std::size_t>(step.col)];
    if (run.count == 0) run.first = step.row;
    ++run.count;
  }
  return runs;
}

}  // namespace

void check_path(const Path& path, std::int64_t rows, std::int64_t cols) {
  if (rows < 1 || cols < 1)
    throw Error("a path needs a matrix of at least 1 x 1, got " + std::to_string(rows) + " x " +
                std::to_string(cols));
  if (path.empty()) throw Error("empty path");
  if (path.front() != PathStep{0, 0})
    throw Error("path starts at " + cell(path.front()) + ", not (0, 0)");
  if (path.back() != PathStep{rows - 1, cols - 1})
    throw Error("path ends at " + cell(path.back()) + ", not " + cell({rows - 1, cols - 1}) +
                " (the matrix is " + std::to_string(rows) + " x " + std::to_string(cols) + ")");
  for (std::size_t k = 1; k < path.size(); ++k) {
    const std::int64_t di = path[k].row - path[k - 1].row;
    const std::int64_t dj = path[k].col - path[k - 1].col;
    if (di < 0 || dj < 0 || di > 1 || dj > 1 || di + dj == 0)
      throw Error("path step " + std::to_string(k) + " goes from " + cell(path[k - 1]) + " to " +
                  cell(path[k]) + ": steps must be (1, 1), (0, 1) or (1, 0)");
  }
}

PathMatrixF path_matrix(const Path& path, std::int64_t rows, std::int64_t cols, PathMatrix kind) {
  check_path(path, rows, cols);
  PathMatrixF matrix = PathMatrixF::Zero(rows, cols);
  const std::vector<ColumnRun> runs = column_runs(path, cols);
  for (const PathStep& step : path) {
    const auto count = runs[static_cast<std::size_t>(step.col)].count;
    matrix(step.row, step.col) =
        kind == PathMatrix::Indicator ? 1.0f : 1.0f / static_cast<float>(count);
  }
  return matrix;
}

std::vector<double> mean_row_per_column(const Path& path, std::int64_t rows, std::int64_t cols) {
  check_path(path, rows, cols);
  std::vector<double> mean(static_cast<std::size_t>(cols));
  const std::vector<ColumnRun> runs = column_runs(path, cols);
  for (std::size_t j = 0; j < mean.size(); ++j) {
    // Rows first … first + count − 1: their mean is the midpoint (exact in double).
    mean[j] = static_cast<double>(runs[j].first) + 0.5 * static_cast<double>(runs[j].count - 1);
  }
  return mean;
}

}  // namespace dancepro::align

#include "dancepro/align/best_match.hpp"

#include <cmath>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::align {
namespace {

template <class T>
std::vector<std::int64_t> best_rows(CostView<T> cost) {
  if (cost.rows() < 1 || cost.cols() < 1)
    throw Error("best_row_per_column: empty cost matrix (" + std::to_string(cost.rows()) + " x " +
                std::to_string(cost.cols()) + ")");
  // Row by row, so the row-major matrix is read in order; `best` keeps the first minimum.
  std::vector<std::int64_t> best(static_cast<std::size_t>(cost.cols()), 0);
  std::vector<T> best_cost(best.size());
  for (std::int64_t i = 0; i < cost.rows(); ++i) {
    for (std::int64_t j = 0; j < cost.cols(); ++j) {
      const T c = cost(i, j);
      if (!std::isfinite(c))
        throw Error("best_row_per_column: cost[" + std::to_string(i) + ", " + std::to_string(j) +
                    "] is " + std::to_string(c) + ": costs must be finite");
      const auto k = static_cast<std::size_t>(j);
      if (i == 0 || c < best_cost[k]) {
        best_cost[k] = c;
        best[k] = i;
      }
    }
  }
  return best;
}

}  // namespace

std::vector<std::int64_t> best_row_per_column(CostView<double> cost) { return best_rows(cost); }
std::vector<std::int64_t> best_row_per_column(CostView<float> cost) { return best_rows(cost); }

}  // namespace dancepro::align

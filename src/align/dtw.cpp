#include "dancepro/align/dtw.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "dancepro/io/error.hpp"
#include "dtw_kernels.hpp"
#include "strip_backpointers.hpp"

namespace dancepro::align {
namespace {

std::string shape_text(std::int64_t rows, std::int64_t cols) {
  return std::to_string(rows) + " x " + std::to_string(cols);
}

// The band to run with: the caller's, checked, its radii clamped to the matrix (beyond it they
// change nothing), or the full matrix.
Band resolve_band(const std::optional<Band>& band, std::int64_t rows, std::int64_t cols) {
  if (rows < 1 || cols < 1) throw Error("dtw: empty cost matrix (" + shape_text(rows, cols) + ")");
  if (!band) return full_band(rows, cols);
  check_band(*band, rows, cols);
  return {std::min(band->below, rows - 1), std::min(band->above, cols - 1)};
}

// Only called once a kernel has found a bad cost, to say where it is.
template <class Cost>
[[noreturn]] void throw_non_finite(const detail::CostRows<Cost>& cost, const Band& band) {
  for (std::int64_t i = 0; i < cost.rows; ++i) {
    const ColumnRange range = allowed_columns(band, i, cost.cols);
    for (std::int64_t j = range.first; j <= range.last; ++j) {
      if (!std::isfinite(cost(i, j)))
        throw Error("dtw: cost[" + std::to_string(i) + ", " + std::to_string(j) +
                    "] is " + std::to_string(cost(i, j)) + ": costs must be finite");
    }
  }
  throw std::logic_error("dtw: a kernel reported a non-finite cost that is not there");
}

// D[rows − 1, cols − 1] is the sum of C along the path, added start → end in the accumulation
// type: exactly the additions the recurrence made to reach the end cell, so it is bit-identical.
template <class Accumulator, class Cost>
double path_cost(const detail::CostRows<Cost>& cost, const Path& path) {
  Accumulator total = 0;
  for (const PathStep& step : path) total += static_cast<Accumulator>(cost(step.row, step.col));
  return static_cast<double>(total);
}

template <class Cost>
DtwResult run_dtw(CostView<Cost> view, const DtwOptions& options) {
  const Band band = resolve_band(options.band, view.rows(), view.cols());
  const detail::CostRows<Cost> cost{view.data(), view.outerStride(), view.rows(), view.cols()};
  const bool float64 = options.accumulation == Accumulation::Float64;

  DtwKernel kernel = options.kernel;
  if (kernel == DtwKernel::Automatic)
    kernel = float64 && detail::cpu_has_avx2() ? DtwKernel::Avx2 : DtwKernel::Portable;
  if (kernel == DtwKernel::Avx2 && !float64)
    throw Error("dtw: the AVX2 kernel accumulates in float64 only; use the portable kernel");
  if (kernel == DtwKernel::Avx2 && !detail::cpu_has_avx2())
    throw Error("dtw: this CPU has no AVX2/FMA for the AVX2 kernel");

  detail::StripBackpointers backpointers(cost.rows, cost.cols, band);
  bool finite = false;
  if (kernel == DtwKernel::Avx2)
    finite = detail::run_avx2_kernel(cost, backpointers);
  else if (float64)
    finite = detail::run_portable_kernel<Cost, double>(cost, backpointers);
  else
    finite = detail::run_portable_kernel<Cost, float>(cost, backpointers);
  if (!finite) throw_non_finite(cost, band);

  // Every cost is finite, so a chain that leaves the allowed cells, or a non-finite sum along
  // the path, means the accumulation overflowed (strip_backpointers.hpp).
  const char* type = float64 ? "float64" : "float32";
  std::optional<Path> path = backpointers.backtrack();
  if (!path)
    throw Error(std::string("dtw: the accumulated cost overflows ") + type +
                " (the costs are too large to add along a path; scale them down)");
  DtwResult result;
  result.path = std::move(*path);
  result.total_cost = float64 ? path_cost<double>(cost, result.path)
                              : path_cost<float>(cost, result.path);
  if (!std::isfinite(result.total_cost))
    throw Error(std::string("dtw: the accumulated cost overflows ") + type + " (" +
                std::to_string(result.total_cost) + "; the costs are too large to add along a path)");
  return result;
}

}  // namespace

DtwResult dtw(CostView<double> cost, const DtwOptions& options) { return run_dtw(cost, options); }

DtwResult dtw(CostView<float> cost, const DtwOptions& options) { return run_dtw(cost, options); }

bool avx2_kernel_available() { return detail::cpu_has_avx2(); }

std::size_t dtw_working_bytes(std::int64_t rows, std::int64_t cols,
                              const std::optional<Band>& band) {
  const Band resolved = resolve_band(band, rows, cols);
  // Backpointers, plus the kernels' rows of D (the portable kernel's two float64 rows are the
  // larger).
  return detail::StripBackpointers::bytes_for(rows, cols, resolved) +
         2 * (static_cast<std::size_t>(cols) + 2) * sizeof(double);
}

}  // namespace dancepro::align

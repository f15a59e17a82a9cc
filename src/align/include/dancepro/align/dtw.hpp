// Exact dynamic time warping on the CPU with the authors' step rule and tie-breaking
// (DESIGN §5.5; `DTWNet.dtw_path`; golden README "dtw/").
//
// For a rows × cols cost C (rows = motion frames i, columns = music frames j):
//   D[0, 0] = C[0, 0];  D[i, 0] = D[i−1, 0] + C[i, 0];  D[0, j] = D[0, j−1] + C[0, j];
//   D[i, j] = m + C[i, j],  m = min(D[i−1, j−1], D[i, j−1], D[i−1, j]),
// with unit weights (a diagonal step adds one C term, so diagonals are favoured) and no
// normalisation. The predecessor of (i, j) is the first of (i−1, j−1), (i, j−1), (i−1, j) whose D
// equals m exactly — diagonal, then "same motion frame, previous music frame", then vertical.
// (librosa compares after adding C[i, j] and so differs only where that sum rounds two different
// predecessors to one value; golden case fp_rounding_tie_2x3.) The path follows the predecessors
// back from (rows−1, cols−1) and is returned start → end.
//
// The kernel is exact: a float64 result is bit-identical to the recurrence above evaluated one
// cell at a time, whichever kernel runs, and to the CUDA kernel (dtw_cuda.hpp). Working memory is
// two bits per allowed cell for the predecessors plus a few rows (dtw_working_bytes); the
// accumulated cost D is never stored.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "dancepro/align/accumulation.hpp"
#include "dancepro/align/band.hpp"
#include "dancepro/align/cost_matrix.hpp"
#include "dancepro/align/path.hpp"

namespace dancepro::align {

// Which CPU implementation runs. Both give identical results; Automatic picks AVX2 for float64
// accumulation on a CPU that has AVX2 and FMA, else the portable one.
enum class DtwKernel {
  Automatic,
  Portable,  // one cell at a time, row by row; any CPU, either accumulation
  Avx2,      // 16 rows at a time along anti-diagonals; float64 accumulation only
};

struct DtwOptions {
  std::optional<Band> band;  // Sakoe–Chiba band; none allows every cell
  Accumulation accumulation = Accumulation::Float64;
  DtwKernel kernel = DtwKernel::Automatic;
};

struct DtwResult {
  double total_cost = 0;  // D[rows−1, cols−1]; a float32 accumulation is widened exactly
  Path path;              // (0, 0) → (rows−1, cols−1)
};

// Throws dancepro::Error for an empty matrix, a NaN or ±inf cost inside the band (costs outside
// it are never read), a band that excludes the end cell, an accumulated cost that overflows, or
// a kernel this CPU or accumulation cannot run.
DtwResult dtw(CostView<double> cost, const DtwOptions& options = {});
// float32 costs, accumulated in `options.accumulation` (float64 by default: each cost is widened
// exactly, so the result equals the float64 DTW of the widened matrix).
DtwResult dtw(CostView<float> cost, const DtwOptions& options = {});

// Whether DtwKernel::Avx2 can run on this CPU.
bool avx2_kernel_available();

// Bytes of working memory dtw() allocates beyond the cost matrix and the returned path: the
// two-bit predecessors of the allowed cells, padded to whole 16-row strips, and two rows of D.
// About rows · cols / 4 for a full matrix (2.25 MB for 3,000 × 3,000) and O(rows · band width)
// for a band.
std::size_t dtw_working_bytes(std::int64_t rows, std::int64_t cols,
                              const std::optional<Band>& band = std::nullopt);

}  // namespace dancepro::align

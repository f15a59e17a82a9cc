// Batched exact DTW on the GPU for training on predicted paths (DESIGN §5.5): B cost matrices
// already in device memory, the same recurrence and tie-breaking as align::dtw (dtw.hpp), and the
// same results — float64 accumulation gives bit-identical total costs and identical paths.
//
// One thread block per matrix sweeps its anti-diagonals inside a single kernel (not one launch
// per diagonal): the previous two diagonals of D live in shared memory, the predecessors in the
// workspace at two bits per cell, and one thread per matrix backtracks. The call is asynchronous
// on `stream`; outputs are ready when the stream is.
//
// This header is plain C++ (no CUDA headers): pointers are device pointers, the stream is a
// cudaStream_t. It exists only in builds with DANCEPRO_WITH_CUDA.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "dancepro/align/accumulation.hpp"
#include "dancepro/align/band.hpp"

struct CUstream_st;  // cudaStream_t is CUstream_st*

namespace dancepro::align {

enum class CudaCostType { Float32, Float64 };

// B cost matrices in device memory: element (b, i, j) at
// costs + b · matrix_stride + i · row_stride + j, of cost_type. Rows are motion frames, columns
// music frames. Matrix b aligns its leading block_rows[b] × block_cols[b] block (the real length
// of a padded sample), or the whole rows × cols when the vectors are empty.
struct DtwCudaBatch {
  const void* costs = nullptr;
  CudaCostType cost_type = CudaCostType::Float32;
  std::int64_t batch = 0;
  std::int64_t rows = 0;           // every matrix's extent (T̄)
  std::int64_t cols = 0;
  std::int64_t row_stride = 0;     // elements; 0 means cols
  std::int64_t matrix_stride = 0;  // elements; 0 means rows · row_stride
  std::vector<std::int64_t> block_rows;  // host; empty, or `batch` entries in [1, rows]
  std::vector<std::int64_t> block_cols;  // host; empty, or `batch` entries in [1, cols]
  std::optional<Band> band;              // applied to every block; must hold each end cell
  Accumulation accumulation = Accumulation::Float64;
};

// Device buffers the kernel writes. A matrix with a NaN or ±inf cost inside its band gets total
// cost NaN, path length 0 and an all-zero W block; one whose accumulation overflows gets total
// cost ±inf, path length 0 and an all-zero W block (the CPU version throws for both).
struct DtwCudaOutput {
  double* total_costs = nullptr;         // [batch]: D at the block's end cell, widened exactly
  std::int32_t* paths = nullptr;         // [batch, rows + cols − 1, 2]: (row, col), start → end;
                                         // entries past the path's length are left as they were
  std::int32_t* path_lengths = nullptr;  // [batch]
  // Optional [batch, rows, cols] float32, row-major: inside the block the column-normalised path
  // W[i, j] = 1 / |column j's path cells| (path.hpp, PathMatrix::ColumnNormalised), outside it
  // the identity (1 where i == j), as the enhancement stage uses it (DESIGN §5.5).
  float* path_matrices = nullptr;
};

// Device workspace dtw_cuda needs for `batch` (the predecessors: about (rows + cols) · rows / 4
// bytes per matrix, 4.5 MB for 3,000 × 3,000).
std::size_t dtw_cuda_workspace_bytes(const DtwCudaBatch& batch);

// Throws dancepro::Error for inconsistent shapes or strides, a band that excludes an end cell, a
// too small workspace, rows beyond what one block's shared memory holds (3 · rows accumulators;
// about 9,600 rows in float64 on an H100), or a CUDA error at launch.
void dtw_cuda(const DtwCudaBatch& batch, const DtwCudaOutput& output, void* workspace,
              std::size_t workspace_bytes, CUstream_st* stream = nullptr);

}  // namespace dancepro::align

// Batched DTW on the GPU (dtw_cuda.hpp). One block per matrix; thread t owns rows t, t + blockDim,
// … of every anti-diagonal k = i + j, so a diagonal is computed at once and one __syncthreads
// separates it from the next. The three most recent diagonals of D (k, k − 1, k − 2) rotate
// through shared memory, indexed by row. Each warp packs its 32 predecessors with two ballots
// into one uint2 per diagonal: bit r of .x says "diagonal", of .y "left", neither "up" — the
// tie order of DESIGN §5.5, evaluated with the same exact min and one rounding per cell as the
// CPU kernels, which is why the results are identical.
#include <cuda_runtime.h>

#include <algorithm>
#include <string>

#include "dancepro/align/dtw_cuda.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::align {
namespace {

constexpr int kMaxThreads = 1024;
constexpr int kWarp = 32;
constexpr std::size_t kAlignment = 256;

template <class Cost>
struct KernelArgs {
  const Cost* costs;
  long long row_stride;
  long long matrix_stride;
  int rows;  // the extent (also the stride of the shared diagonals and of W)
  int cols;
  int words_per_diagonal;
  bool banded;
  long long band_below;
  long long band_above;
  const int2* shapes;    // [batch]: block rows, block cols
  uint2* backpointers;   // [batch][rows + cols − 1][words_per_diagonal]
  int2* column_runs;     // [batch][cols]: first path row, path cells in the column
  double* total_costs;
  int* paths;
  int* path_lengths;
  float* path_matrices;
};

template <class T>
__device__ T positive_infinity();
template <>
__device__ float positive_infinity<float>() {
  return __int_as_float(0x7f800000);
}
template <>
__device__ double positive_infinity<double>() {
  return __longlong_as_double(0x7ff0000000000000LL);
}

// Exact, and the same choice as std::min for equal values.
template <class T>
__device__ T smaller(T a, T b) {
  return b < a ? b : a;
}

template <class Cost, class Accumulator>
__global__ void __launch_bounds__(kMaxThreads) dtw_batch_kernel(const KernelArgs<Cost> a) {
  extern __shared__ __align__(16) unsigned char shared_bytes[];
  __shared__ int path_length;
  Accumulator* diagonals = reinterpret_cast<Accumulator*>(shared_bytes);
  const Accumulator inf = positive_infinity<Accumulator>();

  const int b = blockIdx.x;
  const int rows = a.shapes[b].x;
  const int cols = a.shapes[b].y;
  const Cost* cost = a.costs + b * a.matrix_stride;
  uint2* backpointers = a.backpointers + static_cast<long long>(b) * (a.rows + a.cols - 1) *
                                             a.words_per_diagonal;
  const int lane = threadIdx.x % kWarp;
  const int warp_offset = threadIdx.x - lane;

  bool bad_cost = false;
  for (int k = 0; k < rows + cols - 1; ++k) {
    Accumulator* current = diagonals + (k % 3) * a.rows;
    const Accumulator* previous = diagonals + ((k + 2) % 3) * a.rows;  // diagonal k − 1
    const Accumulator* before = diagonals + ((k + 1) % 3) * a.rows;    // diagonal k − 2
    const int first_row = max(0, k - cols + 1);
    const int last_row = min(rows - 1, k);
    // Warp-aligned, so that each warp's ballot covers one 32-row word; the bounds are uniform
    // across the block, so every thread takes part in every ballot.
    for (int first = first_row & ~(kWarp - 1); first <= last_row; first += blockDim.x) {
      const int i = first + threadIdx.x;
      bool from_diagonal = false;
      bool from_left = false;
      if (i >= first_row && i <= last_row) {
        const int j = k - i;
        // Outside the band the cost is +inf (golden README), so D is +inf there.
        Accumulator c = inf;
        if (!a.banded || (j - i >= -a.band_below && j - i <= a.band_above)) {
          const Cost value = cost[i * a.row_stride + j];
          bad_cost |= !isfinite(value);
          c = static_cast<Accumulator>(value);
        }
        // Predecessors outside the matrix are +inf, and D[−1, −1] = 0 starts the path.
        const Accumulator up = i > 0 ? previous[i - 1] : inf;
        const Accumulator left = j > 0 ? previous[i] : inf;
        const Accumulator diagonal =
            i > 0 && j > 0 ? before[i - 1] : (i == 0 && j == 0 ? Accumulator(0) : inf);
        const Accumulator m = smaller(smaller(diagonal, left), up);
        current[i] = m + c;
        from_diagonal = m == diagonal;
        from_left = m == left;
      }
      const unsigned diagonal_bits = __ballot_sync(0xffffffffu, from_diagonal);
      const unsigned left_bits = __ballot_sync(0xffffffffu, from_left);
      const int warp_first = first + warp_offset;
      if (lane == 0 && warp_first <= last_row)
        backpointers[static_cast<long long>(k) * a.words_per_diagonal + warp_first / kWarp] =
            make_uint2(diagonal_bits, left_bits);
    }
    __syncthreads();
  }
  const bool bad = __syncthreads_or(bad_cost);
  // D at the end cell is ±inf only when the accumulation overflowed (every cost is finite). Then
  // there is no path to follow: the +inf borders and forbidden cells tie with +inf, and the
  // chain could step out of the matrix. The total is that infinity and the path empty.
  const int end = rows + cols - 2;
  const Accumulator end_cost = diagonals[(end % 3) * a.rows + rows - 1];
  const bool overflowed = !bad && !isfinite(end_cost);

  // One thread backtracks, writing the path end → start and each column's run of rows.
  int* path = a.paths + static_cast<long long>(b) * (a.rows + a.cols - 1) * 2;
  int2* runs = a.column_runs + static_cast<long long>(b) * a.cols;
  if (threadIdx.x == 0) {
    if (bad) {
      a.total_costs[b] = __longlong_as_double(0x7ff8000000000000LL);  // NaN
      path_length = 0;
    } else if (overflowed) {
      a.total_costs[b] = static_cast<double>(end_cost);
      path_length = 0;
    } else {
      a.total_costs[b] = static_cast<double>(end_cost);
      int i = rows - 1;
      int j = cols - 1;
      int n = 0;
      int run_col = -1;
      for (;;) {
        path[2 * n] = i;
        path[2 * n + 1] = j;
        ++n;
        if (j != run_col) {
          runs[j] = make_int2(i, 1);
          run_col = j;
        } else {
          runs[j] = make_int2(i, runs[j].y + 1);
        }
        if (i == 0 && j == 0) break;
        const uint2 word =
            backpointers[static_cast<long long>(i + j) * a.words_per_diagonal + i / kWarp];
        const unsigned bit = 1u << (i % kWarp);
        if (word.x & bit) {
          --i;
          --j;
        } else if (word.y & bit) {
          --j;
        } else {
          --i;
        }
      }
      path_length = n;
    }
    a.path_lengths[b] = path_length;
  }
  __syncthreads();

  const int n = path_length;
  for (int t = threadIdx.x; t < n / 2; t += blockDim.x) {  // start → end
    const int2 head = make_int2(path[2 * t], path[2 * t + 1]);
    path[2 * t] = path[2 * (n - 1 - t)];
    path[2 * t + 1] = path[2 * (n - 1 - t) + 1];
    path[2 * (n - 1 - t)] = head.x;
    path[2 * (n - 1 - t) + 1] = head.y;
  }

  if (a.path_matrices) {
    float* w = a.path_matrices + static_cast<long long>(b) * a.rows * a.cols;
    for (int i = 0; i < a.rows; ++i) {
      for (int j = threadIdx.x; j < a.cols; j += blockDim.x) {
        float value = i == j ? 1.0f : 0.0f;  // the identity outside the block
        if (i < rows && j < cols) {
          const int2 run = runs[j];
          value = !bad && !overflowed && i >= run.x && i < run.x + run.y ? 1.0f / static_cast<float>(run.y) : 0.0f;
        }
        w[static_cast<long long>(i) * a.cols + j] = value;
      }
    }
  }
}

std::size_t aligned(std::size_t bytes) { return (bytes + kAlignment - 1) / kAlignment * kAlignment; }

struct WorkspaceLayout {
  std::size_t shapes = 0;  // byte offsets
  std::size_t column_runs = 0;
  std::size_t backpointers = 0;
  std::size_t total = 0;
};

int words_per_diagonal(std::int64_t rows) { return static_cast<int>((rows + kWarp - 1) / kWarp); }

WorkspaceLayout workspace_layout(const DtwCudaBatch& batch) {
  const auto b = static_cast<std::size_t>(batch.batch);
  WorkspaceLayout layout;
  layout.column_runs = aligned(b * sizeof(int2));
  layout.backpointers =
      layout.column_runs + aligned(b * static_cast<std::size_t>(batch.cols) * sizeof(int2));
  layout.total = layout.backpointers +
                 aligned(b * static_cast<std::size_t>(batch.rows + batch.cols - 1) *
                         static_cast<std::size_t>(words_per_diagonal(batch.rows)) * sizeof(uint2));
  return layout;
}

void check_cuda(cudaError_t status, const char* what) {
  if (status != cudaSuccess)
    throw Error(std::string("dtw_cuda: ") + what + ": " + cudaGetErrorString(status));
}

std::string text(std::int64_t value) { return std::to_string(value); }

// The checks that need no device, in the order a caller would fix them.
void check_batch(const DtwCudaBatch& batch, const DtwCudaOutput& output) {
  if (batch.rows < 1 || batch.cols < 1)
    throw Error("dtw_cuda: empty cost matrices (" + text(batch.rows) + " x " + text(batch.cols) +
                ")");
  if (batch.rows + batch.cols > (std::int64_t{1} << 30))
    throw Error("dtw_cuda: " + text(batch.rows) + " x " + text(batch.cols) + " is too large");
  if (!batch.costs) throw Error("dtw_cuda: no cost matrices (costs is null)");
  if (!output.total_costs || !output.paths || !output.path_lengths)
    throw Error("dtw_cuda: total_costs, paths and path_lengths are required outputs");
  const std::int64_t row_stride = batch.row_stride ? batch.row_stride : batch.cols;
  if (row_stride < batch.cols)
    throw Error("dtw_cuda: row_stride " + text(row_stride) + " is less than cols " +
                text(batch.cols));
  const std::int64_t matrix_stride =
      batch.matrix_stride ? batch.matrix_stride : batch.rows * row_stride;
  if (matrix_stride < (batch.rows - 1) * row_stride + batch.cols)
    throw Error("dtw_cuda: matrix_stride " + text(matrix_stride) + " is less than one " +
                text(batch.rows) + " x " + text(batch.cols) + " matrix with row_stride " +
                text(row_stride));
  for (const auto* block : {&batch.block_rows, &batch.block_cols}) {
    if (!block->empty() && static_cast<std::int64_t>(block->size()) != batch.batch)
      throw Error("dtw_cuda: " + text(static_cast<std::int64_t>(block->size())) +
                  " block sizes for a batch of " + text(batch.batch));
  }
  for (std::int64_t b = 0; b < batch.batch; ++b) {
    const auto k = static_cast<std::size_t>(b);
    const std::int64_t rows = batch.block_rows.empty() ? batch.rows : batch.block_rows[k];
    const std::int64_t cols = batch.block_cols.empty() ? batch.cols : batch.block_cols[k];
    if (rows < 1 || rows > batch.rows || cols < 1 || cols > batch.cols)
      throw Error("dtw_cuda: matrix " + text(b) + " has a " + text(rows) + " x " + text(cols) +
                  " block, outside 1 … " + text(batch.rows) + " x 1 … " + text(batch.cols));
    if (batch.band) {
      try {
        check_band(*batch.band, rows, cols);
      } catch (const Error& e) {
        throw Error("dtw_cuda: matrix " + text(b) + ": " + e.message());
      }
    }
  }
}

template <class Cost, class Accumulator>
void launch(const DtwCudaBatch& batch, const KernelArgs<Cost>& args, cudaStream_t stream) {
  const std::size_t shared = 3 * static_cast<std::size_t>(batch.rows) * sizeof(Accumulator);
  int device = 0;
  int shared_limit = 0;
  check_cuda(cudaGetDevice(&device), "cudaGetDevice");
  check_cuda(cudaDeviceGetAttribute(&shared_limit, cudaDevAttrMaxSharedMemoryPerBlockOptin, device),
             "cudaDeviceGetAttribute");
  // The kernel's own __shared__ int takes a little of the limit too.
  if (shared + 64 > static_cast<std::size_t>(shared_limit))
    throw Error("dtw_cuda: " + text(batch.rows) + " rows need " + text(static_cast<std::int64_t>(shared)) +
                " bytes of shared memory; this GPU has " + text(shared_limit) + " per block");
  const auto kernel = dtw_batch_kernel<Cost, Accumulator>;
  check_cuda(cudaFuncSetAttribute(kernel, cudaFuncAttributeMaxDynamicSharedMemorySize,
                                  static_cast<int>(shared)),
             "cudaFuncSetAttribute");
  const int threads =
      static_cast<int>(std::min<std::int64_t>(kMaxThreads, (batch.rows + kWarp - 1) / kWarp * kWarp));
  kernel<<<static_cast<unsigned>(batch.batch), threads, shared, stream>>>(args);
  check_cuda(cudaGetLastError(), "kernel launch");
}

template <class Cost>
void run(const DtwCudaBatch& batch, const DtwCudaOutput& output, unsigned char* workspace,
         cudaStream_t stream) {
  const WorkspaceLayout layout = workspace_layout(batch);
  KernelArgs<Cost> args{};
  args.costs = static_cast<const Cost*>(batch.costs);
  args.row_stride = batch.row_stride ? batch.row_stride : batch.cols;
  args.matrix_stride = batch.matrix_stride ? batch.matrix_stride : batch.rows * args.row_stride;
  args.rows = static_cast<int>(batch.rows);
  args.cols = static_cast<int>(batch.cols);
  args.words_per_diagonal = words_per_diagonal(batch.rows);
  args.banded = batch.band.has_value();
  args.band_below = batch.band ? std::min(batch.band->below, batch.rows) : 0;
  args.band_above = batch.band ? std::min(batch.band->above, batch.cols) : 0;
  args.shapes = reinterpret_cast<const int2*>(workspace + layout.shapes);
  args.column_runs = reinterpret_cast<int2*>(workspace + layout.column_runs);
  args.backpointers = reinterpret_cast<uint2*>(workspace + layout.backpointers);
  args.total_costs = output.total_costs;
  args.paths = output.paths;
  args.path_lengths = output.path_lengths;
  args.path_matrices = output.path_matrices;
  if (batch.accumulation == Accumulation::Float64)
    launch<Cost, double>(batch, args, stream);
  else
    launch<Cost, float>(batch, args, stream);
}

}  // namespace

std::size_t dtw_cuda_workspace_bytes(const DtwCudaBatch& batch) {
  if (batch.batch < 1 || batch.rows < 1 || batch.cols < 1) return 0;
  return workspace_layout(batch).total;
}

void dtw_cuda(const DtwCudaBatch& batch, const DtwCudaOutput& output, void* workspace,
              std::size_t workspace_bytes, CUstream_st* stream) {
  if (batch.batch < 0) throw Error("dtw_cuda: negative batch size " + text(batch.batch));
  if (batch.batch == 0) return;
  check_batch(batch, output);
  const std::size_t needed = dtw_cuda_workspace_bytes(batch);
  if (!workspace || workspace_bytes < needed)
    throw Error("dtw_cuda: the workspace has " + text(static_cast<std::int64_t>(workspace_bytes)) +
                " bytes; this batch needs " + text(static_cast<std::int64_t>(needed)) +
                " (dtw_cuda_workspace_bytes)");

  std::vector<int2> shapes(static_cast<std::size_t>(batch.batch));
  for (std::size_t b = 0; b < shapes.size(); ++b) {
    shapes[b].x = static_cast<int>(batch.block_rows.empty() ? batch.rows : batch.block_rows[b]);
    shapes[b].y = static_cast<int>(batch.block_cols.empty() ? batch.cols : batch.block_cols[b]);
  }
  auto* bytes = static_cast<unsigned char*>(workspace);
  // From pageable memory the copy is staged before cudaMemcpyAsync returns, so `shapes` may go.
  check_cuda(cudaMemcpyAsync(bytes + workspace_layout(batch).shapes, shapes.data(),
                             shapes.size() * sizeof(int2), cudaMemcpyHostToDevice, stream),
             "cudaMemcpyAsync");
  if (batch.cost_type == CudaCostType::Float64)
    run<double>(batch, output, bytes, stream);
  else
    run<float>(batch, output, bytes, stream);
}

}  // namespace dancepro::align

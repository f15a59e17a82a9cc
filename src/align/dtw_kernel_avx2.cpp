// The AVX2 DTW kernel: 16 rows at a time, one anti-diagonal of the strip per step.
//
// The row-by-row recurrence is a chain of dependent min + add through D[i, j−1] (~8 cycles a
// cell). Within a strip of 16 rows, lane r works on row i0 + r and at step t on column t − r, so
// the 16 cells of a step are independent: their predecessors are the previous step (left: same
// lane; up: lane r − 1) and the step before (diagonal: lane r − 1). A step is four __m256d of
// four lanes: "up" is the previous step shifted by one lane, its lane 0 filled from the row above
// the strip; "diagonal" is the previous step's "up". Costs are read along the 16 rows (four
// unaligned loads of four consecutive columns, transposed in registers, per four lanes and four
// steps), so the matrix streams through once. Cells outside the matrix or the band get cost +inf,
// which makes their D +inf, exactly as dtw.hpp's borders say.
//
// Functions carry target("avx2,fma") rather than the file being built with -mavx2, so that no
// inline function shared with the rest of the library is ever compiled for AVX2.
#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "dtw_kernels.hpp"

#define DANCEPRO_AVX2 __attribute__((target("avx2,fma")))

namespace dancepro::align::detail {
namespace {

constexpr int kVectors = static_cast<int>(kStripRows) / 4;
constexpr int kSteps = static_cast<int>(kStepsPerBlock);
constexpr double kInf = std::numeric_limits<double>::infinity();

static_assert(kStripRows == 16, "one step's predecessor bits fill a 16-bit half word");
static_assert(kSteps == 4, "cost blocks are 4 × 4 transposes");

// The costs of one block: cost[q][v] holds lanes 4v … 4v + 3 at step t + q.
struct CostBlock {
  __m256d cost[kSteps][kVectors];
};

DANCEPRO_AVX2 inline __m256d load4(const double* p) { return _mm256_loadu_pd(p); }
DANCEPRO_AVX2 inline __m256d load4(const float* p) { return _mm256_cvtps_pd(_mm_loadu_ps(p)); }

// Block at steps t … t + 3 where all 16 lanes are inside the matrix and the band. Row i0 + r
// needs columns t − r … t − r + 3: one load per row, then a 4 × 4 transpose per four rows turns
// "row r, step q" into "step q, lane r". `check` accumulates x · 0, which stays 0 unless some x
// is NaN or ±inf.
template <class Cost>
DANCEPRO_AVX2 inline void load_interior_block(const CostRows<Cost>& cost, std::int64_t i0,
                                              std::int64_t t, CostBlock& block,
                                              __m256d (&check)[kVectors]) {
  const __m256d zero = _mm256_setzero_pd();
  for (int v = 0; v < kVectors; ++v) {
    __m256d row[4];
    for (int k = 0; k < 4; ++k) {
      const std::int64_t r = 4 * v + k;
      row[k] = load4(cost.data + (i0 + r) * cost.row_stride + (t - r));
      check[v] = _mm256_fmadd_pd(row[k], zero, check[v]);
    }
    const __m256d lo01 = _mm256_unpacklo_pd(row[0], row[1]);  // r0q0 r1q0 r0q2 r1q2
    const __m256d hi01 = _mm256_unpackhi_pd(row[0], row[1]);  // r0q1 r1q1 r0q3 r1q3
    const __m256d lo23 = _mm256_unpacklo_pd(row[2], row[3]);
    const __m256d hi23 = _mm256_unpackhi_pd(row[2], row[3]);
    block.cost[0][v] = _mm256_permute2f128_pd(lo01, lo23, 0x20);
    block.cost[1][v] = _mm256_permute2f128_pd(hi01, hi23, 0x20);
    block.cost[2][v] = _mm256_permute2f128_pd(lo01, lo23, 0x31);
    block.cost[3][v] = _mm256_permute2f128_pd(hi01, hi23, 0x31);
  }
}

// Any other block (the strip's first and last steps, band edges, a strip of fewer than 16 rows):
// one cell at a time, +inf outside the matrix and the band.
template <class Cost>
DANCEPRO_AVX2 inline bool load_edge_block(const CostRows<Cost>& cost, const Band& band,
                                          std::int64_t i0, std::int64_t t, CostBlock& block) {
  alignas(32) double values[kSteps][kStripRows];
  bool finite = true;
  for (int q = 0; q < kSteps; ++q) {
    for (std::int64_t r = 0; r < kStripRows; ++r) {
      const std::int64_t i = i0 + r;
      const std::int64_t j = t + q - r;
      double value = kInf;
      if (i < cost.rows) {
        const ColumnRange range = allowed_columns(band, i, cost.cols);
        if (j >= range.first && j <= range.last) {
          value = static_cast<double>(cost(i, j));
          finite &= std::isfinite(value);
        }
      }
      values[q][r] = value;
    }
  }
  for (int q = 0; q < kSteps; ++q)
    for (int v = 0; v < kVectors; ++v) block.cost[q][v] = _mm256_load_pd(&values[q][4 * v]);
  return finite;
}

// The strip's running state: D at the previous step, and the "up" vectors of the previous step,
// which are this step's diagonals.
struct StripState {
  __m256d previous[kVectors];
  __m256d previous_up[kVectors];
};

// One step: the 16 cells (i0 + r, t − r). `above` holds D of the row above the strip, column c at
// above[c + 1]; the step reads column t and writes lane 15's new value, column t − 15, back into
// it for the next strip. kEdge guards that write to the matrix' columns.
template <bool kEdge>
DANCEPRO_AVX2 inline std::uint32_t step(StripState& state, const __m256d (&cost)[kVectors],
                                        double* above, std::int64_t t, std::int64_t cols) {
  __m256d rotated[kVectors];  // lanes (3, 0, 1, 2) of the previous step
  for (int v = 0; v < kVectors; ++v)
    rotated[v] = _mm256_permute4x64_pd(state.previous[v], _MM_SHUFFLE(2, 1, 0, 3));
  __m256d up[kVectors];
  up[0] = _mm256_blend_pd(rotated[0], _mm256_broadcast_sd(above + t + 1), 0b0001);
  for (int v = 1; v < kVectors; ++v) up[v] = _mm256_blend_pd(rotated[v], rotated[v - 1], 0b0001);

  std::uint32_t diagonal_bits = 0;
  std::uint32_t left_bits = 0;
  for (int v = 0; v < kVectors; ++v) {
    const __m256d diagonal = state.previous_up[v];
    const __m256d left = state.previous[v];
    // min is exact, so its order does not matter; diagonal and left are ready before up.
    const __m256d m = _mm256_min_pd(_mm256_min_pd(diagonal, left), up[v]);
    diagonal_bits |= static_cast<std::uint32_t>(
                         _mm256_movemask_pd(_mm256_cmp_pd(m, diagonal, _CMP_EQ_OQ)))
                     << (4 * v);
    left_bits |= static_cast<std::uint32_t>(_mm256_movemask_pd(_mm256_cmp_pd(m, left, _CMP_EQ_OQ)))
                 << (4 * v);
    state.previous[v] = _mm256_add_pd(m, cost[v]);
    state.previous_up[v] = up[v];
  }
  const std::int64_t written = t - (kStripRows - 1);
  if (!kEdge || (written >= 0 && written < cols))
    _mm_storeh_pd(above + written + 1, _mm256_extractf128_pd(state.previous[kVectors - 1], 1));
  // Ties go to the diagonal first: a left bit only counts where the diagonal bit is clear, which
  // StripBackpointers::get checks in that order.
  return diagonal_bits | left_bits << 16;
}

template <class Cost>
DANCEPRO_AVX2 bool run_strip(const CostRows<Cost>& cost, StripBackpointers& backpointers,
                             std::int64_t s, double* above) {
  const Band& band = backpointers.band();
  const std::int64_t i0 = s * kStripRows;
  const std::int64_t first_step = backpointers.first_step(s);
  const std::int64_t step_count = backpointers.step_count(s);
  std::uint32_t* words = backpointers.steps(s);

  // Blocks t … t + 3 with every lane inside: t − 15 >= first column of row i0 + 15 and
  // t + 3 <= last column of row i0 (allowed_columns' monotonicity makes these the binding rows).
  std::int64_t interior_begin = std::numeric_limits<std::int64_t>::max();
  std::int64_t interior_end = std::numeric_limits<std::int64_t>::min();
  if (i0 + kStripRows <= cost.rows) {
    interior_begin = allowed_columns(band, i0 + kStripRows - 1, cost.cols).first + kStripRows - 1;
    interior_end = allowed_columns(band, i0, cost.cols).last + 1;
  }

  // Before the first step every lane is outside the band (+inf); the diagonal of lane 0 at the
  // first step is D[i0 − 1, first_step − 1], from the row above.
  const __m256d inf = _mm256_set1_pd(kInf);
  StripState state;
  for (int v = 0; v < kVectors; ++v) state.previous[v] = state.previous_up[v] = inf;
  state.previous_up[0] = _mm256_blend_pd(inf, _mm256_broadcast_sd(above + first_step), 0b0001);

  __m256d check[kVectors];
  for (int v = 0; v < kVectors; ++v) check[v] = _mm256_setzero_pd();
  bool finite = true;
  CostBlock block;
  for (std::int64_t b = 0; b < step_count; b += kSteps) {
    const std::int64_t t = first_step + b;
    if (t >= interior_begin && t + kSteps <= interior_end) {
      load_interior_block(cost, i0, t, block, check);
      for (int q = 0; q < kSteps; ++q)
        words[b + q] = step<false>(state, block.cost[q], above, t + q, cost.cols);
    } else {
      finite &= load_edge_block(cost, band, i0, t, block);
      for (int q = 0; q < kSteps; ++q)
        words[b + q] = step<true>(state, block.cost[q], above, t + q, cost.cols);
    }
  }
  __m256d all = _mm256_add_pd(_mm256_add_pd(check[0], check[1]), _mm256_add_pd(check[2], check[3]));
  return finite && _mm256_movemask_pd(_mm256_cmp_pd(all, _mm256_setzero_pd(), _CMP_NEQ_UQ)) == 0;
}

}  // namespace

template <class Cost>
bool run_avx2_kernel(const CostRows<Cost>& cost, StripBackpointers& backpointers) {
  // D of the row above the current strip, column c at index c + 1. Steps read up to column
  // last + 15 + 3, past the matrix: those entries stay +inf.
  std::vector<double> above(static_cast<std::size_t>(cost.cols) + kStripRows + 2 * kSteps + 2, kInf);
  above[0] = 0;  // D[−1, −1] for the first strip
  bool finite = true;
  for (std::int64_t s = 0; s < backpointers.strip_count(); ++s) {
    finite &= run_strip(cost, backpointers, s, above.data());
    above[0] = kInf;  // D[i, −1] for every later strip
  }
  return finite;
}

template bool run_avx2_kernel<double>(const CostRows<double>&, StripBackpointers&);
template bool run_avx2_kernel<float>(const CostRows<float>&, StripBackpointers&);

bool cpu_has_avx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}

}  // namespace dancepro::align::detail

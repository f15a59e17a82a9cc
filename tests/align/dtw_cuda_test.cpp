// The batched CUDA DTW against the CPU DTW (dtw_cuda.hpp): identical paths and total costs.
// Built only with DANCEPRO_WITH_CUDA; skips without a CUDA device.
#include "dancepro/align/dtw_cuda.hpp"

#include <cuda_runtime.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "dancepro/align/dtw.hpp"
#include "dancepro/io/error.hpp"
#include "golden_dtw.hpp"

namespace dancepro::align {
namespace {

bool have_cuda_device() {
  int count = 0;
  return cudaGetDeviceCount(&count) == cudaSuccess && count > 0;
}

#define DANCEPRO_REQUIRE_CUDA_DEVICE() \
  do {                                 \
    if (!have_cuda_device()) GTEST_SKIP() << "no CUDA device on this machine"; \
  } while (0)

void check(cudaError_t status) {
  if (status != cudaSuccess) throw std::runtime_error(cudaGetErrorString(status));
}

// Device memory for `count` values of T.
template <class T>
class DeviceArray {
 public:
  explicit DeviceArray(std::size_t count) : count_(count) {
    check(cudaMalloc(reinterpret_cast<void**>(&data_), std::max<std::size_t>(1, count) * sizeof(T)));
  }
  ~DeviceArray() { cudaFree(data_); }
  DeviceArray(const DeviceArray&) = delete;
  DeviceArray& operator=(const DeviceArray&) = delete;

  T* get() const { return data_; }
  void upload(const std::vector<T>& values) {
    check(cudaMemcpy(data_, values.data(), values.size() * sizeof(T), cudaMemcpyHostToDevice));
  }
  std::vector<T> download() const {
    std::vector<T> values(count_);
    check(cudaMemcpy(values.data(), data_, count_ * sizeof(T), cudaMemcpyDeviceToHost));
    return values;
  }

 private:
  T* data_ = nullptr;
  std::size_t count_ = 0;
};

// What dtw_cuda wrote for one batch, on the host.
struct BatchResult {
  std::vector<double> total_costs;
  std::vector<Path> paths;
  std::vector<float> path_matrices;  // [batch, rows, cols]
};

// Runs dtw_cuda on `costs` ([batch, rows, cols] of T, uploaded here).
template <class T>
BatchResult run_on_gpu(const std::vector<T>& costs, DtwCudaBatch batch) {
  DeviceArray<T> device_costs(costs.size());
  device_costs.upload(costs);
  batch.costs = device_costs.get();
  batch.cost_type = std::is_same_v<T, double> ? CudaCostType::Float64 : CudaCostType::Float32;
  const auto b = static_cast<std::size_t>(batch.batch);
  const auto cells = static_cast<std::size_t>(batch.rows * batch.cols);
  const auto max_path = static_cast<std::size_t>(batch.rows + batch.cols - 1);
  DeviceArray<double> totals(b);
  DeviceArray<std::int32_t> paths(b * max_path * 2);
  DeviceArray<std::int32_t> lengths(b);
  DeviceArray<float> matrices(b * cells);
  const std::size_t workspace_bytes = dtw_cuda_workspace_bytes(batch);
  DeviceArray<unsigned char> workspace(workspace_bytes);
  dtw_cuda(batch, {totals.get(), paths.get(), lengths.get(), matrices.get()}, workspace.get(),
           workspace_bytes);
  check(cudaDeviceSynchronize());

  BatchResult result;
  result.total_costs = totals.download();
  result.path_matrices = matrices.download();
  const std::vector<std::int32_t> flat = paths.download();
  const std::vector<std::int32_t> length = lengths.download();
  for (std::size_t m = 0; m < b; ++m) {
    Path path(static_cast<std::size_t>(length[m]));
    for (std::size_t k = 0; k < path.size(); ++k)
      path[k] = {flat[(m * max_path + k) * 2], flat[(m * max_path + k) * 2 + 1]};
    result.paths.push_back(path);
  }
  return result;
}

// Matrix m's block of a [batch, rows, cols] array, for the CPU DTW.
template <class T>
CostMatrix<T> block(const std::vector<T>& costs, const DtwCudaBatch& batch, std::size_t m) {
  const std::int64_t rows = batch.block_rows.empty() ? batch.rows : batch.block_rows[m];
  const std::int64_t cols = batch.block_cols.empty() ? batch.cols : batch.block_cols[m];
  const Eigen::Map<const CostMatrix<T>> all(costs.data() + m * static_cast<std::size_t>(batch.rows * batch.cols),
                                            batch.rows, batch.cols);
  return all.topLeftCorner(rows, cols);
}

// Every matrix of the batch against align::dtw with the same options: exact equality.
template <class T>
void expect_same_as_cpu(const std::vector<T>& costs, const DtwCudaBatch& batch) {
  const BatchResult gpu = run_on_gpu(costs, batch);
  DtwOptions options;
  options.band = batch.band;
  options.accumulation = batch.accumulation;
  for (std::size_t m = 0; m < static_cast<std::size_t>(batch.batch); ++m) {
    SCOPED_TRACE("matrix " + std::to_string(m));
    const DtwResult cpu = dtw(block(costs, batch, m), options);
    EXPECT_EQ(gpu.total_costs[m], cpu.total_cost);
    EXPECT_EQ(gpu.paths[m], cpu.path);
  }
}

template <class T>
std::vector<T> random_costs(std::size_t count, std::uint64_t seed, bool ties) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::uniform_int_distribution<int> three(0, 2);
  std::vector<T> costs(count);
  for (T& c : costs) c = ties ? static_cast<T>(three(random)) : static_cast<T>(uniform(random));
  return costs;
}

DtwCudaBatch shape(std::int64_t batch, std::int64_t rows, std::int64_t cols) {
  DtwCudaBatch b;
  b.batch = batch;
  b.rows = rows;
  b.cols = cols;
  return b;
}

TEST(DtwCuda, MatchesTheCpuExactlyOnRandomFloat64Batches) {
  DANCEPRO_REQUIRE_CUDA_DEVICE();
  // 1,100 rows: more than one pass of 1,024 threads per diagonal.
  for (const auto& [rows, cols] : {std::pair{300, 280}, std::pair{1100, 1037}, std::pair{33, 700}}) {
    const DtwCudaBatch batch = shape(6, rows, cols);
    expect_same_as_cpu(random_costs<double>(static_cast<std::size_t>(6 * rows * cols), rows, false), batch);
  }
}

TEST(DtwCuda, BreaksTiesLikeTheCpuOnIntegerCosts) {
  DANCEPRO_REQUIRE_CUDA_DEVICE();
  const DtwCudaBatch batch = shape(8, 257, 300);
  expect_same_as_cpu(random_costs<double>(8 * 257 * 300, 11, true), batch);
}

TEST(DtwCuda, MatchesTheCpuOnFloat32CostsInBothAccumulations) {
  DANCEPRO_REQUIRE_CUDA_DEVICE();
  DtwCudaBatch batch = shape(4, 400, 380);
  const std::vector<float> costs = random_costs<float>(4 * 400 * 380, 12, false);
  expect_same_as_cpu(costs, batch);
  batch.accumulation = Accumulation::Float32;
  expect_same_as_cpu(costs, batch);
}

TEST(DtwCuda, AlignsTheBlockOfEachMatrixOfAPaddedBatch) {
  DANCEPRO_REQUIRE_CUDA_DEVICE();
  DtwCudaBatch batch = shape(5, 120, 130);
  batch.block_rows = {120, 1, 37, 64, 119};
  batch.block_cols = {130, 1, 41, 17, 120};
  const std::vector<float> costs = random_costs<float>(5 * 120 * 130, 13, false);
  expect_same_as_cpu(costs, batch);
}

TEST(DtwCuda, WritesTheColumnNormalisedPathMatrixAndTheIdentityOutsideTheBlock) {
  DANCEPRO_REQUIRE_CUDA_DEVICE();
  DtwCudaBatch batch = shape(3, 90, 100);
  batch.block_rows = {90, 50, 77};
  batch.block_cols = {100, 61, 77};
  const std::vector<double> costs = random_costs<double>(3 * 90 * 100, 14, true);
  const BatchResult gpu = run_on_gpu(costs, batch);
  for (std::size_t m = 0; m < 3; ++m) {
    SCOPED_TRACE("matrix " + std::to_string(m));
    const auto rows = batch.block_rows[m];
    const auto cols = batch.block_cols[m];
    const PathMatrixF expected = path_matrix(dtw(block(costs, batch, m)).path, rows, cols);
    const Eigen::Map<const PathMatrixF> w(gpu.path_matrices.data() + m * 90 * 100, 90, 100);
    EXPECT_EQ(PathMatrixF(w.topLeftCorner(rows, cols)), expected);
    for (std::int64_t i = 0; i < 90; ++i)
      for (std::int64_t j = 0; j < 100; ++j)
        if (i >= rows || j >= cols) {
          ASSERT_EQ(w(i, j), i == j ? 1.0f : 0.0f) << i << ", " << j;
        }
  }
}

TEST(DtwCuda, AppliesABandLikeTheCpu) {
  DANCEPRO_REQUIRE_CUDA_DEVICE();
  DtwCudaBatch batch = shape(4, 200, 210);
  batch.band = Band{10, 25};
  expect_same_as_cpu(random_costs<double>(4 * 200 * 210, 15, true), batch);
}

TEST(DtwCuda, MatchesTheGoldenAtTheRealProblemSize) {
  DANCEPRO_REQUIRE_CUDA_DEVICE();
  if (!std::filesystem::exists(test::golden_dtw_dir() / "golden.json"))
    GTEST_SKIP() << "no goldens at " << test::golden_dtw_dir();
  const nlohmann::json golden_case = test::golden_dtw_case("rand_2878x2878");
  const CostMatrix<double> cost = test::golden_cost(golden_case);
  const std::vector<double> costs(cost.data(), cost.data() + cost.size());
  const BatchResult gpu = run_on_gpu(costs, shape(1, 2878, 2878));
  EXPECT_EQ(gpu.total_costs[0], golden_case["total_cost"].get<double>());
  EXPECT_EQ(gpu.paths[0], test::golden_path(golden_case["path"]));
}

TEST(DtwCuda, FlagsAMatrixWithANonFiniteCostAndKeepsTheOthers) {
  DANCEPRO_REQUIRE_CUDA_DEVICE();
  const DtwCudaBatch batch = shape(3, 50, 60);
  std::vector<double> costs = random_costs<double>(3 * 50 * 60, 16, false);
  costs[50 * 60 + 7 * 60 + 9] = std::numeric_limits<double>::quiet_NaN();
  const BatchResult gpu = run_on_gpu(costs, batch);
  EXPECT_TRUE(std::isnan(gpu.total_costs[1]));
  EXPECT_TRUE(gpu.paths[1].empty());
  for (std::size_t m : {0u, 2u}) {
    const DtwResult cpu = dtw(block(costs, batch, m));
    EXPECT_EQ(gpu.total_costs[m], cpu.total_cost);
    EXPECT_EQ(gpu.paths[m], cpu.path);
  }
}

TEST(DtwCuda, FlagsAnOverflowingAccumulationWithAnEmptyPath) {
  DANCEPRO_REQUIRE_CUDA_DEVICE();
  // 1e308 everywhere: D overflows to +inf from the second step on, where it ties with the +inf
  // borders; the backtracking must not follow it (issue 16, defect 2).
  const DtwCudaBatch batch = shape(2, 40, 70);
  std::vector<double> costs = random_costs<double>(2 * 40 * 70, 16, false);
  std::fill(costs.begin(), costs.begin() + 40 * 70, 1e308);
  const BatchResult gpu = run_on_gpu(costs, batch);
  EXPECT_EQ(gpu.total_costs[0], std::numeric_limits<double>::infinity());
  EXPECT_TRUE(gpu.paths[0].empty());
  const DtwResult cpu = dtw(block(costs, batch, 1));
  EXPECT_EQ(gpu.total_costs[1], cpu.total_cost);
  EXPECT_EQ(gpu.paths[1], cpu.path);
}

TEST(DtwCuda, RejectsInconsistentBatchesBeforeTouchingTheDevice) {
  double fake_device_buffer = 0;
  std::int32_t fake_ints[2] = {};
  const DtwCudaOutput output{&fake_device_buffer, fake_ints, fake_ints, nullptr};
  DtwCudaBatch batch = shape(2, 10, 20);
  batch.costs = &fake_device_buffer;
  const auto fails = [&](const DtwCudaBatch& b) {
    EXPECT_THROW(dtw_cuda(b, output, &fake_device_buffer, 1u << 30), Error);
  };
  DtwCudaBatch bad = batch;
  bad.band = square_band(5);  // excludes (9, 19)
  fails(bad);
  bad = batch;
  bad.row_stride = 19;
  fails(bad);
  bad = batch;
  bad.block_rows = {10};
  fails(bad);
  bad = batch;
  bad.block_rows = {10, 11};
  bad.block_cols = {20, 20};
  fails(bad);
  bad = batch;
  bad.costs = nullptr;
  fails(bad);
  EXPECT_THROW(dtw_cuda(batch, output, &fake_device_buffer, dtw_cuda_workspace_bytes(batch) - 1),
               Error);
}

}  // namespace
}  // namespace dancepro::align

// Batched CUDA DTW benchmark (issue: 64 × 3,000 × 3,000 on one H100 ≤ 100 ms): random costs
// resident on the GPU, one dtw_cuda call timed with CUDA events, min / median / max of K runs.
//   bench_dtw_cuda [--batch B] [--size N] [--reps K] [--cost-type float64|float32]
//                  [--dtype float64|float32] [--path-matrices]
// Matrix 0 is also aligned on the CPU (align::dtw) and compared, as a check.
#include <cuda_runtime.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "dancepro/align/dtw.hpp"
#include "dancepro/align/dtw_cuda.hpp"

namespace {

[[noreturn]] void usage() {
  std::fprintf(stderr, "usage: bench_dtw_cuda [--batch B] [--size N] [--reps K] "
                       "[--cost-type float64|float32] [--dtype float64|float32] [--path-matrices]\n");
  std::exit(2);
}

void check(cudaError_t status, const char* what) {
  if (status != cudaSuccess) {
    std::fprintf(stderr, "error: %s: %s\n", what, cudaGetErrorString(status));
    std::exit(1);
  }
}

template <class T>
int run(std::int64_t batch_size, std::int64_t n, int reps, dancepro::align::Accumulation accumulation,
        bool with_matrices) {
  using namespace dancepro::align;
  const auto cells = static_cast<std::size_t>(n * n);
  const auto b = static_cast<std::size_t>(batch_size);
  T* costs = nullptr;
  check(cudaMalloc(reinterpret_cast<void**>(&costs), b * cells * sizeof(T)), "cudaMalloc costs");
  std::vector<T> host(cells);
  std::mt19937_64 random(2026);
  CostMatrix<T> first(n, n);
  for (std::size_t m = 0; m < b; ++m) {  // one matrix at a time keeps host memory small
    for (T& c : host) c = static_cast<T>(static_cast<double>(random() >> 11) * 0x1.0p-53);
    if (m == 0) std::copy(host.begin(), host.end(), first.data());
    check(cudaMemcpy(costs + m * cells, host.data(), cells * sizeof(T), cudaMemcpyHostToDevice),
          "cudaMemcpy");
  }

  DtwCudaBatch batch;
  batch.costs = costs;
  batch.cost_type = std::is_same_v<T, double> ? CudaCostType::Float64 : CudaCostType::Float32;
  batch.batch = batch_size;
  batch.rows = batch.cols = n;
  batch.accumulation = accumulation;
  const auto max_path = static_cast<std::size_t>(2 * n - 1);
  DtwCudaOutput output;
  void* workspace = nullptr;
  const std::size_t workspace_bytes = dtw_cuda_workspace_bytes(batch);
  check(cudaMalloc(reinterpret_cast<void**>(&output.total_costs), b * sizeof(double)), "cudaMalloc");
  check(cudaMalloc(reinterpret_cast<void**>(&output.paths), b * max_path * 2 * sizeof(std::int32_t)),
        "cudaMalloc");
  check(cudaMalloc(reinterpret_cast<void**>(&output.path_lengths), b * sizeof(std::int32_t)), "cudaMalloc");
  if (with_matrices)
    check(cudaMalloc(reinterpret_cast<void**>(&output.path_matrices), b * cells * sizeof(float)),
          "cudaMalloc W");
  check(cudaMalloc(&workspace, workspace_bytes), "cudaMalloc workspace");

  cudaEvent_t start;
  cudaEvent_t stop;
  check(cudaEventCreate(&start), "cudaEventCreate");
  check(cudaEventCreate(&stop), "cudaEventCreate");
  dtw_cuda(batch, output, workspace, workspace_bytes);  // warm-up
  check(cudaDeviceSynchronize(), "warm-up");
  std::vector<float> ms;
  for (int r = 0; r < reps; ++r) {
    check(cudaEventRecord(start), "cudaEventRecord");
    dtw_cuda(batch, output, workspace, workspace_bytes);
    check(cudaEventRecord(stop), "cudaEventRecord");
    check(cudaEventSynchronize(stop), "cudaEventSynchronize");
    float elapsed = 0;
    check(cudaEventElapsedTime(&elapsed, start, stop), "cudaEventElapsedTime");
    ms.push_back(elapsed);
  }
  std::sort(ms.begin(), ms.end());

  // Check matrix 0 against the CPU.
  double gpu_total = 0;
  std::int32_t gpu_length = 0;
  check(cudaMemcpy(&gpu_total, output.total_costs, sizeof gpu_total, cudaMemcpyDeviceToHost), "copy");
  check(cudaMemcpy(&gpu_length, output.path_lengths, sizeof gpu_length, cudaMemcpyDeviceToHost), "copy");
  std::vector<std::int32_t> gpu_path(2 * static_cast<std::size_t>(gpu_length));
  check(cudaMemcpy(gpu_path.data(), output.paths, gpu_path.size() * sizeof(std::int32_t),
                   cudaMemcpyDeviceToHost), "copy");
  DtwOptions options;
  options.accumulation = accumulation;
  const DtwResult cpu = dtw(first, options);
  bool same = cpu.total_cost == gpu_total && cpu.path.size() == static_cast<std::size_t>(gpu_length);
  for (std::size_t k = 0; same && k < cpu.path.size(); ++k)
    same = cpu.path[k].row == gpu_path[2 * k] && cpu.path[k].col == gpu_path[2 * k + 1];

  cudaDeviceProp properties{};
  int device = 0;
  check(cudaGetDevice(&device), "cudaGetDevice");
  check(cudaGetDeviceProperties(&properties, device), "cudaGetDeviceProperties");
  std::printf("dtw_cuda %lld x %lld x %lld, costs %s, accumulation %s%s on %s, %d runs: "
              "min %.2f ms, median %.2f ms, max %.2f ms; matrix 0 %s the CPU (total %.17g, path %d)\n",
              static_cast<long long>(batch_size), static_cast<long long>(n), static_cast<long long>(n),
              std::is_same_v<T, double> ? "float64" : "float32",
              accumulation == Accumulation::Float64 ? "float64" : "float32",
              with_matrices ? ", with W" : "", properties.name, reps, ms.front(), ms[ms.size() / 2],
              ms.back(), same ? "equals" : "DIFFERS FROM", gpu_total, gpu_length);
  cudaFree(costs);
  cudaFree(output.total_costs);
  cudaFree(output.paths);
  cudaFree(output.path_lengths);
  cudaFree(output.path_matrices);
  cudaFree(workspace);
  return same ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::int64_t batch = 64;
  std::int64_t n = 3000;
  int reps = 10;
  bool float32_costs = false;
  bool with_matrices = false;
  auto accumulation = dancepro::align::Accumulation::Float64;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--path-matrices") {
      with_matrices = true;
      continue;
    }
    if (a + 1 >= argc) usage();
    const std::string value = argv[++a];
    if (arg == "--batch") batch = std::atoll(value.c_str());
    else if (arg == "--size") n = std::atoll(value.c_str());
    else if (arg == "--reps") reps = std::atoi(value.c_str());
    else if (arg == "--cost-type" && (value == "float64" || value == "float32")) float32_costs = value == "float32";
    else if (arg == "--dtype" && value == "float32") accumulation = dancepro::align::Accumulation::Float32;
    else if (arg != "--dtype" || value != "float64") usage();
  }
  if (batch < 1 || n < 1 || reps < 1) usage();
  int devices = 0;
  if (cudaGetDeviceCount(&devices) != cudaSuccess || devices == 0) {
    std::fprintf(stderr, "error: no CUDA device\n");
    return 1;
  }
  return float32_costs ? run<float>(batch, n, reps, accumulation, with_matrices)
                       : run<double>(batch, n, reps, accumulation, with_matrices);
}

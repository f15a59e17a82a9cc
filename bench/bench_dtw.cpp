// CPU DTW benchmark: one exact DTW with backtracking on a random rows × cols float64 cost
// (DESIGN §7 baseline: librosa.sequence.dtw, 2,878 × 2,878, warm, 152 ms).
//   bench_dtw [--size N | --rows R --cols C] [--reps K] [--kernel automatic|portable|avx2]
//             [--band R] [--dtype float64|float32]
// Prints the time of each dtw() call (allocation, kernel, backtracking; not the matrix
// generation) as min / median / max over K runs — wall time, and the calling thread's CPU time,
// which a busy shared machine inflates less — and the total cost as a check.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <ctime>
#include <string>
#include <vector>

#include "dancepro/align/dtw.hpp"

namespace {

double thread_cpu_ms() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) * 1e-6;
}

[[noreturn]] void usage() {
  std::fprintf(stderr,
               "usage: bench_dtw [--size N | --rows R --cols C] [--reps K] "
               "[--kernel automatic|portable|avx2] [--band R] [--dtype float64|float32]\n");
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace dancepro::align;
  std::int64_t rows = 2878;
  std::int64_t cols = 2878;
  int reps = 20;
  DtwOptions options;
  std::string kernel = "automatic";
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (a + 1 >= argc) usage();
    const char* value = argv[++a];
    if (arg == "--size") rows = cols = std::atoll(value);
    else if (arg == "--rows") rows = std::atoll(value);
    else if (arg == "--cols") cols = std::atoll(value);
    else if (arg == "--reps") reps = std::atoi(value);
    else if (arg == "--band") options.band = square_band(std::atoll(value));
    else if (arg == "--kernel") kernel = value;
    else if (arg == "--dtype" && std::strcmp(value, "float32") == 0) options.accumulation = Accumulation::Float32;
    else if (arg != "--dtype" || std::strcmp(value, "float64") != 0) usage();
  }
  if (kernel == "portable") options.kernel = DtwKernel::Portable;
  else if (kernel == "avx2") options.kernel = DtwKernel::Avx2;
  else if (kernel != "automatic") usage();
  if (rows < 1 || cols < 1 || reps < 1) usage();

  CostMatrix<double> cost(rows, cols);
  std::mt19937_64 random(42);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (Eigen::Index k = 0; k < cost.size(); ++k) cost.data()[k] = uniform(random);

  std::vector<double> wall_ms;
  std::vector<double> cpu_ms;
  double total = 0;
  std::size_t path_length = 0;
  for (int r = 0; r < reps; ++r) {
    const double cpu_start = thread_cpu_ms();
    const auto start = std::chrono::steady_clock::now();
    const DtwResult result = dtw(cost, options);
    const auto stop = std::chrono::steady_clock::now();
    cpu_ms.push_back(thread_cpu_ms() - cpu_start);
    wall_ms.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
    total = result.total_cost;
    path_length = result.path.size();
  }
  std::sort(wall_ms.begin(), wall_ms.end());
  std::sort(cpu_ms.begin(), cpu_ms.end());
  const std::size_t mid = wall_ms.size() / 2;
  std::printf("dtw %lld x %lld, kernel %s%s, %d runs: wall min %.2f / median %.2f / max %.2f ms "
              "(%.2f ns/cell), thread CPU min %.2f / median %.2f / max %.2f ms; total cost %.17g, "
              "path %zu cells, working memory %.2f MB\n",
              static_cast<long long>(rows), static_cast<long long>(cols), kernel.c_str(),
              options.band ? (" band " + std::to_string(options.band->below)).c_str() : "", reps,
              wall_ms.front(), wall_ms[mid], wall_ms.back(),
              wall_ms[mid] * 1e6 / static_cast<double>(rows * cols), cpu_ms.front(), cpu_ms[mid],
              cpu_ms.back(), total, path_length,
              static_cast<double>(dtw_working_bytes(rows, cols, options.band)) / 1e6);
  return 0;
}

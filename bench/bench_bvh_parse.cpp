// Reads and parses many BVH files over a few threads, as a data loader would: each file is read
// whole and parsed by read_bvh, files are shared out through an atomic counter.
//
//   bench_bvh_parse [--threads N] [--bvh-dir DIR] INPUT...
//
// An INPUT is a .bvh file, a folder (its *.bvh), or a split list (.txt, one dance name a line,
// resolved as DIR/<name>.bvh). Prints files, MB, frames and the time of the parsing itself
// (whole-process time is what the benchmark records, bench/RESULTS.md).
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "dancepro/motion/bvh.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> expand(const std::string& input, const fs::path& bvh_dir) {
  std::vector<fs::path> paths;
  const fs::path path(input);
  if (fs::is_directory(path)) {
    for (const auto& entry : fs::directory_iterator(path))
      if (entry.path().extension() == ".bvh") paths.push_back(entry.path());
  } else if (path.extension() == ".txt") {
    std::ifstream list(path);
    for (std::string name; std::getline(list, name);)
      if (!name.empty()) paths.push_back(bvh_dir / (name + ".bvh"));
  } else {
    paths.push_back(path);
  }
  return paths;
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 2;
  fs::path bvh_dir = ".";
  std::vector<fs::path> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--threads" && i + 1 < argc) {
      threads = std::atoi(argv[++i]);
    } else if (arg == "--bvh-dir" && i + 1 < argc) {
      bvh_dir = argv[++i];
    } else {
      for (auto& p : expand(arg, bvh_dir)) paths.push_back(std::move(p));
    }
  }
  if (paths.empty() || threads < 1) {
    std::fprintf(stderr, "usage: bench_bvh_parse [--threads N] [--bvh-dir DIR] INPUT...\n");
    return 2;
  }

  std::atomic<std::size_t> next{0};
  std::atomic<std::int64_t> frames{0};
  std::atomic<std::uintmax_t> bytes{0};
  std::atomic<bool> failed{false};
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> workers;
  for (int w = 0; w < threads; ++w) {
    workers.emplace_back([&] {
      for (std::size_t i; (i = next++) < paths.size();) {
        try {
          const dancepro::motion::BvhFile bvh = dancepro::motion::read_bvh(paths[i]);
          frames += bvh.frame_count;
          bytes += fs::file_size(paths[i]);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "error: %s\n", e.what());
          failed = true;
        }
      }
    });
  }
  for (auto& worker : workers) worker.join();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double megabytes = static_cast<double>(bytes.load()) / 1e6;
  std::printf("%zu files, %.1f MB, %lld frames, %d thread%s: %.3f s, %.0f MB/s\n", paths.size(),
              megabytes, static_cast<long long>(frames.load()), threads, threads == 1 ? "" : "s",
              seconds, megabytes / seconds);
  return failed ? 1 : 0;
}

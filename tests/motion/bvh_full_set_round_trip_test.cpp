// The long check (ctest label `long`, not in the default run): every one of the 1,020 split
// dances of the full AIST++ set reads, writes and reads back to the same hierarchy and values.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "bvh_comparison.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/motion/bvh.hpp"
#include "support/float_tolerance.hpp"
#include "support/test_paths.hpp"

namespace dancepro::motion {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split_dances() {
  std::vector<std::string> names;
  for (const char* split : {"train", "val", "test"}) {
    std::ifstream list(test::shared_dir() / "data/aistpp/splits" / (std::string(split) + ".txt"));
    for (std::string name; std::getline(list, name);)
      if (!name.empty()) names.push_back(name);
  }
  return names;
}

TEST(BvhFullSet, EverySplitDanceRoundTripsWithinAMicro) {
  DANCEPRO_REQUIRE_FULL_DATA();
  const std::vector<std::string> names = split_dances();
  ASSERT_EQ(names.size(), 1020u);  // DESIGN §3.1: 980 / 20 / 20

  std::atomic<std::size_t> next{0};
  std::atomic<std::int64_t> frames{0};
  std::mutex failures_mutex;
  std::vector<std::string> failures;
  double worst = 0;
  const auto check = [&] {
    for (std::size_t i; (i = next++) < names.size();) {
      const fs::path path = test::full_data_dir() / "bvh" / (names[i] + ".bvh");
      std::string failure;
      double difference = 0;
      try {
        const BvhFile bvh = read_bvh(path);
        const BvhFile back = parse_bvh(format_bvh(bvh), path.string() + " (rewritten)");
        frames += bvh.frame_count;
        if (const auto same = test::same_hierarchy(bvh, back); !same) failure = same.message();
        difference = test::max_value_difference(bvh, back);
        if (difference > 1e-6) failure += " values differ by " + std::to_string(difference);
      } catch (const Error& e) {
        failure = e.what();
      }
      const std::lock_guard lock(failures_mutex);
      worst = std::max(worst, difference);
      if (!failure.empty()) failures.push_back(names[i] + ": " + failure);
    }
  };
  std::thread helper(check);
  check();
  helper.join();

  EXPECT_TRUE(failures.empty()) << failures.size() << " files, first: " << failures.front();
  EXPECT_EQ(frames, 860'330);  // DESIGN §3.2
  RecordProperty("max_value_difference", std::to_string(worst));
  // Tolerance: values written with 6 decimals (±0.5e-6) and read back (one rounding of ≤ 360).
  EXPECT_LE(worst, 0.5e-6 + dancepro::test::rounding_bound(360, {2}, dancepro::test::kFloat64Roundoff));
}

}  // namespace
}  // namespace dancepro::motion

#include "dancepro/io/gzip.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"

namespace dancepro::io {
namespace {

std::vector<std::uint8_t> noisy_steps(std::size_t n) {
  std::mt19937 rng(17);
  std::vector<std::uint8_t> bytes(n);
  for (std::size_t i = 0; i < n; ++i) bytes[i] = static_cast<std::uint8_t>(i % 7 == 0 ? rng() : i / 300);
  return bytes;
}

TEST(Gzip, RoundTripsDataLargerThanOneChunk) {
  const std::vector<std::uint8_t> bytes = noisy_steps(3'000'017);
  const std::vector<std::uint8_t> packed = gzip_compress(bytes);
  EXPECT_LT(packed.size(), bytes.size() / 2);
  EXPECT_EQ(gzip_decompress(packed), bytes);
}

TEST(Gzip, RoundTripsARunThatInflatesFarPastOneOutputChunk) {
  // 9 MB of zeros squeeze into a few kB: the input is used up long before the output is written,
  // so the end of the input is not yet the end of the stream.
  const std::vector<std::uint8_t> zeros(9'000'000, 0);
  const std::vector<std::uint8_t> packed = gzip_compress(zeros);
  EXPECT_LT(packed.size(), 20'000u);
  EXPECT_EQ(gzip_decompress(packed), zeros);
}

TEST(Gzip, RoundTripsNothing) {
  EXPECT_TRUE(gzip_decompress(gzip_compress({})).empty());
}

TEST(Gzip, WritesAStreamThatSystemGunzipReads) {
  const std::string text = "one clock for every dance\n";
  const std::vector<std::uint8_t> packed =
      gzip_compress(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
  // RFC 1952: magic 1f 8b, deflate (8), no flags, mtime 0 — the same bytes for the same input.
  ASSERT_GE(packed.size(), 10u);
  EXPECT_EQ(packed[0], 0x1f);
  EXPECT_EQ(packed[1], 0x8b);
  EXPECT_EQ(packed[2], 8);
  EXPECT_EQ(packed[3], 0);
  EXPECT_EQ(packed[4] | packed[5] | packed[6] | packed[7], 0);
  const auto path = test::output_dir("gzip") / "text.gz";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(packed.data()), static_cast<std::streamsize>(packed.size()));
  std::string out;
  ASSERT_EQ(test::run_command("gzip -dc " + path.string(), &out), 0) << out;
  EXPECT_EQ(out, text);
}

TEST(Gzip, RejectsCorruptTruncatedAndTrailingData) {
  const std::vector<std::uint8_t> bytes = noisy_steps(10'000);
  std::vector<std::uint8_t> packed = gzip_compress(bytes);
  std::vector<std::uint8_t> truncated(packed.begin(), packed.end() - 9);
  EXPECT_THROW(gzip_decompress(truncated), Error);
  std::vector<std::uint8_t> trailing = packed;
  trailing.push_back(0);
  EXPECT_THROW(gzip_decompress(trailing), Error);
  std::vector<std::uint8_t> corrupt = packed;
  corrupt[packed.size() / 2] ^= 0xff;
  EXPECT_THROW(gzip_decompress(corrupt), Error);
  EXPECT_THROW(gzip_decompress(std::vector<std::uint8_t>{'a', 'b', 'c'}), Error);
}

}  // namespace
}  // namespace dancepro::io

// The `dtw` tool (tools/dtw.cpp), run as a user runs it.
#include <gtest/gtest.h>

#include <fstream>
#include <span>
#include <string>
#include <vector>

#include "dancepro/io/npy.hpp"
#include "golden_dtw.hpp"
#include "support/test_paths.hpp"

namespace dancepro::align {
namespace {

using dancepro::test::quoted;

// The path in single quotes, for the shell.
TEST(DtwTool, WritesTheGoldenPathAndPrintsTheTotalCost) {
  const nlohmann::json golden_case = test::golden_dtw_case("band_rand_50x70_librosa_rad0.1");
  const auto out = dancepro::test::output_dir("dtw") / "path.npy";
  std::string output;
  const int status = dancepro::test::run_command(
      quoted(dancepro::test::tool_path("dtw")) + " --band-rad 0.1 --cost " +
          quoted(test::golden_dtw_dir() / golden_case["matrix"]["file"].get<std::string>()) +
          " --out " + quoted(out),
      &output);
  ASSERT_EQ(status, 0) << output;
  EXPECT_EQ(std::stod(output), golden_case["total_cost"].get<double>()) << output;
  const io::NpyArray path = io::read_npy(out);
  EXPECT_EQ(path.dtype, io::DType::Int64);
  EXPECT_EQ(path.shape, (std::vector<std::int64_t>{golden_case["path_len"].get<std::int64_t>(), 2}));
  const Path expected = test::golden_path(golden_case["path"]);
  const std::vector<std::int64_t> values = path.to<std::int64_t>();
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(values[2 * k], expected[k].row) << k;
    EXPECT_EQ(values[2 * k + 1], expected[k].col) << k;
  }
}

TEST(DtwTool, AppliesASquareBand) {
  const nlohmann::json golden_case = test::golden_dtw_case("band_int012_64x64_r4");
  const auto out = dancepro::test::output_dir("dtw") / "path.npy";
  std::string output;
  ASSERT_EQ(dancepro::test::run_command(
                quoted(dancepro::test::tool_path("dtw")) + " --band 4 --cost " +
                    quoted(test::golden_dtw_dir() / golden_case["matrix"]["file"].get<std::string>()) +
                    " --out " + quoted(out),
                &output),
            0)
      << output;
  EXPECT_EQ(output, "27\n");
  EXPECT_EQ(io::read_npy(out).shape[0], golden_case["path_len"].get<std::int64_t>());
}

TEST(DtwTool, AccumulatesAFloat32CostInFloat32WhenAsked) {
  const nlohmann::json golden_case = test::golden_dtw_case("f32_rand_300x300");
  const CostMatrix<float> cost = test::golden_cost_f32(golden_case);
  const auto dir = dancepro::test::output_dir("dtw");
  const std::int64_t shape[] = {cost.rows(), cost.cols()};
  io::write_npy<float>(dir / "cost.npy", std::span<const float>(cost.data(), cost.size()), shape);
  std::string output;
  ASSERT_EQ(dancepro::test::run_command(quoted(dancepro::test::tool_path("dtw")) +
                                            " --dtype float32 --cost " + quoted(dir / "cost.npy") +
                                            " --out " + quoted(dir / "path.npy"),
                                        &output),
            0)
      << output;
  const nlohmann::json& f32 = golden_case["float32_accumulation"];
  EXPECT_EQ(std::stod(output), f32["total_cost_f32"].get<double>()) << output;
  EXPECT_EQ(io::read_npy(dir / "path.npy").to<std::int64_t>(),
            io::read_npy(test::golden_dtw_dir() / f32["path"].get<std::string>()).to<std::int64_t>());
}

TEST(DtwTool, RejectsANon2DCostAndWritesNothing) {
  const auto dir = dancepro::test::output_dir("dtw");
  const double values[] = {1, 2, 3};
  const std::int64_t shape[] = {3};
  io::write_npy<double>(dir / "vector.npy", values, shape);
  std::string output;
  const int status = dancepro::test::run_command(
      quoted(dancepro::test::tool_path("dtw")) + " --cost " + quoted(dir / "vector.npy") +
          " --out " + quoted(dir / "path.npy"),
      &output);
  EXPECT_EQ(status, 2);
  EXPECT_NE(output.find("error: "), std::string::npos) << output;
  EXPECT_NE(output.find("2-D"), std::string::npos) << output;
  EXPECT_FALSE(std::filesystem::exists(dir / "path.npy"));
}

// Runs `dtw ARGUMENTS`; the exit code, with stdout and stderr in `output`.
int run_dtw_tool(const std::string& arguments, std::string* output) {
  return dancepro::test::run_command(quoted(dancepro::test::tool_path("dtw")) + " " + arguments, output);
}

TEST(DtwTool, AnOverflowingCostIsABadInputNotAnInternalError) {
  // Issue 16, defect 2: "internal error: DTW backtracking left the matrix", exit 1.
  const auto dir = dancepro::test::output_dir("dtw");
  const std::vector<double> values(20 * 30, 1e308);
  const std::int64_t shape[] = {20, 30};
  io::write_npy<double>(dir / "big.npy", values, shape);
  std::string output;
  EXPECT_EQ(run_dtw_tool("--cost " + quoted(dir / "big.npy") + " --out " + quoted(dir / "path.npy"), &output), 2);
  EXPECT_EQ(output.rfind("error: " + (dir / "big.npy").string() + ": dtw: the accumulated cost overflows float64", 0), 0u)
      << output;
  EXPECT_FALSE(std::filesystem::exists(dir / "path.npy"));
}

TEST(DtwTool, AHeaderClaimingMoreThanTheFileHoldsIsRefusedBeforeAllocating) {
  // Issue 16, defect 4: a header claiming 2^32 x 2^32 (0 in 64 bits) gave "out of memory".
  const auto dir = dancepro::test::output_dir("dtw");
  std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (4294967296, 4294967296), }";
  header.append((64 - (10 + header.size() + 1) % 64) % 64, ' ');
  header += '\n';
  std::ofstream file(dir / "huge.npy", std::ios::binary);
  file << std::string("\x93NUMPY\x01\x00", 8) << static_cast<char>(header.size()) << '\0' << header
       << std::string(64, '\0');
  file.close();
  std::string output;
  EXPECT_EQ(run_dtw_tool("--cost " + quoted(dir / "huge.npy") + " --out " + quoted(dir / "path.npy"), &output), 2);
  EXPECT_EQ(output.rfind("error: " + (dir / "huge.npy").string() + ": the shape (4294967296, 4294967296)", 0), 0u)
      << output;
  EXPECT_NE(output.find("more than 2^63 - 1 bytes"), std::string::npos) << output;
}

TEST(DtwTool, AnUnknownFlagIsReportedBeforeTheMissingOnes) {
  // Issue 16, defect 11: "--cost is required" hid the mistyped flag.
  std::string output;
  EXPECT_EQ(run_dtw_tool("--bnad 3", &output), 2);
  EXPECT_EQ(output, "error: The following arguments were not expected: --bnad 3\n");
}

}  // namespace
}  // namespace dancepro::align

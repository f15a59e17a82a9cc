#include "dancepro/nn/safetensors.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"

namespace dancepro::nn {
namespace {

std::uint64_t little_endian_u64(const std::string& bytes) {
  std::uint64_t n = 0;
  for (int i = 7; i >= 0; --i) n = (n << 8) | static_cast<unsigned char>(bytes[static_cast<std::size_t>(i)]);
  return n;
}

TensorFile sample() {
  torch::manual_seed(4);
  TensorFile file;
  file.tensors = {{"conv.weight", torch::randn({4, 3, 2})},
                  {"steps", torch::tensor({7, -3}, torch::kLong)},
                  {"half", torch::randn({5}).to(torch::kBFloat16)},
                  {"flags", torch::tensor({true, false, true})},
                  {"scalar", torch::tensor(2.5, torch::kFloat64)},
                  {"empty", torch::zeros({0, 3})}};
  file.metadata = {{"dancepro.config", "model:\n  kernel: 32\n"}, {"note", "ünïcode"}};
  return file;
}

TEST(Safetensors, RoundTripsTensorsOfEveryKindAndTheMetadata) {
  const TensorFile original = sample();
  const std::filesystem::path path = test::output_dir("safetensors_round_trip") / "m.safetensors";
  write_tensor_file(path, original);
  const TensorFile back = read_tensor_file(path);
  EXPECT_EQ(back.metadata, original.metadata);
  ASSERT_EQ(back.tensors.size(), original.tensors.size());
  for (const auto& [name, tensor] : original.tensors) {
    const auto found = std::find_if(back.tensors.begin(), back.tensors.end(),
                                    [&](const auto& t) { return t.first == name; });
    ASSERT_NE(found, back.tensors.end()) << name;
    EXPECT_EQ(found->second.scalar_type(), tensor.scalar_type()) << name;
    EXPECT_TRUE(torch::equal(found->second, tensor)) << name;
  }
}

TEST(Safetensors, WritesTheLayoutThatSafetensorsReadersExpect) {
  const std::string bytes = serialize_tensors(sample());
  const std::uint64_t n = little_endian_u64(bytes);
  ASSERT_LE(8 + n, bytes.size());
  EXPECT_EQ(n % 8, 0u);  // the reference writer pads the header with spaces to 8 bytes
  const std::string json_text = bytes.substr(8, n);
  EXPECT_EQ(json_text.front(), '{');
  const nlohmann::json header = nlohmann::json::parse(json_text);
  EXPECT_EQ(header["__metadata__"]["note"], "ünïcode");

  const nlohmann::json& weight = header["conv.weight"];
  EXPECT_EQ(weight["dtype"], "F32");
  EXPECT_EQ(weight["shape"], nlohmann::json::array({4, 3, 2}));
  EXPECT_EQ(header["steps"]["dtype"], "I64");
  EXPECT_EQ(header["half"]["dtype"], "BF16");
  EXPECT_EQ(header["flags"]["dtype"], "BOOL");
  EXPECT_EQ(header["scalar"]["shape"], nlohmann::json::array());

  // The offsets tile the buffer from 0 to its end, each tensor its raw little-endian bytes.
  std::vector<std::pair<std::uint64_t, std::uint64_t>> spans;
  for (const auto& [name, info] : header.items())
    if (name != "__metadata__") spans.emplace_back(info["data_offsets"][0], info["data_offsets"][1]);
  std::sort(spans.begin(), spans.end());
  std::uint64_t end = 0;
  for (const auto& [b, e] : spans) {
    EXPECT_EQ(b, end);
    end = e;
  }
  EXPECT_EQ(8 + n + end, bytes.size());

  const std::uint64_t begin = header["conv.weight"]["data_offsets"][0];
  const torch::Tensor expected = sample().tensors[0].second;
  float first = 0;
  std::memcpy(&first, bytes.data() + 8 + n + begin, sizeof first);
  EXPECT_EQ(first, expected.view(-1)[0].item<float>());
}

TEST(Safetensors, ReadsTheReferenceImplementationsExample) {
  // The example file of the safetensors crate's documentation (SafeTensors::deserialize).
  const std::string header = R"({"test":{"dtype":"I32","shape":[2,2],"data_offsets":[0,16]}})";
  std::string bytes = std::string("<\0\0\0\0\0\0\0", 8) + header + std::string(16, '\0');
  ASSERT_EQ(header.size(), 0x3cu);
  const TensorFile file = parse_tensors(bytes, "example");
  ASSERT_EQ(file.tensors.size(), 1u);
  EXPECT_EQ(file.tensors[0].first, "test");
  EXPECT_TRUE(torch::equal(file.tensors[0].second, torch::zeros({2, 2}, torch::kInt)));
}

TEST(Safetensors, RejectsATruncatedFile) {
  const std::string bytes = serialize_tensors(sample());
  EXPECT_THROW(parse_tensors(bytes.substr(0, bytes.size() - 1), "cut"), Error);
  EXPECT_THROW(parse_tensors(bytes.substr(0, 5), "cut"), Error);
}

// A file of `header` (shorter than 256 bytes) and `buffer_bytes` zero bytes.
std::string file_with_header(const std::string& header, std::size_t buffer_bytes) {
  return std::string(1, static_cast<char>(header.size())) + std::string(7, '\0') + header +
         std::string(buffer_bytes, '\0');
}

TEST(Safetensors, RejectsAGapBetweenTensors) {
  const std::string header = R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[4,8]}})";
  EXPECT_THROW(parse_tensors(file_with_header(header, 8), "gap"), Error);
}

TEST(Safetensors, RejectsOffsetsThatDisagreeWithTheShape) {
  const std::string header = R"({"a":{"dtype":"F32","shape":[3],"data_offsets":[0,8]}})";
  EXPECT_THROW(parse_tensors(file_with_header(header, 8), "short"), Error);
}

TEST(Safetensors, RejectsAnUnknownDtype) {
  const std::string header = R"({"a":{"dtype":"F8_E4M3","shape":[1],"data_offsets":[0,1]}})";
  EXPECT_THROW(parse_tensors(file_with_header(header, 1), "fp8"), Error);
}

TEST(Safetensors, RejectsAHeaderLongerThanTheFile) {
  EXPECT_THROW(parse_tensors(std::string("\xff\0\0\0\0\0\0\0{}", 10), "long"), Error);
}

TEST(Safetensors, RejectsDuplicateNamesWhenWriting) {
  TensorFile file;
  file.tensors = {{"a", torch::zeros({1})}, {"a", torch::ones({1})}};
  EXPECT_THROW(serialize_tensors(file), Error);
}

}  // namespace
}  // namespace dancepro::nn

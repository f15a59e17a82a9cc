// Tensors in the safetensors layout (github.com/huggingface/safetensors, "Format"): a file any
// LibTorch, PyTorch or safetensors reader can load, whatever version wrote it.
//
//   8 bytes        N, the header length, unsigned little-endian
//   N bytes        a UTF-8 JSON object: per tensor {"dtype": "F32", "shape": [..],
//                  "data_offsets": [begin, end]} (byte offsets into the buffer), and an optional
//                  "__metadata__" map of string to string; padded with spaces to 8-byte alignment
//   rest           the buffer: each tensor's raw little-endian bytes, row-major, back to back,
//                  covering the buffer exactly
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <torch/types.h>

namespace dancepro::nn {

struct TensorFile {
  std::vector<std::pair<std::string, torch::Tensor>> tensors;  // on the CPU, contiguous
  std::map<std::string, std::string> metadata;
};

// The file's bytes. Tensors may live on any device and in any layout; each is copied to the
// CPU and packed. Names must be unique and not "__metadata__". Supported dtypes: F64, F32, F16,
// BF16, I64, I32, I16, I8, U8, BOOL (dancepro::Error otherwise).
std::string serialize_tensors(const TensorFile& contents);
// Writes serialize_tensors(contents) through io::AtomicFile (complete or absent).
void write_tensor_file(const std::filesystem::path& path, const TensorFile& contents);

// Parses the bytes of a safetensors file; `origin` names it in errors. Throws dancepro::Error
// for a truncated or malformed header, an unknown dtype, offsets that overlap, leave gaps or
// disagree with dtype × shape, and a buffer that the offsets do not cover exactly.
TensorFile parse_tensors(std::string_view bytes, const std::string& origin);
TensorFile read_tensor_file(const std::filesystem::path& path);

}  // namespace dancepro::nn

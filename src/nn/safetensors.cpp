#include "dancepro/nn/safetensors.hpp"

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <tuple>

#include "dancepro/io/atomic_file.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::nn {
namespace {

// The format stores little-endian bytes; this writes and reads memory as it is.
static_assert(std::endian::native == std::endian::little,
              "the safetensors writer/reader assumes a little-endian host");

constexpr std::uint64_t kMaxHeaderBytes = 100'000'000;  // the reference reader's limit
constexpr const char* kMetadataKey = "__metadata__";

struct DtypeName {
  torch::ScalarType type;
  const char* name;
};
constexpr std::array<DtypeName, 10> kDtypes{{{torch::kFloat64, "F64"},
                                             {torch::kFloat32, "F32"},
                                             {torch::kFloat16, "F16"},
                                             {torch::kBFloat16, "BF16"},
                                             {torch::kInt64, "I64"},
                                             {torch::kInt32, "I32"},
                                             {torch::kInt16, "I16"},
                                             {torch::kInt8, "I8"},
                                             {torch::kUInt8, "U8"},
                                             {torch::kBool, "BOOL"}}};

const char* dtype_name(torch::ScalarType type, const std::string& tensor) {
  for (const auto& d : kDtypes)
    if (d.type == type) return d.name;
  throw Error(tensor + ": dtype " + std::string(c10::toString(type)) +
              " has no safetensors equivalent here");
}

torch::ScalarType dtype_of(const std::string& name, const std::string& origin,
                           const std::string& tensor) {
  for (const auto& d : kDtypes)
    if (name == d.name) return d.type;
  throw Error(origin, "tensor '" + tensor + "': unsupported dtype '" + name + "'");
}

std::uint64_t read_u64_le(std::string_view bytes) {
  std::uint64_t value = 0;
  for (int i = 7; i >= 0; --i)
    value = (value << 8) | static_cast<unsigned char>(bytes[static_cast<std::size_t>(i)]);
  return value;
}

void append_u64_le(std::string& out, std::uint64_t value) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

std::uint64_t as_offset(const nlohmann::json& value, const std::string& origin,
                        const std::string& what) {
  if (!value.is_number_unsigned()) throw Error(origin, what + ": expected a non-negative integer");
  return value.get<std::uint64_t>();
}

}  // namespace

std::string serialize_tensors(const TensorFile& contents) {
  // As the reference writer: widest dtypes first, then by name, so every tensor is aligned to
  // its element size (the header is padded to 8 bytes).
  std::vector<std::pair<std::string, torch::Tensor>> tensors;
  std::set<std::string> names;
  for (const auto& [name, tensor] : contents.tensors) {
    if (name == kMetadataKey || !names.insert(name).second)
      throw Error("tensor name '" + name + "' is reserved or used twice");
    tensors.emplace_back(name, tensor.detach().to(torch::kCPU).contiguous());
  }
  std::stable_sort(tensors.begin(), tensors.end(), [](const auto& a, const auto& b) {
    if (a.second.element_size() != b.second.element_size())
      return a.second.element_size() > b.second.element_size();
    return a.first < b.first;
  });

  nlohmann::json header = nlohmann::json::object();
  std::uint64_t offset = 0;
  for (const auto& [name, tensor] : tensors) {
    const auto bytes = static_cast<std::uint64_t>(tensor.numel()) * tensor.element_size();
    header[name] = {{"dtype", dtype_name(tensor.scalar_type(), name)},
                    {"shape", tensor.sizes().vec()},
                    {"data_offsets", {offset, offset + bytes}}};
    offset += bytes;
  }
  if (!contents.metadata.empty()) header[kMetadataKey] = contents.metadata;

  std::string json = header.dump();
  json.append((8 - json.size() % 8) % 8, ' ');
  std::string out;
  out.reserve(8 + json.size() + offset);
  append_u64_le(out, json.size());
  out += json;
  for (const auto& [name, tensor] : tensors)
    out.append(static_cast<const char*>(tensor.data_ptr()),
               static_cast<std::size_t>(tensor.numel()) * tensor.element_size());
  return out;
}

void write_tensor_file(const std::filesystem::path& path, const TensorFile& contents) {
  io::write_file_atomically(path, serialize_tensors(contents));
}

TensorFile parse_tensors(std::string_view bytes, const std::string& origin) {
  if (bytes.size() < 8) throw Error(origin, "not a safetensors file: shorter than 8 bytes");
  const std::uint64_t header_size = read_u64_le(bytes);
  if (header_size > kMaxHeaderBytes || header_size > bytes.size() - 8)
    throw Error(origin, "not a safetensors file: header length " + std::to_string(header_size) +
                            " exceeds the file (" + std::to_string(bytes.size()) + " bytes)");
  const std::string_view json_text = bytes.substr(8, header_size);
  const std::string_view buffer = bytes.substr(8 + header_size);
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(origin, std::string("malformed safetensors header: ") + e.what());
  }
  if (!header.is_object()) throw Error(origin, "malformed safetensors header: not a JSON object");

  struct Entry {
    std::string name;
    torch::ScalarType dtype;
    std::vector<std::int64_t> shape;
    std::uint64_t begin, end;
  };
  std::vector<Entry> entries;
  TensorFile out;
  for (const auto& [name, info] : header.items()) {
    if (name == kMetadataKey) {
      if (!info.is_object()) throw Error(origin, "__metadata__ must be a map of strings");
      for (const auto& [key, value] : info.items()) {
        if (!value.is_string()) throw Error(origin, "__metadata__." + key + ": expected a string");
        out.metadata[key] = value.get<std::string>();
      }
      continue;
    }
    const std::string what = "tensor '" + name + "'";
    if (!info.is_object() || !info.contains("dtype") || !info["dtype"].is_string() ||
        !info.contains("shape") || !info["shape"].is_array() || !info.contains("data_offsets") ||
        !info["data_offsets"].is_array() || info["data_offsets"].size() != 2)
      throw Error(origin, what + ": expected {\"dtype\", \"shape\", \"data_offsets\": [begin, end]}");
    Entry entry{name, dtype_of(info["dtype"].get<std::string>(), origin, name), {}, 0, 0};
    std::uint64_t numel = 1;
    for (const auto& dim : info["shape"]) {
      const std::uint64_t size = as_offset(dim, origin, what + " shape");
      if (size != 0 && numel > (std::uint64_t{1} << 62) / size)
        throw Error(origin, what + ": shape overflows");
      numel *= size;
      entry.shape.push_back(static_cast<std::int64_t>(size));
    }
    entry.begin = as_offset(info["data_offsets"][0], origin, what + " data_offsets");
    entry.end = as_offset(info["data_offsets"][1], origin, what + " data_offsets");
    if (entry.end < entry.begin || entry.end - entry.begin != numel * c10::elementSize(entry.dtype))
      throw Error(origin, what + ": data_offsets [" + std::to_string(entry.begin) + ", " +
                              std::to_string(entry.end) + ") disagree with dtype and shape");
    entries.push_back(std::move(entry));
  }

  // The offsets must tile the buffer: sorted, no gap, no overlap, up to its last byte.
  std::sort(entries.begin(), entries.end(),
            [](const Entry& a, const Entry& b) { return std::tie(a.begin, a.end) < std::tie(b.begin, b.end); });
  std::uint64_t covered = 0;
  for (const Entry& e : entries) {
    if (e.begin != covered)
      throw Error(origin, "tensor '" + e.name + "': data starts at byte " +
                              std::to_string(e.begin) + ", expected " + std::to_string(covered) +
                              " (tensors must be packed without gaps or overlaps)");
    covered = e.end;
  }
  if (covered != buffer.size())
    throw Error(origin, "the tensors cover " + std::to_string(covered) + " bytes of a " +
                            std::to_string(buffer.size()) + "-byte buffer");

  for (const Entry& e : entries) {
    torch::Tensor tensor = torch::empty(e.shape, torch::TensorOptions().dtype(e.dtype));
    if (e.end > e.begin) std::memcpy(tensor.data_ptr(), buffer.data() + e.begin, e.end - e.begin);
    out.tensors.emplace_back(e.name, std::move(tensor));
  }
  return out;
}

TensorFile read_tensor_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string(), "cannot open");
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw Error(path.string(), "read failed");
  return parse_tensors(bytes, path.string());
}

}  // namespace dancepro::nn

#include "dancepro/io/npy.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>

#include "dancepro/io/atomic_file.hpp"
#include "dancepro/io/error.hpp"

static_assert(std::endian::native == std::endian::little,
              "dancepro reads and writes .npy assuming a little-endian host");

namespace dancepro::io {
namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr std::size_t kMagicSize = 6;

struct DTypeInfo {
  DType dtype;
  char kind;  // numpy kind character: b, i, u, f
  std::size_t size;
};

constexpr DTypeInfo kDTypes[] = {
    {DType::Bool, 'b', 1},    {DType::Int8, 'i', 1},    {DType::UInt8, 'u', 1},
    {DType::Int16, 'i', 2},   {DType::UInt16, 'u', 2},  {DType::Int32, 'i', 4},
    {DType::UInt32, 'u', 4},  {DType::Int64, 'i', 8},   {DType::UInt64, 'u', 8},
    {DType::Float16, 'f', 2}, {DType::Float32, 'f', 4}, {DType::Float64, 'f', 8},
};

const DTypeInfo& info(DType dtype) {
  for (const auto& i : kDTypes)
    if (i.dtype == dtype) return i;
  throw std::logic_error("unknown DType");
}

std::string shape_text(std::span<const std::int64_t> shape) {
  std::string text = "(";
  for (std::size_t k = 0; k < shape.size(); ++k) text += (k ? ", " : "") + std::to_string(shape[k]);
  return text + (shape.size() == 1 ? ",)" : ")");
}

// The header is a Python dict literal; numpy writes it in one fixed shape, but hand-made files
// vary in spacing and key order, so this reads it with a small tolerant scanner.
struct Header {
  std::string descr;
  bool fortran_order = false;
  std::vector<std::int64_t> shape;
};

std::optional<std::string> dict_value(const std::string& text, const std::string& key) {
  for (char quote : {'\'', '"'}) {
    const std::string needle = quote + key + quote;
    auto at = text.find(needle);
    if (at == std::string::npos) continue;
    at = text.find(':', at + needle.size());
    if (at == std::string::npos) return std::nullopt;
    ++at;
    while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at]))) ++at;
    if (at >= text.size()) return std::nullopt;
    if (text[at] == '\'' || text[at] == '"') {
      const auto end = text.find(text[at], at + 1);
      if (end == std::string::npos) return std::nullopt;
      return text.substr(at + 1, end - at - 1);
    }
    if (text[at] == '(') {
      const auto end = text.find(')', at);
      if (end == std::string::npos) return std::nullopt;
      return text.substr(at, end - at + 1);
    }
    auto end = at;
    while (end < text.size() && std::isalnum(static_cast<unsigned char>(text[end]))) ++end;
    return text.substr(at, end - at);
  }
  return std::nullopt;
}

Header parse_header(const std::string& text, const std::string& source) {
  Header header;
  const auto descr = dict_value(text, "descr");
  const auto fortran = dict_value(text, "fortran_order");
  const auto shape = dict_value(text, "shape");
  if (!descr || !fortran || !shape) throw Error(source, "malformed .npy header: " + text);
  header.descr = *descr;
  if (*fortran == "True") header.fortran_order = true;
  else if (*fortran != "False") throw Error(source, "malformed fortran_order in .npy header");
  std::string dims = shape->substr(1, shape->size() - 2);
  std::replace(dims.begin(), dims.end(), ',', ' ');
  std::istringstream in(dims);
  std::string token;
  while (in >> token) {
    std::int64_t n = 0;
    try {
      std::size_t used = 0;
      n = std::stoll(token, &used);
      if (used != token.size() || n < 0) throw std::invalid_argument(token);
    } catch (const std::exception&) {
      throw Error(source, "malformed shape in .npy header: " + *shape);
    }
    header.shape.push_back(n);
  }
  return header;
}

// Bytes of an array of `shape` and `element_size`, or an Error naming the limit when the count
// overflows: elements and bytes must both fit in a signed 64-bit integer (what the shape, an
// Eigen index and a file offset hold).
std::size_t checked_byte_count(std::span<const std::int64_t> shape, std::size_t element_size,
                               const std::string& source) {
  constexpr auto kLimit = std::numeric_limits<std::int64_t>::max();
  std::int64_t bytes = static_cast<std::int64_t>(element_size);
  for (const std::int64_t n : shape) {
    if (n < 0) throw Error(source, "negative dimension " + std::to_string(n) + " in the shape");
    if (n != 0 && bytes > kLimit / n)
      throw Error(source, "the shape " + shape_text(shape) + " of " + std::to_string(element_size) +
                              "-byte elements holds more than 2^63 - 1 bytes");
    bytes *= n;
  }
  return static_cast<std::size_t>(bytes);
}

void byteswap_elements(std::vector<std::byte>& bytes, std::size_t element_size) {
  for (std::size_t i = 0; i + element_size <= bytes.size(); i += element_size)
    std::reverse(bytes.begin() + static_cast<std::ptrdiff_t>(i),
                 bytes.begin() + static_cast<std::ptrdiff_t>(i + element_size));
}

// Fortran order → C order: element (i0, …, in) sits at Σ i_k·Π_{m<k} d_m in the source.
std::vector<std::byte> fortran_to_c(const std::vector<std::byte>& src,
                                    const std::vector<std::int64_t>& shape, std::size_t esize) {
  const auto rank = shape.size();
  const std::int64_t count = std::accumulate(shape.begin(), shape.end(), std::int64_t{1},
                                             std::multiplies<>());
  std::vector<std::byte> dst(src.size());
  std::vector<std::int64_t> index(rank, 0), fstride(rank, 1);
  for (std::size_t k = 1; k < rank; ++k) fstride[k] = fstride[k - 1] * shape[k - 1];
  for (std::int64_t c = 0; c < count; ++c) {
    std::int64_t f = 0;
    for (std::size_t k = 0; k < rank; ++k) f += index[k] * fstride[k];
    std::memcpy(&dst[static_cast<std::size_t>(c) * esize],
                &src[static_cast<std::size_t>(f) * esize], esize);
    for (std::size_t k = rank; k-- > 0;) {  // advance the C-order index, last axis fastest
      if (++index[k] < shape[k]) break;
      index[k] = 0;
    }
  }
  return dst;
}

double half_to_double(std::uint16_t h) {
  const int sign = (h >> 15) & 1, exponent = (h >> 10) & 0x1f, mantissa = h & 0x3ff;
  double value;
  if (exponent == 0) value = std::ldexp(mantissa, -24);
  else if (exponent == 31) value = mantissa ? std::nan("") : INFINITY;
  else value = std::ldexp(mantissa + 1024, exponent - 25);
  return sign ? -value : value;
}

template <class T, class S>
void convert_from(const std::vector<std::byte>& bytes, std::vector<T>& out) {
  for (std::size_t i = 0; i < out.size(); ++i) {
    S s;
    std::memcpy(&s, &bytes[i * sizeof(S)], sizeof(S));
    out[i] = static_cast<T>(s);
  }
}

// Every file this project writes holds features, costs, paths or alignments, where NaN or inf
// means an overflow upstream: refused here, so that no tool writes one silently.
void require_finite(DType dtype, const void* data, std::size_t count) {
  const auto fail = [](std::size_t i, double value) {
    throw Error("refusing to write a non-finite value (element " + std::to_string(i) + " is " +
                std::to_string(value) + ")");
  };
  if (dtype == DType::Float32) {
    const auto* values = static_cast<const float*>(data);
    for (std::size_t i = 0; i < count; ++i)
      if (!std::isfinite(values[i])) fail(i, values[i]);
  } else if (dtype == DType::Float64) {
    const auto* values = static_cast<const double*>(data);
    for (std::size_t i = 0; i < count; ++i)
      if (!std::isfinite(values[i])) fail(i, values[i]);
  } else if (dtype == DType::Float16) {
    const auto* values = static_cast<const std::uint16_t*>(data);
    for (std::size_t i = 0; i < count; ++i)
      if ((values[i] & 0x7c00) == 0x7c00) fail(i, half_to_double(values[i]));
  }
}

}  // namespace

std::size_t dtype_size(DType dtype) { return info(dtype).size; }

std::string dtype_descr(DType dtype) {
  const auto& i = info(dtype);
  return std::string(1, i.kind) + std::to_string(i.size);
}

std::int64_t NpyArray::size() const {
  return std::accumulate(shape.begin(), shape.end(), std::int64_t{1}, std::multiplies<>());
}

template <class T> std::vector<T> NpyArray::to() const {
  std::vector<T> out(static_cast<std::size_t>(size()));
  switch (dtype) {
    case DType::Bool: convert_from<T, std::uint8_t>(bytes, out); break;
    case DType::Int8: convert_from<T, std::int8_t>(bytes, out); break;
    case DType::UInt8: convert_from<T, std::uint8_t>(bytes, out); break;
    case DType::Int16: convert_from<T, std::int16_t>(bytes, out); break;
    case DType::UInt16: convert_from<T, std::uint16_t>(bytes, out); break;
    case DType::Int32: convert_from<T, std::int32_t>(bytes, out); break;
    case DType::UInt32: convert_from<T, std::uint32_t>(bytes, out); break;
    case DType::Int64: convert_from<T, std::int64_t>(bytes, out); break;
    case DType::UInt64: convert_from<T, std::uint64_t>(bytes, out); break;
    case DType::Float32: convert_from<T, float>(bytes, out); break;
    case DType::Float64: convert_from<T, double>(bytes, out); break;
    case DType::Float16:
      for (std::size_t i = 0; i < out.size(); ++i) {
        std::uint16_t h;
        std::memcpy(&h, &bytes[2 * i], 2);
        out[i] = static_cast<T>(half_to_double(h));
      }
      break;
  }
  return out;
}

template std::vector<float> NpyArray::to<float>() const;
template std::vector<double> NpyArray::to<double>() const;
template std::vector<std::int64_t> NpyArray::to<std::int64_t>() const;
template std::vector<std::int32_t> NpyArray::to<std::int32_t>() const;
template std::vector<std::uint8_t> NpyArray::to<std::uint8_t>() const;
template std::vector<std::int16_t> NpyArray::to<std::int16_t>() const;

NpyArray parse_npy(std::span<const std::byte> file, const std::string& source) {
  if (file.size() < kMagicSize + 4 || std::memcmp(file.data(), kMagic, kMagicSize) != 0)
    throw Error(source, "not a .npy file (bad magic)");
  const auto major = static_cast<unsigned>(file[6]);
  std::size_t header_len = 0, offset = 0;
  if (major == 1) {
    header_len = static_cast<std::size_t>(file[8]) | static_cast<std::size_t>(file[9]) << 8;
    offset = 10;
  } else if (major == 2 || major == 3) {
    if (file.size() < 12) throw Error(source, "truncated .npy header");
    for (int k = 0; k < 4; ++k) header_len |= static_cast<std::size_t>(file[8 + k]) << (8 * k);
    offset = 12;
  } else {
    throw Error(source, "unsupported .npy format version " + std::to_string(major));
  }
  if (file.size() < offset + header_len) throw Error(source, "truncated .npy header");
  const std::string text(reinterpret_cast<const char*>(file.data() + offset), header_len);
  const Header header = parse_header(text, source);

  const std::string& d = header.descr;
  if (d.size() < 3) throw Error(source, "unsupported .npy dtype '" + d + "'");
  const char order = d[0], kind = d[1];
  const std::string size_text = d.substr(2);
  const DTypeInfo* found = nullptr;
  for (const auto& i : kDTypes)
    if (i.kind == kind && std::to_string(i.size) == size_text) found = &i;
  if (!found || (order != '<' && order != '>' && order != '|' && order != '='))
    throw Error(source, "unsupported .npy dtype '" + d + "'");

  NpyArray array;
  array.dtype = found->dtype;
  array.shape = header.shape;
  // The header is untrusted: its shape's product may wrap around (2^32 x 2^32 is 0 in 64 bits)
  // and must be checked before anything is sized from it. The data must then be in the file.
  const std::size_t bytes_needed = checked_byte_count(header.shape, found->size, source);
  const std::size_t data_offset = offset + header_len;
  if (file.size() - data_offset < bytes_needed)
    throw Error(source, "truncated .npy data: expected " + std::to_string(bytes_needed) +
                            " bytes, found " + std::to_string(file.size() - data_offset));
  array.bytes.assign(file.begin() + static_cast<std::ptrdiff_t>(data_offset),
                     file.begin() + static_cast<std::ptrdiff_t>(data_offset + bytes_needed));
  if (order == '>' && found->size > 1) byteswap_elements(array.bytes, found->size);
  if (header.fortran_order && array.shape.size() > 1)
    array.bytes = fortran_to_c(array.bytes, array.shape, found->size);
  return array;
}

NpyArray read_npy(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string(), "cannot open file");
  std::vector<std::byte> bytes;
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size < 0) throw Error(path.string(), "cannot read file");
  bytes.resize(static_cast<std::size_t>(size));
  in.seekg(0);
  in.read(reinterpret_cast<char*>(bytes.data()), size);
  if (!in) throw Error(path.string(), "cannot read file");
  return parse_npy(bytes, path.string());
}

std::vector<std::byte> serialize_npy(DType dtype, std::span<const std::int64_t> shape,
                                     const void* data) {
  std::string header = "{'descr': '" + std::string(info(dtype).size == 1 ? "|" : "<") +
                       dtype_descr(dtype) + "', 'fortran_order': False, 'shape': (";
  for (std::size_t k = 0; k < shape.size(); ++k) {
    header += std::to_string(shape[k]);
    if (shape.size() == 1 || k + 1 < shape.size()) header += ",";
    if (k + 1 < shape.size()) header += " ";
  }
  header += "), }";
  // numpy pads with spaces so that the data starts on a 64-byte boundary, ending in '\n'.
  const std::size_t unpadded = kMagicSize + 4 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';

  const std::size_t data_size = checked_byte_count(shape, dtype_size(dtype), std::string());
  require_finite(dtype, data, data_size / dtype_size(dtype));
  std::vector<std::byte> out(kMagicSize + 4 + header.size() + data_size);
  std::memcpy(out.data(), kMagic, kMagicSize);
  out[6] = std::byte{1};
  out[7] = std::byte{0};
  out[8] = static_cast<std::byte>(header.size() & 0xff);
  out[9] = static_cast<std::byte>(header.size() >> 8);
  std::memcpy(out.data() + 10, header.data(), header.size());
  if (data_size) std::memcpy(out.data() + 10 + header.size(), data, data_size);
  return out;
}

void write_npy(const std::filesystem::path& path, DType dtype,
               std::span<const std::int64_t> shape, const void* data) {
  std::vector<std::byte> bytes;
  try {
    bytes = serialize_npy(dtype, shape, data);
  } catch (const Error& e) {
    if (!e.file().empty()) throw;
    throw Error(path.string(), e.message());
  }
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()),
                                               bytes.size()));
}

}  // namespace dancepro::io

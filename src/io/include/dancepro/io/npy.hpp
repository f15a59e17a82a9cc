// NumPy .npy files (format versions 1–3): the interchange format of `features`, `dtw`, the
// goldens and the ground-truth alignments, so that Python users need no bindings.
//
// Reading accepts any byte order and C or Fortran order and returns C-order, native-endian data;
// writing produces version 1.0, little-endian, C order — what `np.save` writes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace dancepro::io {

enum class DType { Bool, Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float16,
                   Float32, Float64 };

// Size in bytes of one element; its numpy descr without byte order ("f4", "i8", ...).
std::size_t dtype_size(DType dtype);
std::string dtype_descr(DType dtype);

template <class T> constexpr DType dtype_of();
template <> constexpr DType dtype_of<bool>() { return DType::Bool; }
template <> constexpr DType dtype_of<std::int8_t>() { return DType::Int8; }
template <> constexpr DType dtype_of<std::uint8_t>() { return DType::UInt8; }
template <> constexpr DType dtype_of<std::int16_t>() { return DType::Int16; }
template <> constexpr DType dtype_of<std::uint16_t>() { return DType::UInt16; }
template <> constexpr DType dtype_of<std::int32_t>() { return DType::Int32; }
template <> constexpr DType dtype_of<std::uint32_t>() { return DType::UInt32; }
template <> constexpr DType dtype_of<std::int64_t>() { return DType::Int64; }
template <> constexpr DType dtype_of<std::uint64_t>() { return DType::UInt64; }
template <> constexpr DType dtype_of<float>() { return DType::Float32; }
template <> constexpr DType dtype_of<double>() { return DType::Float64; }

// An n-dimensional array as stored: element type, shape, and C-order native-endian bytes.
struct NpyArray {
  DType dtype = DType::Float64;
  std::vector<std::int64_t> shape;
  std::vector<std::byte> bytes;

  std::int64_t size() const;  // number of elements (1 for a 0-d array)

  // The elements as T, converted from the stored type (integers, floats and bools convert as by
  // static_cast; float16 is widened exactly).
  template <class T> std::vector<T> to() const;
};

// Throws dancepro::Error("PATH: …") for a missing, truncated or malformed file, an unsupported
// dtype (structured, object, strings), a shape whose size does not match the data, or one whose
// byte count does not fit in 63 bits (checked before anything is allocated).
NpyArray read_npy(const std::filesystem::path& path);
NpyArray parse_npy(std::span<const std::byte> file_bytes, const std::string& source_name);

// Writes atomically (temporary file, then rename). `data` holds product(shape) elements of
// `dtype`, C order, native endianness (this project only builds for little-endian hosts).
// Throws dancepro::Error("PATH: …"), writing nothing, for a float array that holds NaN or ±inf:
// every array this project writes is a feature, cost, path or alignment, where a non-finite
// value is an overflow upstream that must not pass silently.
void write_npy(const std::filesystem::path& path, DType dtype,
               std::span<const std::int64_t> shape, const void* data);

template <class T>
void write_npy(const std::filesystem::path& path, std::span<const T> values,
               std::span<const std::int64_t> shape) {
  write_npy(path, dtype_of<T>(), shape, values.data());
}

// The complete file contents that write_npy would write (for in-memory use and tests); the same
// checks, as an Error without a file.
std::vector<std::byte> serialize_npy(DType dtype, std::span<const std::int64_t> shape,
                                     const void* data);

}  // namespace dancepro::io

#include "dancepro/io/npy.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"

namespace dancepro::io {
namespace {

TEST(Npy, RoundTripsFloat64Matrix) {
  const std::vector<double> values = {1.5, -2.0, 3.25, 4.0, 5.0, 6.125};
  const std::int64_t shape[] = {2, 3};
  const auto path = test::output_dir("npy") / "m.npy";
  write_npy<double>(path, values, shape);
  const NpyArray back = read_npy(path);
  EXPECT_EQ(back.dtype, DType::Float64);
  EXPECT_EQ(back.shape, (std::vector<std::int64_t>{2, 3}));
  EXPECT_EQ(back.to<double>(), values);
}

TEST(Npy, WritesTheHeaderNumpyWrites) {
  const std::int64_t shape[] = {3};
  const float values[] = {1, 2, 3};
  const auto bytes = serialize_npy(DType::Float32, shape, values);
  const std::string text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  const std::string expected = "{'descr': '<f4', 'fortran_order': False, 'shape': (3,), }";
  EXPECT_EQ(text.substr(10, expected.size()), expected);
  EXPECT_EQ((bytes.size() - 12) % 64, 0u);  // data starts on a 64-byte boundary
  EXPECT_EQ(text[text.size() - 13], '\n');
}

TEST(Npy, ReadsGoldenFloat32AndInt64) {
  const auto golden = test::shared_dir() / "golden";
  const NpyArray db = read_npy(golden / "audio" / "synth_click120.exact.db.npy");
  EXPECT_EQ(db.dtype, DType::Float32);
  ASSERT_EQ(db.shape.size(), 2u);
  EXPECT_EQ(db.shape[0], 80);
  const NpyArray path = read_npy(golden / "dtw" / "rand_5x9.path.npy");
  EXPECT_EQ(path.dtype, DType::Int64);
  ASSERT_EQ(path.shape.size(), 2u);
  EXPECT_EQ(path.shape[1], 2);
  const auto p = path.to<std::int64_t>();
  EXPECT_EQ(p.front(), 0);
  EXPECT_EQ(p[p.size() - 2], 4);
  EXPECT_EQ(p.back(), 8);
}

TEST(Npy, ConvertsFortranOrderToC) {
  // np.asfortranarray([[1, 2, 3], [4, 5, 6]], dtype='<i4'): data 1 4 2 5 3 6
  std::string header = "{'descr': '<i4', 'fortran_order': True, 'shape': (2, 3), }";
  header.append(128 - 10 - header.size() - 1, ' ');
  header += '\n';
  std::vector<std::byte> file(10 + header.size() + 24);
  std::memcpy(file.data(), "\x93NUMPY\x01\x00", 8);
  file[8] = static_cast<std::byte>(header.size());
  std::memcpy(file.data() + 10, header.data(), header.size());
  const std::int32_t fortran[] = {1, 4, 2, 5, 3, 6};
  std::memcpy(file.data() + 10 + header.size(), fortran, sizeof fortran);
  const auto array = parse_npy(file, "f.npy");
  EXPECT_EQ(array.to<std::int32_t>(), (std::vector<std::int32_t>{1, 2, 3, 4, 5, 6}));
}

TEST(Npy, RejectsTruncatedData) {
  const std::int64_t shape[] = {4};
  const double values[] = {1, 2, 3, 4};
  auto bytes = serialize_npy(DType::Float64, shape, values);
  bytes.resize(bytes.size() - 8);
  try {
    parse_npy(bytes, "t.npy");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "t.npy");
    EXPECT_NE(e.message().find("truncated"), std::string::npos);
  }
}

// A .npy file with `header_text` as its header and `data_bytes` zero bytes of data.
std::vector<std::byte> npy_with_header(const std::string& header_text, std::size_t data_bytes) {
  std::string header = header_text;
  header.append((64 - (10 + header.size() + 1) % 64) % 64, ' ');
  header += '\n';
  std::vector<std::byte> file(10 + header.size() + data_bytes);
  std::memcpy(file.data(), "\x93NUMPY\x01\x00", 8);
  file[8] = static_cast<std::byte>(header.size());
  std::memcpy(file.data() + 10, header.data(), header.size());
  return file;
}

TEST(Npy, RejectsAShapeWhoseSizeOverflowsBeforeAllocating) {
  // Issue 16, defect 4: 2^32 x 2^32 is 0 in 64 bits, so the old check passed and `dtw` then
  // asked for 18446744073709551600 bytes. 2^31 x 2^31 doubles overflow only in bytes.
  for (const char* shape : {"(4294967296, 4294967296)", "(2147483648, 2147483648)"}) {
    SCOPED_TRACE(shape);
    const auto file = npy_with_header(
        std::string("{'descr': '<f8', 'fortran_order': False, 'shape': ") + shape + ", }", 32);
    try {
      parse_npy(file, "huge.npy");
      FAIL() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), "huge.npy");
      EXPECT_NE(e.message().find("more than 2^63 - 1 bytes"), std::string::npos) << e.what();
    }
  }
}

TEST(Npy, RefusesToWriteNonFiniteFloats) {
  // Issue 16, defect 5: features wrote NaN and inf from a BVH value of 1e308.
  const auto dir = test::output_dir("npy");
  const std::int64_t shape[] = {3};
  const float values[] = {1, std::numeric_limits<float>::infinity(), 2};
  try {
    write_npy<float>(dir / "x.npy", values, shape);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), (dir / "x.npy").string());
    EXPECT_NE(e.message().find("element 1 is inf"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "x.npy"));
  const double nan[] = {std::numeric_limits<double>::quiet_NaN()};
  const std::int64_t one[] = {1};
  EXPECT_THROW(serialize_npy(DType::Float64, one, nan), Error);
  const std::int64_t integers[] = {-1, 0, 7};
  EXPECT_NO_THROW(serialize_npy(DType::Int64, shape, integers));
}

TEST(Npy, RejectsNonNpyAndMissingFiles) {
  const std::string junk = "hello, this is not numpy";
  EXPECT_THROW(parse_npy(std::as_bytes(std::span(junk)), "j.npy"), Error);
  EXPECT_THROW(read_npy("/nonexistent/x.npy"), Error);
}

}  // namespace
}  // namespace dancepro::io

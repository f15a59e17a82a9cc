// PNG files read back with zlib: signature, chunk CRCs, and the pixels.
#include "dancepro/io/png.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include "dancepro/io/error.hpp"

namespace dancepro::io {
namespace {

std::uint32_t u32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return (std::uint32_t{b[at]} << 24) | (std::uint32_t{b[at + 1]} << 16) | (std::uint32_t{b[at + 2]} << 8) | b[at + 3];
}

TEST(Png, WritesSignatureHeaderCompressedPixelsAndEnd) {
  RgbImage image{3, 2, {}};
  for (int i = 0; i < 18; ++i) image.pixels.push_back(static_cast<std::uint8_t>(i * 13));
  const std::vector<std::uint8_t> png = encode_png(image);
  const std::vector<std::uint8_t> signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  ASSERT_TRUE(std::equal(signature.begin(), signature.end(), png.begin()));
  // Walk the chunks: each CRC covers its type and data.
  std::vector<std::string> types;
  std::vector<std::uint8_t> idat;
  for (std::size_t at = 8; at < png.size();) {
    const std::uint32_t length = u32(png, at);
    const std::string type(png.begin() + static_cast<std::ptrdiff_t>(at + 4), png.begin() + static_cast<std::ptrdiff_t>(at + 8));
    types.push_back(type);
    const uLong crc = crc32(0L, png.data() + at + 4, length + 4);
    EXPECT_EQ(u32(png, at + 8 + length), crc) << type;
    if (type == "IHDR") {
      EXPECT_EQ(u32(png, at + 8), 3u);
      EXPECT_EQ(u32(png, at + 12), 2u);
      EXPECT_EQ(png[at + 16], 8);  // bit depth
      EXPECT_EQ(png[at + 17], 2);  // RGB
    }
    if (type == "IDAT") idat.assign(png.begin() + static_cast<std::ptrdiff_t>(at + 8), png.begin() + static_cast<std::ptrdiff_t>(at + 8 + length));
    at += 12 + length;
  }
  EXPECT_EQ(types, (std::vector<std::string>{"IHDR", "IDAT", "IEND"}));
  // The scanlines: a filter byte 0, then the row's pixels.
  std::vector<std::uint8_t> raw(2 * (1 + 9));
  uLongf size = raw.size();
  ASSERT_EQ(uncompress(raw.data(), &size, idat.data(), idat.size()), Z_OK);
  ASSERT_EQ(size, raw.size());
  EXPECT_EQ(raw[0], 0);
  EXPECT_EQ(raw[10], 0);
  EXPECT_TRUE(std::equal(image.pixels.begin(), image.pixels.begin() + 9, raw.begin() + 1));
  EXPECT_TRUE(std::equal(image.pixels.begin() + 9, image.pixels.end(), raw.begin() + 11));
}

TEST(Png, RefusesAnEmptyImageOrAWrongPixelCount) {
  EXPECT_THROW(encode_png({0, 0, {}}), Error);
  EXPECT_THROW(encode_png({2, 2, std::vector<std::uint8_t>(11)}), Error);
}

}  // namespace
}  // namespace dancepro::io

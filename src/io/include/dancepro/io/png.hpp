// PNG images (ISO/IEC 15948) of 8-bit RGB pixels, for plots: the container written here, the
// compression by zlib (the same library that view pages use). No reader: nothing here reads PNGs.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace dancepro::io {

// An image of `width` × `height` pixels, rows top to bottom, 3 bytes (R, G, B) per pixel.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width · height · 3
};

// The PNG file's bytes: signature, IHDR (8-bit RGB, no interlace), one IDAT of zlib-compressed
// scanlines (filter 0), IEND. Throws dancepro::Error for an empty image or a pixel count that does
// not match the size.
std::vector<std::uint8_t> encode_png(const RgbImage& image);

// Writes encode_png(image) atomically.
void write_png(const std::filesystem::path& path, const RgbImage& image);

}  // namespace dancepro::io

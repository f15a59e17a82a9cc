#include "dancepro/io/gzip.hpp"

#include <zlib.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::io {
namespace {

// windowBits 15 + 16 asks zlib for a gzip wrapper instead of a zlib one (zlib.h, deflateInit2).
constexpr int kGzipWindowBits = 15 + 16;
// zlib counts in uInt; feed it in pieces well below that.
constexpr std::size_t kChunk = std::size_t{1} << 20;

// Keeps a z_stream fed: the next piece of the input when zlib has used what it had, and more
// room at the end of the output when it has filled what it had.
void refill(z_stream& z, std::span<const std::uint8_t> input, std::size_t& in_pos, std::vector<std::uint8_t>& out) {
  if (z.avail_in == 0 && in_pos < input.size()) {
    const std::size_t n = std::min(input.size() - in_pos, kChunk);
    z.next_in = const_cast<Bytef*>(input.data() + in_pos);  // zlib's API is not const-correct
    z.avail_in = static_cast<uInt>(n);
    in_pos += n;
  }
  if (z.avail_out == 0) {
    const std::size_t used = static_cast<std::size_t>(z.next_out - out.data());
    if (used == out.size()) out.resize(out.size() * 2);
    z.next_out = out.data() + used;
    z.avail_out = static_cast<uInt>(std::min(out.size() - used, kChunk));
  }
}

}  // namespace

std::vector<std::uint8_t> gzip_compress(std::span<const std::uint8_t> bytes, int level) {
  if (level < 0 || level > 9) throw std::invalid_argument("gzip_compress: level must be 0-9");
  z_stream z{};
  if (deflateInit2(&z, level, Z_DEFLATED, kGzipWindowBits, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw Error("gzip: deflateInit2 failed");
  std::vector<std::uint8_t> out(deflateBound(&z, static_cast<uLong>(bytes.size())) + 64);
  std::size_t in_pos = 0;
  int status = Z_OK;
  z.next_out = out.data();
  z.avail_out = static_cast<uInt>(std::min(out.size(), kChunk));
  while (status != Z_STREAM_END) {
    refill(z, bytes, in_pos, out);
    status = deflate(&z, in_pos == bytes.size() && z.avail_in == 0 ? Z_FINISH : Z_NO_FLUSH);
    if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR) {
      deflateEnd(&z);
      throw Error("gzip: deflate failed");
    }
  }
  out.resize(static_cast<std::size_t>(z.next_out - out.data()));
  deflateEnd(&z);
  return out;
}

std::vector<std::uint8_t> gzip_decompress(std::span<const std::uint8_t> bytes) {
  z_stream z{};
  if (inflateInit2(&z, kGzipWindowBits) != Z_OK) throw Error("gzip: inflateInit2 failed");
  std::vector<std::uint8_t> out(std::max<std::size_t>(bytes.size() * 4, 1024));
  std::size_t in_pos = 0;
  int status = Z_OK;
  z.next_out = out.data();
  z.avail_out = static_cast<uInt>(std::min(out.size(), kChunk));
  while (status != Z_STREAM_END) {
    refill(z, bytes, in_pos, out);
    status = inflate(&z, Z_NO_FLUSH);
    // With room in the output, no progress means zlib wants input that is not there. (Input
    // all taken is not yet the end: the last match may still be copying into the output.)
    if (status == Z_BUF_ERROR && z.avail_in == 0 && in_pos == bytes.size()) {
      inflateEnd(&z);
      throw Error("gzip: the stream is truncated");
    }
    if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR) {
      const std::string why = z.msg ? z.msg : "corrupt data";
      inflateEnd(&z);
      throw Error("gzip: " + why);
    }
  }
  const bool trailing = z.avail_in > 0 || in_pos < bytes.size();
  out.resize(static_cast<std::size_t>(z.next_out - out.data()));
  inflateEnd(&z);
  if (trailing) throw Error("gzip: bytes after the end of the stream");
  return out;
}

}  // namespace dancepro::io

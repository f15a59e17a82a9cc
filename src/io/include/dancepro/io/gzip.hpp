// gzip streams (RFC 1952) through zlib: what browsers' DecompressionStream('gzip') reads, so that
// a page can carry compressed binary data and unpack it without a library of its own.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace dancepro::io {

// One gzip member of `bytes` at zlib level `level` (0–9; 9 is the smallest and still fast for
// the few MB a page holds). The header carries no name and mtime 0, so the output depends only
// on the input and the level.
std::vector<std::uint8_t> gzip_compress(std::span<const std::uint8_t> bytes, int level = 9);

// The data of one gzip member. Throws dancepro::Error for a stream that is not gzip, is
// corrupt or truncated, or has bytes after the member.
std::vector<std::uint8_t> gzip_decompress(std::span<const std::uint8_t> bytes);

}  // namespace dancepro::io

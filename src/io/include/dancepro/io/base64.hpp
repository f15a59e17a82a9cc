// Base64 (RFC 4648 §4, the standard alphabet with '=' padding): binary data inside text — a
// data: URL, a JSON string — as browsers' atob() and the Fetch API read it.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace dancepro::io {

// 4 · ceil(n / 3) characters, no line breaks.
std::string base64_encode(std::span<const std::uint8_t> bytes);
std::string base64_encode(std::string_view bytes);

// The inverse of base64_encode. Throws dancepro::Error for a length that is not a multiple of 4,
// a character outside the alphabet, or padding anywhere but the last one or two characters.
std::vector<std::uint8_t> base64_decode(std::string_view text);

}  // namespace dancepro::io

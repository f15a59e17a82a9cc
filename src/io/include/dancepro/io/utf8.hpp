// Text that leaves a tool: JSON strings must be UTF-8, and a one-line `error:` message must stay
// one line and be printed whole.
//
// File names on Linux are bytes, not text: a folder can hold `caf\xe9.bvh` (Latin-1), which no
// JSON document can name. These helpers find such bytes and spell them `\xNN`, so that a name can
// be reported, or written into JSON, without losing the rest of it.
#pragma once

#include <string>
#include <string_view>

namespace dancepro::io {

// Whether `text` is well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, ≤ U+10FFFF).
bool is_valid_utf8(std::string_view text);

// `text` with every byte that is not part of a well-formed UTF-8 sequence written as `\xNN`
// (two upper-case hex digits); well-formed text comes back unchanged. The result is valid UTF-8.
std::string escape_invalid_utf8(std::string_view text);

// For a terminal message: escape_invalid_utf8, and control characters (NUL, newline, ESC, …,
// DEL) written as `\xNN` too, so that the message is one line that prints whole (a NUL would
// end it for printf).
std::string printable(std::string_view text);

}  // namespace dancepro::io

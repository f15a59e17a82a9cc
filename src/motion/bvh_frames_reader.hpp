// Internal to the BVH reader: the frames of the MOTION block, one line each. This is where the
// time goes (72 M values in the full set), so it scans lines with memchr and numbers with
// std::from_chars, and keeps the classification of errors off the fast path.
#pragma once

#include <cstdint>
#include <vector>

#include "bvh_text_cursor.hpp"

namespace dancepro::motion::detail {

// Reads the frame lines from the cursor's position (the start of the line after "Frame Time:")
// to the end of the text into `values` (declared × channels doubles, row-major). Blank lines are
// skipped. Errors: a line with fewer or more than `channels` values, a non-numeric or
// non-finite value, the text ending inside a frame line (truncated), more or fewer frame lines
// than `declared` (`frames_line` is the line of "Frames:", for the message).
void read_frames(const BvhTextCursor& cursor, int channels, std::int64_t declared, long frames_line,
                 std::vector<double>& values);

}  // namespace dancepro::motion::detail

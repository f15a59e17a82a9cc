#include "bvh_frames_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string>
#include <system_error>

namespace dancepro::motion::detail {
namespace {

// The frame lines as seen by the error messages: where a bad value is and what it is.
struct FrameLines {
  const BvhTextCursor& cursor;
  std::int64_t declared;

  std::string frame_name(std::int64_t frame) const {
    return "frame " + std::to_string(frame + 1) + " of " + std::to_string(declared);
  }

  // Called when from_chars did not take the word at `first` cleanly: a '+', or a real error.
  // Returns the end of the word when it is a valid number after all.
  const char* classify(const char* first, const char* line_end, long line, std::int64_t frame,
                       double& value) const {
    const char* last = first;
    while (last < line_end && !is_bvh_space(*last)) ++last;
    const std::string_view word(first, static_cast<std::size_t>(last - first));
    switch (parse_number(first, last, value)) {
      case NumberStatus::Ok:
        return last;
      case NumberStatus::NonFinite:
        cursor.fail_at(line, "non-finite value " + in_quotes(word) + " in " + frame_name(frame));
      case NumberStatus::OutOfRange:
        cursor.fail_at(line, "value " + in_quotes(word) + " out of range in " + frame_name(frame));
      case NumberStatus::NotANumber:
        break;
    }
    cursor.fail_at(line, "non-numeric value " + in_quotes(word) + " in " + frame_name(frame));
  }
};

}  // namespace

void read_frames(const BvhTextCursor& cursor, int channels, std::int64_t declared, long frames_line,
                 std::vector<double>& values) {
  const FrameLines lines{cursor, declared};
  const std::string frames_said = "'Frames: " + std::to_string(declared) + "' (line " +
                                  std::to_string(frames_line) + ")";
  if (channels == 0 && declared > 0)
    cursor.fail_at(frames_line, frames_said + " but the hierarchy has no channels");

  const std::string_view text = cursor.text();
  const char* p = text.data() + cursor.position();
  const char* const end = text.data() + text.size();
  const auto width = static_cast<std::size_t>(channels);
  // Each value takes at least two bytes (a digit and a separator), so a corrupt count cannot
  // reserve more than the text could hold.
  values.clear();
  values.reserve(std::min(static_cast<std::size_t>(declared) * width,
                          static_cast<std::size_t>(end - p) / 2 + width));

  long line = cursor.line();
  std::int64_t frames = 0;
  for (; p < end; ++line) {
    const char* line_end = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    if (!line_end) line_end = end;
    const char* q = p;
    p = line_end == end ? end : line_end + 1;
    while (q < line_end && is_bvh_space(*q)) ++q;
    if (q == line_end) continue;  // a blank line
    if (frames == declared)
      cursor.fail_at(line, "Frames count mismatch: more frame lines than " + frames_said);

    values.resize(values.size() + width);
    double* const row = values.data() + static_cast<std::size_t>(frames) * width;
    std::size_t n = 0;
    while (q < line_end) {
      if (n == width)
        cursor.fail_at(line, lines.frame_name(frames) + " has more than " + std::to_string(width) +
                                 " values (one per channel)");
      const auto [next, error] = std::from_chars(q, line_end, row[n]);
      if (error == std::errc{} && (next == line_end || is_bvh_space(*next)) && std::isfinite(row[n]))
        q = next;
      else
        q = lines.classify(q, line_end, line, frames, row[n]);
      ++n;
      while (q < line_end && is_bvh_space(*q)) ++q;
    }
    if (n < width) {
      if (line_end == end)
        cursor.fail_at(line, "truncated MOTION block: the text ends inside " +
                                 lines.frame_name(frames) + ", after " + std::to_string(n) + " of " +
                                 std::to_string(width) + " values");
      cursor.fail_at(line, lines.frame_name(frames) + " has " + std::to_string(n) + " values, " +
                               "expected " + std::to_string(width) + " (one per channel)");
    }
    ++frames;
  }
  if (frames < declared)
    cursor.fail_at(line - 1, "Frames count mismatch: " + frames_said + " but the MOTION block has " +
                                 std::to_string(frames) + " frame lines");
}

}  // namespace dancepro::motion::detail

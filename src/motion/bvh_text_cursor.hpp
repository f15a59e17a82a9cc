// Internal to the BVH reader: a read position in BVH text that knows its 1-based line, so that
// every error can say `FILE:LINE: message`, and the number parsing that the hierarchy and the
// MOTION block share. Not installed; covered through parse_bvh's tests.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace dancepro::motion::detail {

// BVH whitespace: space, tab, CR, LF, VT, FF. CR is plain whitespace, so CRLF text needs no
// special case; lines are counted at LF.
constexpr bool is_bvh_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

enum class NumberStatus { Ok, NotANumber, NonFinite, OutOfRange };

// Parses [first, last) as a finite double ("1", "-2.5", ".5", "3e-4", "+1"); the whole range
// must be the number. std::from_chars (shortest correctly rounded, locale-independent).
NumberStatus parse_number(const char* first, const char* last, double& value);

// Case-insensitive keyword match (Blender's importer lowercases its keywords).
bool is_keyword(std::string_view word, std::string_view keyword);

class BvhTextCursor {
 public:
  BvhTextCursor(std::string_view text, const std::string& source);

  // The next whitespace-separated word; line() becomes its line. At the end of the text it is
  // empty and line() stays at the last word's line, where "the text ends" errors point.
  std::string_view next_word();
  // The next word's text without moving.
  std::string_view peek_word() const;

  // The next word as a finite double; `what` names it in errors ("OFFSET of joint 'Hips'").
  double next_number(std::string_view what);
  // The next word as a whole number in [low, high]; `absurd` is the message when it is outside.
  std::int64_t next_integer(std::string_view what, std::int64_t low, std::int64_t high,
                            std::string_view absurd);
  // The next word, which must be `keyword`, else "expected KEYWORD context, found '…'".
  void expect(std::string_view keyword, std::string_view context);

  // Skips the rest of the current line, which must be blank ("unexpected '…' after `what`"),
  // and its LF; afterwards position() is at the start of the next line and line() is its line.
  void finish_line(std::string_view what);

  long line() const { return line_; }
  std::size_t position() const { return position_; }
  std::string_view text() const { return text_; }
  const std::string& source() const { return source_; }

  [[noreturn]] void fail(const std::string& message) const { fail_at(line_, message); }
  [[noreturn]] void fail_at(long line, const std::string& message) const;

 private:
  std::string_view text_;
  const std::string& source_;
  std::size_t position_ = 0;
  long line_ = 1;
};

// "'word'" for messages, cut to a readable length (a fuzzer's word can be megabytes long).
std::string in_quotes(std::string_view word);

}  // namespace dancepro::motion::detail

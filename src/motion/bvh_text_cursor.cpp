#include "bvh_text_cursor.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

#include "dancepro/io/error.hpp"
#include "dancepro/io/utf8.hpp"

namespace dancepro::motion::detail {

NumberStatus parse_number(const char* first, const char* last, double& value) {
  // from_chars takes no '+'; Python's float() (the authors' loader, Blender) does.
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-' && first[1] != '+')
    ++first;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error == std::errc::result_out_of_range) return NumberStatus::OutOfRange;
  if (error != std::errc{} || end != last) return NumberStatus::NotANumber;
  if (!std::isfinite(value)) return NumberStatus::NonFinite;  // "nan", "inf", "infinity"
  return NumberStatus::Ok;
}

bool is_keyword(std::string_view word, std::string_view keyword) {
  if (word.size() != keyword.size()) return false;
  for (std::size_t i = 0; i < word.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(word[i])) !=
        std::tolower(static_cast<unsigned char>(keyword[i])))
      return false;
  }
  return true;
}

std::string in_quotes(std::string_view word) {
  constexpr std::size_t kShown = 40;
  // Built by appending: GCC 12 warns falsely (-Wrestrict, PR 105329) on "'" + std::string.
  // The word's bytes are the file's: a NUL, a control character or a byte that is not UTF-8 is
  // shown as \xNN, so that the message prints whole ('1.0\x002.0', not '1.0).
  std::string text(1, '\'');
  text.append(io::printable(word.substr(0, kShown)));
  if (word.size() > kShown) text.append("…");
  text.push_back('\'');
  return text;
}

BvhTextCursor::BvhTextCursor(std::string_view text, const std::string& source)
    : text_(text), source_(source) {}

std::string_view BvhTextCursor::next_word() {
  const long line_before = line_;
  while (position_ < text_.size() && is_bvh_space(text_[position_])) {
    if (text_[position_] == '\n') ++line_;
    ++position_;
  }
  // At the end, errors about the missing word point at the last line that had one.
  if (position_ == text_.size()) line_ = line_before;
  const std::size_t begin = position_;
  while (position_ < text_.size() && !is_bvh_space(text_[position_])) ++position_;
  return text_.substr(begin, position_ - begin);
}

std::string_view BvhTextCursor::peek_word() const {
  std::size_t begin = position_;
  while (begin < text_.size() && is_bvh_space(text_[begin])) ++begin;
  std::size_t end = begin;
  while (end < text_.size() && !is_bvh_space(text_[end])) ++end;
  return text_.substr(begin, end - begin);
}

double BvhTextCursor::next_number(std::string_view what) {
  const std::string_view word = next_word();
  if (word.empty()) fail("the text ends inside " + std::string(what));
  double value = 0;
  switch (parse_number(word.data(), word.data() + word.size(), value)) {
    case NumberStatus::Ok:
      return value;
    case NumberStatus::NonFinite:
      fail("non-finite value " + in_quotes(word) + " in " + std::string(what));
    case NumberStatus::OutOfRange:
      fail("value " + in_quotes(word) + " out of range in " + std::string(what));
    case NumberStatus::NotANumber:
      break;
  }
  fail("expected a number in " + std::string(what) + ", found " + in_quotes(word));
}

std::int64_t BvhTextCursor::next_integer(std::string_view what, std::int64_t low,
                                         std::int64_t high, std::string_view absurd) {
  const std::string_view word = next_word();
  if (word.empty()) fail("the text ends before the count of " + std::string(what));
  std::int64_t value = 0;
  const char* last = word.data() + word.size();
  const auto [end, error] = std::from_chars(word.data(), last, value);
  if (error == std::errc::result_out_of_range)
    fail(std::string(what) + " " + in_quotes(word) + ": " + std::string(absurd));
  if (error != std::errc{} || end != last)
    fail(std::string(what) + " must be a whole number, found " + in_quotes(word));
  if (value < low || value > high)
    fail(std::string(what) + " " + std::to_string(value) + ": " + std::string(absurd));
  return value;
}

void BvhTextCursor::expect(std::string_view keyword, std::string_view context) {
  const std::string_view word = next_word();
  if (word.empty())
    fail("the text ends where '" + std::string(keyword) + "' " + std::string(context) +
         " should be");
  if (!is_keyword(word, keyword))
    fail("expected '" + std::string(keyword) + "' " + std::string(context) + ", found " +
         in_quotes(word));
}

void BvhTextCursor::finish_line(std::string_view what) {
  while (position_ < text_.size() && text_[position_] != '\n') {
    if (!is_bvh_space(text_[position_]))
      fail("unexpected " + in_quotes(peek_word()) + " after " + std::string(what));
    ++position_;
  }
  if (position_ < text_.size()) {
    ++position_;
    ++line_;
  }
}

void BvhTextCursor::fail_at(long line, const std::string& message) const {
  throw Error(source_, line, message);
}

}  // namespace dancepro::motion::detail

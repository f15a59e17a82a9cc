#include "dancepro/io/utf8.hpp"

#include <gtest/gtest.h>

#include <string>

namespace dancepro::io {
namespace {

TEST(Utf8, WellFormedTextIsValidAndUnchanged) {
  const std::string text = "café ✓ 𝄞 Fréchet";
  EXPECT_TRUE(is_valid_utf8(text));
  EXPECT_EQ(escape_invalid_utf8(text), text);
  EXPECT_EQ(printable(text), text);
}

TEST(Utf8, ALatin1ByteIsEscaped) {
  // "caf\xe9.bvh": Latin-1 é, which no JSON string can hold (issue 16, defect 3).
  const std::string name = "caf\xe9.bvh";
  EXPECT_FALSE(is_valid_utf8(name));
  EXPECT_EQ(escape_invalid_utf8(name), "caf\\xE9.bvh");
  EXPECT_TRUE(is_valid_utf8(escape_invalid_utf8(name)));
}

TEST(Utf8, OverlongFormsSurrogatesAndTruncatedSequencesAreInvalid) {
  EXPECT_FALSE(is_valid_utf8("\xC0\xAF"));          // overlong '/'
  EXPECT_FALSE(is_valid_utf8("\xE0\x80\xAF"));      // overlong, 3 bytes
  EXPECT_FALSE(is_valid_utf8("\xED\xA0\x80"));      // U+D800, a surrogate
  EXPECT_FALSE(is_valid_utf8("\xF4\x90\x80\x80"));  // above U+10FFFF
  EXPECT_FALSE(is_valid_utf8("\xE2\x9C"));          // ✓ cut short
  EXPECT_EQ(escape_invalid_utf8("a\xE2\x9C"), "a\\xE2\\x9C");
}

TEST(Utf8, PrintableEscapesControlCharacters) {
  // A NUL ended the message for printf (defect 11: "non-numeric value '").
  EXPECT_EQ(printable(std::string("1.0\0" "2.0", 7)), "1.0\\x002.0");
  EXPECT_EQ(printable("a\nb\x1b[31m\x7f"), "a\\x0Ab\\x1B[31m\\x7F");
  EXPECT_EQ(escape_invalid_utf8("a\nb"), "a\nb");  // JSON escapes controls itself
}

}  // namespace
}  // namespace dancepro::io

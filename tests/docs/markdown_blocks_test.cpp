// Reading the code blocks of a Markdown file.
#include "markdown_blocks.hpp"

#include <gtest/gtest.h>

namespace dancepro::test {
namespace {

TEST(MarkdownBlocks, ReadsInfoStringsAndJoinsContinuedLines) {
  const auto blocks = markdown_code_blocks(std::string(
      "text\n```bash check\n# a comment\nfirst --a \\\n  --b\n\nsecond\n```\nmore\n```yaml\nkey: value\n```\n"));
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0].info, "bash check");
  EXPECT_EQ(blocks[0].line, 2);
  EXPECT_TRUE(has_word(blocks[0], "check"));
  EXPECT_FALSE(has_word(blocks[0], "long"));
  ASSERT_EQ(blocks[0].commands.size(), 2u);
  EXPECT_EQ(blocks[0].commands[0], "first --a   --b");
  EXPECT_EQ(blocks[0].commands[1], "second");
  EXPECT_EQ(blocks[1].info, "yaml");
}

}  // namespace
}  // namespace dancepro::test

// The fenced code blocks of a Markdown file, for the documentation checks: each block's info
// string (```bash check → "bash check") and its text, joined over backslash-continued lines.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace dancepro::test {

struct CodeBlock {
  std::string info;                    // the words after the opening fence
  int line = 0;                        // 1-based line of the opening fence
  std::vector<std::string> commands;   // the block's lines, continuations joined, blank and # lines dropped
};

std::vector<CodeBlock> markdown_code_blocks(const std::string& text);
std::vector<CodeBlock> markdown_code_blocks(const std::filesystem::path& file);

// Whether a block's info string has `word` among its words ("bash check" has "check").
bool has_word(const CodeBlock& block, const std::string& word);

}  // namespace dancepro::test

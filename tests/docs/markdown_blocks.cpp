#include "markdown_blocks.hpp"

#include <fstream>
#include <sstream>

namespace dancepro::test {

std::vector<CodeBlock> markdown_code_blocks(const std::string& text) {
  std::vector<CodeBlock> blocks;
  std::istringstream in(text);
  std::string line;
  bool inside = false;
  std::string pending;  // a command continued with a backslash
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.rfind("```", 0) == 0) {
      if (!inside) {
        blocks.push_back({line.substr(3), number, {}});
      } else if (!pending.empty()) {
        blocks.back().commands.push_back(pending);
        pending.clear();
      }
      inside = !inside;
      continue;
    }
    if (!inside) continue;
    const bool continued = !line.empty() && line.back() == '\\';
    if (continued) line.pop_back();
    pending += line;
    if (continued) continue;
    const auto first = pending.find_first_not_of(" \t");
    if (first != std::string::npos && pending[first] != '#') blocks.back().commands.push_back(pending);
    pending.clear();
  }
  return blocks;
}

std::vector<CodeBlock> markdown_code_blocks(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return markdown_code_blocks(text.str());
}

bool has_word(const CodeBlock& block, const std::string& word) {
  std::istringstream words(block.info);
  for (std::string w; words >> w;)
    if (w == word) return true;
  return false;
}

}  // namespace dancepro::test

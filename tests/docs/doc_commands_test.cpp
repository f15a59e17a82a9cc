// The README's and docs/' commands, run as a user runs them (issue 21), from the checkout's root:
//  * the two set-up and test commands: scripts/setup.sh is a valid script (it is what CI runs;
//    installing and rebuilding here would rebuild the tree under test), scripts/demo.sh runs, and
//    every `ctest --preset NAME` the README names finds tests (`-N`: a command that finds no test
//    fails);
//  * every other ```bash block of the README runs as written;
//  * every ```bash check block of docs/*.md runs as written, with the tools on PATH.
// The README's commands name build/release; under another build tree the checks skip.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>

#include "markdown_blocks.hpp"
#include "support/test_paths.hpp"

namespace dancepro::test {
namespace {

namespace fs = std::filesystem;

// The README's paths are those of the release tree (the ci preset builds into it as well).
bool testing_the_release_tree() { return fs::equivalent(tool_path("inspect").parent_path(), source_dir() / "build/release/bin"); }

#define REQUIRE_RELEASE_TREE()                                                                          \
  do {                                                                                                 \
    if (!testing_the_release_tree())                                                                   \
      GTEST_SKIP() << "the README's commands name build/release; this build is " << tool_path("inspect").parent_path(); \
  } while (0)

// Runs `commands` as one bash -euo pipefail script from the checkout's root, the tools on PATH.
int run_from_root(const std::vector<std::string>& commands, std::string* output) {
  static int count = 0;
  const fs::path script = output_dir("script" + std::to_string(count++)) / "commands.sh";
  {
    std::ofstream out(script);
    for (const std::string& command : commands) out << command << '\n';
  }
  return run_command("cd " + quoted(source_dir()) + " && PATH=" + quoted(tool_path("inspect").parent_path()) +
                         ":\"$PATH\" bash -euo pipefail " + quoted(script),
                     output);
}

// The number of tests `ctest ... -N` lists.
int listed_tests(const std::string& ctest_command) {
  std::string output;
  if (run_from_root({ctest_command + " -N"}, &output) != 0) return -1;
  std::smatch total;
  if (!std::regex_search(output, total, std::regex("Total Tests: ([0-9]+)"))) return -1;
  return std::stoi(total[1].str());
}

std::vector<CodeBlock> readme_bash_blocks() {
  std::vector<CodeBlock> blocks;
  for (CodeBlock& b : markdown_code_blocks(source_dir() / "README.md"))
    if (has_word(b, "bash")) blocks.push_back(std::move(b));
  return blocks;
}

TEST(DocCommands, TheReadmesSetupAndTestCommandsWork) {
  REQUIRE_RELEASE_TREE();
  const std::vector<CodeBlock> blocks = readme_bash_blocks();
  ASSERT_FALSE(blocks.empty());
  const std::vector<std::string>& two = blocks.front().commands;
  ASSERT_EQ(two.size(), 2u) << "the README's first block holds the set-up and the test command";
  ASSERT_NE(two[0].find("scripts/setup.sh && scripts/demo.sh"), std::string::npos) << two[0];
  std::string output;
  ASSERT_EQ(run_command("bash -n " + quoted(source_dir() / "scripts/setup.sh"), &output), 0) << output;
  EXPECT_TRUE((fs::status(source_dir() / "scripts/setup.sh").permissions() & fs::perms::owner_exec) != fs::perms::none);
  ASSERT_EQ(run_from_root({"scripts/demo.sh"}, &output), 0) << output;
  EXPECT_NE(output.find("Enhanced"), std::string::npos) << output;  // the demo's comparison row
  const std::string test_command = two[1].substr(0, two[1].find('#'));
  ASSERT_EQ(test_command.rfind("ctest --preset ", 0), 0u) << two[1];
  EXPECT_GT(listed_tests(test_command), 100) << test_command;
}

TEST(DocCommands, EveryCtestPresetTheReadmeNamesFindsTests) {
  REQUIRE_RELEASE_TREE();
  std::ifstream in(source_dir() / "README.md");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::set<std::string> presets;
  const std::regex named("ctest --preset ([a-z-]+)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), named); it != std::sregex_iterator(); ++it)
    presets.insert((*it)[1].str());
  EXPECT_TRUE(presets.count("release") && presets.count("long")) << "the README names the test and the long checks";
  for (const std::string& preset : presets) EXPECT_GT(listed_tests("ctest --preset " + preset), 0) << preset;
}

TEST(DocCommands, TheReadmesExamplesRunAsWritten) {
  REQUIRE_RELEASE_TREE();
  const std::vector<CodeBlock> blocks = readme_bash_blocks();
  ASSERT_GE(blocks.size(), 3u);
  for (std::size_t b = 1; b < blocks.size(); ++b) {
    std::string output;
    EXPECT_EQ(run_from_root(blocks[b].commands, &output), 0) << "README.md:" << blocks[b].line << "\n" << output;
  }
}

TEST(DocCommands, TheDocsCheckedBlocksRunAsWritten) {
  REQUIRE_RELEASE_TREE();
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(source_dir() / "docs")) {
    if (entry.path().extension() != ".md") continue;
    for (const CodeBlock& block : markdown_code_blocks(entry.path())) {
      if (!has_word(block, "check")) continue;
      ++checked;
      std::string output;
      EXPECT_EQ(run_from_root(block.commands, &output), 0)
          << entry.path().filename().string() << ":" << block.line << "\n" << output;
    }
  }
  EXPECT_GT(checked, 0) << "docs/ marks its runnable blocks ```bash check";
}

}  // namespace
}  // namespace dancepro::test

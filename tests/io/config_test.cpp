#include "dancepro/io/config.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"

namespace dancepro::io {
namespace {

struct Example {
  double alpha = 1.1;
  int copies = 4;
  std::string quirks = "dancepro";
  std::vector<int> sizes = {1, 2};
  bool verbose = false;

  ConfigSchema schema() {
    return {{"spatial.alpha", &alpha, "spatial blend scale"},
            {"copies", &copies, "amateur copies per dance"},
            {"quirks", &quirks, "whose defects to reproduce", {"dancepro", "authors"}},
            {"net.sizes", &sizes, "widths"},
            {"net.verbose", &verbose, ""}};
  }
};

std::filesystem::path write(const std::string& text) {
  const auto path = test::output_dir("config") / "c.yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(Config, DefaultsSurviveAnEmptyLoad) {
  Example e;
  load_config(e.schema(), {}, {});
  EXPECT_EQ(e.alpha, 1.1);
  EXPECT_EQ(e.copies, 4);
}

TEST(Config, FileThenOverridesApplyInOrder) {
  Example e;
  const auto path = write("spatial:\n  alpha: 2.5\ncopies: 2\n");
  const std::vector<std::string> overrides = {"copies=7", "net.sizes=[3, 4, 5]"};
  load_config(e.schema(), path, overrides);
  EXPECT_EQ(e.alpha, 2.5);
  EXPECT_EQ(e.copies, 7);
  EXPECT_EQ(e.sizes, (std::vector<int>{3, 4, 5}));
}

TEST(Config, UnknownKeyIsReportedWithItsPathAndLine) {
  Example e;
  const auto path = write("spatial:\n  alpha: 2.5\n  beta: 1\n");
  try {
    load_config(e.schema(), path, {});
    FAIL() << "no error";
  } catch (const Error& err) {
    EXPECT_EQ(err.line(), 3);
    EXPECT_EQ(err.message(), "unknown key 'spatial.beta'");
  }
  const std::vector<std::string> bad = {"spatial.gamma=1"};
  EXPECT_THROW(load_config(e.schema(), {}, bad), Error);
}

TEST(Config, WrongTypeAndBadChoiceAreErrors) {
  Example e;
  EXPECT_THROW(load_config(e.schema(), write("copies: many\n"), {}), Error);
  const std::vector<std::string> bad_choice = {"quirks=nobody"};
  EXPECT_THROW(load_config(e.schema(), {}, bad_choice), Error);
}

TEST(Config, AnIntegerOutOfRangeSaysTheRange) {
  // Issue 16, defect 11: ik.iterations=10^12 said "expected an integer" of an integer.
  Example e;
  const std::vector<std::string> huge = {"copies=1000000000000"};
  try {
    load_config(e.schema(), {}, huge);
    FAIL() << "no error";
  } catch (const Error& err) {
    EXPECT_EQ(err.message(),
              "copies: 1000000000000 is out of range (expected an integer from -2147483648 to 2147483647)");
  }
  const std::vector<std::string> text = {"copies=10^12"};
  try {
    load_config(e.schema(), {}, text);
    FAIL() << "no error";
  } catch (const Error& err) {
    EXPECT_EQ(err.message(), "copies: expected an integer from -2147483648 to 2147483647, got '10^12'");
  }
}

TEST(Config, DumpIsReadableBackAsTheSameValues) {
  Example e;
  e.alpha = 0.25;
  e.quirks = "authors";
  const std::string text = dump_config(e.schema());
  EXPECT_NE(text.find("# spatial blend scale"), std::string::npos);
  Example f;
  load_config(f.schema(), write(text), {});
  EXPECT_EQ(f.alpha, 0.25);
  EXPECT_EQ(f.quirks, "authors");
  EXPECT_EQ(f.sizes, e.sizes);
}

// The text a model file or a manifest stores (dump_config without comments) restores every
// field.
TEST(ConfigText, RestoresEveryField) {
  Example changed;
  changed.alpha = 0.25;
  changed.quirks = "authors";
  changed.sizes = {64, 32, 16};
  changed.verbose = true;
  const std::string text = dump_config(changed.schema(), false);
  Example restored;
  apply_config_text(restored.schema(), text, "stored");
  EXPECT_EQ(dump_config(restored.schema(), false), text);
  EXPECT_EQ(restored.quirks, "authors");
}

TEST(ConfigText, AnUnknownKeyIsAnErrorNamingTheOriginAndTheKey) {
  Example e;
  try {
    apply_config_text(e.schema(), "net:\n  colour: 3\n", "M.safetensors");
    FAIL() << "accepted an unknown key";
  } catch (const Error& error) {
    EXPECT_EQ(error.file(), "M.safetensors");
    EXPECT_NE(error.message().find("net.colour"), std::string::npos) << error.what();
  }
}

TEST(ConfigText, TextThatIsNotAMapIsAnError) {
  Example e;
  EXPECT_THROW(apply_config_text(e.schema(), "- 1\n- 2\n", "stored"), Error);
  EXPECT_THROW(apply_config_text(e.schema(), "a: [1,\n", "stored"), Error);
}

}  // namespace
}  // namespace dancepro::io

#include "dancepro/train/run_directory.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"

namespace dancepro::train {
namespace {

struct Settings {
  int epochs = 10;
  double lr = 1e-4;
  io::ConfigSchema schema() { return {{"training.epochs", &epochs, "epochs"}, {"optimiser.lr", &lr, "lr"}}; }
};

TEST(RunDirectory, ANewRunStoresItsResolvedConfig) {
  const auto root = test::output_dir("run_new") / "runs" / "a";
  Settings s;
  const std::vector<std::string> overrides = {"training.epochs=3"};
  const RunStart start = start_run(s.schema(), "", root.string(), "", overrides, [] {});
  EXPECT_FALSE(start.resume);
  EXPECT_EQ(s.epochs, 3);
  EXPECT_FALSE(std::filesystem::exists(root));  // only once the trainer has checked its inputs
  prepare_run_directory(start.run, start.config_yaml, start.resume);
  EXPECT_EQ(read_run_config(start.run), start.config_yaml);
  EXPECT_NE(start.config_yaml.find("epochs: 3"), std::string::npos);
}

TEST(RunDirectory, ARunIsNotStartedTwice) {
  const auto root = test::output_dir("run_twice");
  Settings s;
  const RunStart first = start_run(s.schema(), "", root.string(), "", {}, [] {});
  prepare_run_directory(first.run, first.config_yaml, first.resume);
  EXPECT_THROW(start_run(s.schema(), "", root.string(), "", {}, [] {}), Error);
  EXPECT_THROW(prepare_run_directory(first.run, first.config_yaml, false), Error);
}

TEST(RunDirectory, ResumeReadsTheRunsConfigAndKeepsNewOverrides) {
  const auto root = test::output_dir("run_resume");
  {
    Settings s;
    const std::vector<std::string> overrides = {"optimiser.lr=0.5"};
    const RunStart start = start_run(s.schema(), "", root.string(), "", overrides, [] {});
    prepare_run_directory(start.run, start.config_yaml, start.resume);
  }
  Settings s;
  const std::vector<std::string> more = {"training.epochs=40"};
  const RunStart start = start_run(s.schema(), "", "", root.string(), more, [] {});
  EXPECT_TRUE(start.resume);
  EXPECT_EQ(s.lr, 0.5);
  EXPECT_EQ(s.epochs, 40);
  prepare_run_directory(start.run, start.config_yaml, start.resume);
  Settings again;
  start_run(again.schema(), "", "", root.string(), {}, [] {});
  EXPECT_EQ(again.epochs, 40);  // written back
}

TEST(RunDirectory, TheCheckRunsBeforeAnythingIsCreated) {
  const auto root = test::output_dir("run_check") / "never";
  Settings s;
  EXPECT_THROW(start_run(s.schema(), "", root.string(), "", {}, [] { throw Error("training.epochs: no"); }), Error);
  EXPECT_FALSE(std::filesystem::exists(root));
}

TEST(RunDirectory, NeedsExactlyOneOfRunDirAndResume) {
  Settings s;
  EXPECT_THROW(start_run(s.schema(), "", "", "", {}, [] {}), Error);
  const auto root = test::output_dir("run_both");
  EXPECT_THROW(start_run(s.schema(), "", root.string(), root.string(), {}, [] {}), Error);
  EXPECT_THROW(start_run(s.schema(), "", "", (root / "absent").string(), {}, [] {}), Error);
}

}  // namespace
}  // namespace dancepro::train

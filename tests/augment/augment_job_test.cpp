#include "dancepro/augment/augment_job.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "dancepro/io/error.hpp"
#include "dancepro/io/npy.hpp"
#include "dancepro/motion/bvh.hpp"
#include "shared_inputs.hpp"
#include "support/dancer_files.hpp"
#include "support/test_paths.hpp"

namespace dancepro::augment {
namespace {

namespace fs = std::filesystem;

// The two shortest val dances (426 and 432 frames).
const std::vector<std::string> kDances = {"gHO_sBM_cAll_d20_mHO5_ch01", "gJB_sBM_cAll_d08_mJB5_ch01"};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path write_list(const fs::path& dir, const std::vector<std::string>& names) {
  std::ofstream out(dir / "list.txt");
  for (const auto& n : names) out << n << "\n";
  return dir / "list.txt";
}

AugmentJob job_for(const std::vector<std::string>& names, const fs::path& dir, int copies) {
  InputSources sources;
  sources.split = write_list(dir, names);
  sources.bvh_dir = professional_bvh_dir();
  AugmentJob job;
  job.inputs = list_dances(sources);
  job.out_dir = dir / "out";
  job.copies = copies;
  job.seed = 11;
  job.show_progress = false;
  job.config.ik.iterations = 4;  // these tests are about files, not about the IK's convergence
  return job;
}

nlohmann::json manifest_of(const fs::path& out) {
  std::ifstream in(out / "manifest.json");
  return nlohmann::json::parse(in);
}

TEST(RunAugmentJob, WritesEveryCopyAndTheManifest) {
  const auto dir = test::output_dir("job");
  const auto job = job_for(kDances, dir, 2);
  const auto report = run_augment_job(job);
  ASSERT_EQ(report.items.size(), 4u);
  EXPECT_TRUE(report.skipped.empty());
  const auto manifest = manifest_of(job.out_dir);
  ASSERT_EQ(manifest["items"].size(), 4u);
  EXPECT_EQ(manifest["items"][1]["name"], kDances[0] + "_2");
  EXPECT_EQ(manifest["items"][2]["name"], kDances[1] + "_1");
  for (const auto& item : manifest["items"]) {
    const auto professional = motion::read_bvh(professional_bvh_dir() / (item["professional"].get<std::string>() + ".bvh"));
    const auto amateur = motion::read_bvh(job.out_dir / item["bvh"].get<std::string>());
    EXPECT_EQ(amateur.frame_count, professional.frame_count);
    ASSERT_EQ(amateur.joints.size(), professional.joints.size());
    for (std::size_t j = 0; j < amateur.joints.size(); ++j) {
      EXPECT_EQ(amateur.joints[j].name, professional.joints[j].name);
      EXPECT_EQ(amateur.joints[j].channels, professional.joints[j].channels);
    }
    const auto gt = io::read_npy(job.out_dir / item["gt_index"].get<std::string>());
    EXPECT_EQ(gt.dtype, io::DType::Float64);
    EXPECT_EQ(gt.shape, std::vector<std::int64_t>{professional.frame_count});
  }
}

TEST(RunAugmentJob, OutputIsByteIdenticalForAnyThreadCount) {
  const auto dir = test::output_dir("threads");
  auto job = job_for(kDances, dir, 2);
  job.threads = 1;
  job.out_dir = dir / "one";
  run_augment_job(job);
  job.threads = 2;
  job.out_dir = dir / "two";
  run_augment_job(job);
  for (const auto& entry : fs::directory_iterator(dir / "one")) {
    const auto name = entry.path().filename();
    EXPECT_EQ(slurp(entry.path()), slurp(dir / "two" / name)) << name;
  }
  // The manifest records the output folder only through relative paths, which are the same here.
  EXPECT_EQ(manifest_of(dir / "one")["items"].size(), 4u);
}

TEST(RunAugmentJob, ACopyDependsOnlyOnTheSeedTheNameAndTheCopy) {
  const auto dir = test::output_dir("alone");
  auto both = job_for(kDances, dir, 1);
  both.out_dir = dir / "both";
  run_augment_job(both);
  auto alone = job_for({kDances[1]}, dir, 1);
  alone.out_dir = dir / "alone";
  run_augment_job(alone);
  const std::string stem = kDances[1] + "_1";
  EXPECT_EQ(slurp(dir / "both" / (stem + ".bvh")), slurp(dir / "alone" / (stem + ".bvh")));
  EXPECT_EQ(slurp(dir / "both" / (stem + ".gt_index.npy")),
            slurp(dir / "alone" / (stem + ".gt_index.npy")));
}

TEST(RunAugmentJob, BadInputsAreSkippedWithTheirReasonAndTheRestGoOn) {
  const auto dir = test::output_dir("bad");
  const auto in = dir / "in";
  fs::create_directories(in);
  const std::string good = slurp(professional_bvh_dir() / (kDances[0] + ".bvh"));
  std::ofstream(in / "a_good.bvh") << good;
  std::ofstream(in / "b_truncated.bvh") << good.substr(0, good.size() / 2);
  // Three frames: keep the header and the first three frame lines, and say so.
  {
    std::istringstream lines(good);
    std::ostringstream out;
    std::string line;
    int frame_lines = -1;
    while (std::getline(lines, line) && frame_lines < 3) {
      if (line.rfind("Frames:", 0) == 0) line = "Frames: 3";
      if (frame_lines >= 0) ++frame_lines;
      if (line.rfind("Frame Time:", 0) == 0) frame_lines = 0;
      out << line << "\n";
    }
    std::ofstream(in / "c_short.bvh") << out.str();
  }
  {
    std::string renamed = good;
    renamed.replace(renamed.find("LeftForeArm"), 11, "LeftElbow00");
    std::ofstream(in / "d_no_forearm.bvh") << renamed;
  }
  motion::write_bvh(in / "e_keyed_positions.bvh",
                    test::with_reference_root(motion::read_bvh(professional_bvh_dir() / (kDances[0] + ".bvh")), "Reference"));
  InputSources sources;
  sources.input_dir = in;
  AugmentJob job;
  job.inputs = list_dances(sources);
  job.out_dir = dir / "out";
  job.copies = 1;
  job.show_progress = false;
  job.config.ik.iterations = 2;
  const auto report = run_augment_job(job);
  ASSERT_EQ(report.items.size(), 1u);
  EXPECT_EQ(report.items[0].input.name, "a_good");
  ASSERT_EQ(report.skipped.size(), 4u);
  EXPECT_EQ(report.skipped[0].name, "b_truncated");
  EXPECT_EQ(report.skipped[1].name, "c_short");
  EXPECT_NE(report.skipped[1].reason.find("too short"), std::string::npos) << report.skipped[1].reason;
  EXPECT_EQ(report.skipped[2].name, "d_no_forearm");
  EXPECT_NE(report.skipped[2].reason.find("LeftForeArm"), std::string::npos) << report.skipped[2].reason;
  EXPECT_EQ(report.skipped[3].name, "e_keyed_positions");
  EXPECT_NE(report.skipped[3].reason.find("position channels on joints other than the root"), std::string::npos)
      << report.skipped[3].reason;
  EXPECT_EQ(manifest_of(job.out_dir)["skipped"].size(), 4u);
  for (const auto& entry : fs::directory_iterator(job.out_dir))
    EXPECT_EQ(entry.path().filename().string().find("b_truncated"), std::string::npos);
}

TEST(RunAugmentJob, AnUnwritableOutputIsAnError) {
  const auto dir = test::output_dir("unwritable");
  auto job = job_for({kDances[0]}, dir, 1);
  std::ofstream(dir / "file") << "x";
  job.out_dir = dir / "file" / "out";  // below a regular file
  EXPECT_THROW(run_augment_job(job), Error);
}

}  // namespace
}  // namespace dancepro::augment

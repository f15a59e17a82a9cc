// Many dances: pairing dances with songs, list files, running on several threads, and a bad file
// among good ones.
#include "dancepro/pipeline/enhance_jobs.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "dancepro/io/error.hpp"
#include "dancepro/io/npy.hpp"
#include "pipeline_fixtures.hpp"
#include "support/test_paths.hpp"

namespace dancepro::pipeline {
namespace {

namespace fs = std::filesystem;

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

TEST(EnhanceJobs, SongsAreFoundByStemOrByTheAistppSongId) {
  const fs::path dir = test::output_dir("songs");
  write_text(dir / "solo.wav", "");
  write_text(dir / "mBR0.mp3", "");
  EXPECT_EQ(find_song(dir, "solo"), dir / "solo.wav");
  EXPECT_EQ(find_song(dir, "gBR_sBM_cAll_d04_mBR0_ch01"), dir / "mBR0.mp3");
  EXPECT_EQ(find_song(dir, "gBR_sBM_cAll_d04_mBR0_ch01_3"), dir / "mBR0.mp3");  // an amateur copy
  EXPECT_FALSE(find_song(dir, "gHO_sBM_cAll_d20_mHO5_ch01"));
}

TEST(EnhanceJobs, AFolderGivesOneJobPerDanceAndSaysWhichHaveNoSong) {
  const fs::path in = test::output_dir("in"), music = test::output_dir("music");
  write_text(in / "b.bvh", "");
  write_text(in / "a.bvh", "");
  write_text(in / "notes.txt", "");
  write_text(music / "a.flac", "");
  const std::vector<EnhanceJob> jobs = jobs_from_folders(in, music);
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[0].name, "a");
  EXPECT_EQ(jobs[0].song, music / "a.flac");
  EXPECT_TRUE(jobs[0].problem.empty());
  EXPECT_EQ(jobs[1].name, "b");
  EXPECT_NE(jobs[1].problem.find("no song"), std::string::npos);
  EXPECT_THROW(jobs_from_folders(music, in), Error);  // no .bvh there
}

TEST(EnhanceJobs, AListFileTakesPairsAndOffsetsRelativeToItsFolder) {
  const fs::path dir = test::output_dir("list");
  write_text(dir / "pairs.txt", "# dance song offset\n\nx/one.bvh\tsongs/one song.wav\t1.5\n/abs/two.bvh /abs/two.mp3\n");
  const std::vector<EnhanceJob> jobs = jobs_from_list(dir / "pairs.txt");
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[0].dance, dir / "x/one.bvh");
  EXPECT_EQ(jobs[0].song, dir / "songs/one song.wav");
  EXPECT_EQ(jobs[0].music_offset_s, 1.5);
  EXPECT_EQ(jobs[1].dance, fs::path("/abs/two.bvh"));
  EXPECT_EQ(jobs[1].music_offset_s, 0);
  write_text(dir / "bad.txt", "a.bvh\n");
  try {
    jobs_from_list(dir / "bad.txt");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.line(), 1);
  }
  write_text(dir / "offset.txt", "a.bvh a.wav soon\n");
  EXPECT_THROW(jobs_from_list(dir / "offset.txt"), Error);
  write_text(dir / "twice.txt", "a.bvh a.wav\nb/a.bvh b.wav\n");
  EXPECT_THROW(jobs_from_list(dir / "twice.txt"), Error);
}

TEST(EnhanceJobs, ABadDanceIsReportedAndTheOthersAreWritten) {
  const fs::path in = test::output_dir("batch_in"), out = test::output_dir("batch_out");
  const testing::ValInputs& v = testing::val_inputs();
  fs::copy_file(v.files.bvh, in / (v.files.name + ".bvh"));
  fs::copy_file(testing::val_inputs(2).files.bvh, in / (testing::val_inputs(2).files.name + ".bvh"));
  write_text(in / "broken_mBR0_x.bvh", "HIERARCHY\nROOT Hips\n{\n");
  const std::vector<EnhanceJob> jobs = jobs_from_folders(in, v.files.song.parent_path());
  ASSERT_EQ(jobs.size(), 3u);
  std::vector<std::string> seen;
  const EnhanceOptions options;
  const BatchOutputs outputs{out, true, "png", 6};
  const ReportContext context;
  const std::vector<JobOutcome> outcomes = run_jobs(testing::shipped_enhancer(), jobs, options, outputs, context, 2,
                                                    [&](const JobOutcome& o) { seen.push_back(o.job.name); });
  EXPECT_EQ(seen.size(), 3u);
  ASSERT_EQ(outcomes.size(), 3u);
  EXPECT_FALSE(outcomes[0].ok);  // broken… sorts first
  EXPECT_NE(outcomes[0].error.find("broken_mBR0_x.bvh"), std::string::npos) << outcomes[0].error;
  EXPECT_FALSE(fs::exists(out / "broken_mBR0_x.bvh"));
  for (std::size_t i = 1; i < 3; ++i) {
    EXPECT_TRUE(outcomes[i].ok) << outcomes[i].error;
    for (const char* suffix : {".bvh", ".alignment.npy", ".report.json", ".affinity.png"})
      EXPECT_TRUE(fs::exists(out / (outcomes[i].job.name + suffix))) << suffix;
    EXPECT_EQ(io::read_npy(out / (outcomes[i].job.name + ".alignment.npy")).size(), outcomes[i].frames);
  }
  const std::string table = format_job_table(outcomes);
  EXPECT_NE(table.find("3 dances: 2 written, 1 failed"), std::string::npos) << table;
}

}  // namespace
}  // namespace dancepro::pipeline

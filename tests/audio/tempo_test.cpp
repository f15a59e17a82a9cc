#include "dancepro/audio/tempo.hpp"

#include <gtest/gtest.h>

#include "dancepro/io/error.hpp"
#include "golden_cases.hpp"
#include "support/float_tolerance.hpp"

namespace dancepro::audio {
namespace {

class TempoGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(TempoGolden, EstimateFromLibrosasEnvelopeIsLibrosasTempo) {
  const test::GoldenCase c = test::golden_case(GetParam());
  const std::vector<float> onset = test::read_golden_vector(c.json["exact"]["arrays"]["onset"]["file"]);
  // Exact on any CPU: the tempo is the bpm of the tempogram's best bin, a discrete value; the
  // float64 FFT's rounding (≈ 1e-15 of the tempogram, whichever codelets FFTW picks) could only
  // change an exact tie between bins.
  EXPECT_DOUBLE_EQ(estimate_tempo(onset, 44100, 735), c.json["exact"]["tempo_bpm"].get<double>());
}

INSTANTIATE_TEST_SUITE_P(Golden, TempoGolden, ::testing::ValuesIn(test::preset_case_names()),
                         test::CaseName());

TEST(TempogramWindow, IsEightSecondsOfFrames) {
  EXPECT_EQ(tempogram_window(44100, 735, {}), 480);
  EXPECT_EQ(tempogram_window(22050, 512, {}), 344);  // int(8 · 22050) / 512
}

TEST(Tempo, FindsThePeriodOfAnImpulseTrain) {
  // Impulses every 25 frames at 60 frames/s: 144 bpm (the prior around 120 does not move it).
  std::vector<float> onset(1200, 0.0f);
  for (std::size_t t = 10; t < onset.size(); t += 25) onset[t] = 1.0f;
  EXPECT_DOUBLE_EQ(estimate_tempo(onset, 60 * 735, 735), 144.0);
}

TEST(MeanTempogram, IsOneAtLagZeroAndPeaksAtThePeriod) {
  std::vector<float> onset(600, 0.0f);
  for (std::size_t t = 0; t < onset.size(); t += 20) onset[t] = 1.0f;
  const std::vector<double> tg = mean_tempogram(onset, 120);
  // Exact but for the mean's rounding: each window's autocorrelation is normalised by its
  // largest lag, which is lag 0 (x/x = 1 whatever the FFT's rounding), and 600 of them are
  // summed and averaged in float64.
  EXPECT_NEAR(tg[0], 1.0, dancepro::test::rounding_bound(1.0, {600}, dancepro::test::kFloat64Roundoff));
  EXPECT_GT(tg[20], tg[19]);
  EXPECT_GT(tg[20], tg[21]);
  EXPECT_GT(tg[20], tg[30]);
}

TEST(Tempo, RejectsNonPositiveOptions) {
  const std::vector<float> onset(100, 1.0f);
  EXPECT_THROW(estimate_tempo(onset, 44100, 735, {.start_bpm = 0}), Error);
  EXPECT_THROW(estimate_tempo(onset, 44100, 0), Error);
}

}  // namespace
}  // namespace dancepro::audio

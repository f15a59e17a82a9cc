#include "dancepro/audio/onset.hpp"

#include <gtest/gtest.h>

#include "dancepro/audio/music_features.hpp"
#include "dancepro/io/error.hpp"
#include "golden_cases.hpp"

namespace dancepro::audio {
namespace {

const OnsetOptions kExactOnset{.hop = 735};

TEST(OnsetStrength, ReproducesLibrosaBitForBitFromTheSameDb) {
  // The cases that store the whole exact dB: onset_strength on librosa's own dB must give
  // librosa's envelope exactly (sequential float32 band mean, two leading zeros).
  for (const std::string name : {"synth_click120", "synth_chirp", "mBR0"}) {
    const test::GoldenCase c = test::golden_case(name);
    const Spectrogram db = test::read_golden_matrix(c.json["exact"]["arrays"]["db"]["file"]);
    const std::vector<float> golden = test::read_golden_vector(c.json["exact"]["arrays"]["onset"]["file"]);
    EXPECT_EQ(onset_strength(db, kExactOnset), golden) << name;
  }
}

TEST(OnsetStrength, MedianAggregateReproducesLibrosaBitForBit) {
  const test::GoldenCase c = test::golden_case("mBR0");
  const Spectrogram db = test::read_golden_matrix(c.json["exact"]["arrays"]["db"]["file"]);
  const test::GoldenCase alt = test::golden_case("mBR0_alt");
  const auto& variant = alt.json["variants"]["onset_median"];
  OnsetOptions o = kExactOnset;
  o.aggregate = OnsetAggregate::Median;
  EXPECT_EQ(onset_strength(db, o), test::read_golden_vector(variant["arrays"]["onset"]["file"]));
}

class OnsetGolden : public ::testing::TestWithParam<std::string> {};

// The onset strength is a band mean of positive dB rises, max(0, x[t] − x[t − lag]): with every
// dB value within the parity requirement ε = 0.01 dB of librosa's (decibels_test.cpp), a rise
// moves by at most 2ε, and neither max(0, ·) nor the mean can move it more. (A relative
// criterion cannot hold for an envelope near 0, whose rises cancel.)
TEST_P(OnsetGolden, ExactPresetMatchesLibrosaWithinTwiceTheDbParity) {
  DANCEPRO_REQUIRE_DECODER();
  const test::GoldenCase c = test::golden_case(GetParam());
  const FeaturePreset preset = exact_preset();
  const std::vector<float> onset =
      preset_onset(test::golden_input_db(c, preset), preset);
  const std::vector<float> golden = test::read_golden_vector(c.json["exact"]["arrays"]["onset"]["file"]);
  ASSERT_EQ(onset.size(), golden.size());
  const double tolerance = 2 * 0.01;
  for (std::size_t t = 0; t < golden.size(); ++t) ASSERT_NEAR(onset[t], golden[t], tolerance) << "frame " << t;
}

INSTANTIATE_TEST_SUITE_P(Golden, OnsetGolden, ::testing::ValuesIn(test::preset_case_names()),
                         test::CaseName());

TEST(OnsetStrength, AveragesRisesOverBandsAndShiftsByLagPlusCentring) {
  // Two bands, four frames. Rises from frame j to j + 1: band 0: +1, −2 → 0, +5; band 1: +3, +1, 0.
  Spectrogram db(2, 4);
  db << 0, 1, -1, 4,
        0, 3, 4, 4;
  // hop 512, n_fft 2048: shift = 1 + 2048/1024 = 3 frames.
  const std::vector<float> centred = onset_strength(db, {.hop = 512});
  EXPECT_EQ(centred, (std::vector<float>{0, 0, 0, 2.0f}));
  const std::vector<float> uncentred = onset_strength(db, {.hop = 512, .center = false});
  EXPECT_EQ(uncentred, (std::vector<float>{0, 2.0f, 0.5f, 2.5f}));
}

TEST(OnsetStrength, MaxFilteredReferenceSuppressesVibrato) {
  // A peak moving up one band per frame rises against its own band, not against the max over
  // its neighbours (SuperFlux).
  Spectrogram db = Spectrogram::Zero(5, 3);
  db(1, 0) = 10;
  db(2, 1) = 10;
  db(3, 2) = 10;
  const std::vector<float> plain = onset_strength(db, {.hop = 512, .center = false});
  const std::vector<float> filtered = onset_strength(db, {.hop = 512, .max_size = 3, .center = false});
  // Within 4 ulps: integer rises summed exactly, one division by 5.
  EXPECT_FLOAT_EQ(plain[1], 10.0f / 5);
  EXPECT_FLOAT_EQ(filtered[1], 0.0f);
}

TEST(OnsetStrength, RejectsALagBelowOne) {
  EXPECT_THROW(onset_strength(Spectrogram::Zero(2, 4), {.hop = 512, .lag = 0}), Error);
}

}  // namespace
}  // namespace dancepro::audio

#include "dancepro/augment/config.hpp"

#include <gtest/gtest.h>

#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"

namespace dancepro::augment {
namespace {

std::string dumped(AugmentConfig config) { return io::dump_config(augment_config_schema(config), false); }

TEST(AugmentConfig, DefaultsAreThePapersAndTheCodes) {
  const AugmentConfig c;
  EXPECT_EQ(c.beats.threshold, -0.5);
  EXPECT_EQ(c.beats.min_gap, 60);
  EXPECT_EQ(c.keys.spacing, 180);
  EXPECT_EQ(c.keys.min_count, 4);
  EXPECT_EQ(c.spatial.alpha, 1.1);
  EXPECT_EQ(c.spatial.beta, 1.3);
  EXPECT_EQ(c.temporal.alpha, 50);
  EXPECT_EQ(c.temporal.beta, 0);
  EXPECT_EQ(c.ik.iterations, 20);
  EXPECT_EQ(c.ik.damping, 4.0);
  EXPECT_EQ(c.spatial.limb_joints.size(), 12u);
  EXPECT_EQ(c.spatial.spine_joints.size(), 4u);
  EXPECT_EQ(quirks_of(c), Quirks::Dancepro);
  EXPECT_EQ(rng_stream_of(c), RngStream::Dancepro);
}

TEST(AugmentConfig, ShippedConfigFileHoldsTheDefaults) {
  AugmentConfig loaded;
  io::load_config(augment_config_schema(loaded),
                  test::source_dir() / "configs/augment.yaml", {});
  EXPECT_EQ(dumped(loaded), dumped(AugmentConfig{}));
}

TEST(AugmentConfig, OverridesReachTheNestedSettings) {
  AugmentConfig c;
  const std::vector<std::string> overrides = {"temporal.alpha=0", "quirks=authors",
                                              "spatial.spine_joints=[Spine]"};
  io::load_config(augment_config_schema(c), {}, overrides);
  EXPECT_EQ(c.temporal.alpha, 0);
  EXPECT_EQ(quirks_of(c), Quirks::Authors);
  EXPECT_EQ(c.spatial.spine_joints, std::vector<std::string>{"Spine"});
}

TEST(AugmentConfig, UnknownQuirksAreRejected) {
  AugmentConfig c;
  const std::vector<std::string> overrides = {"quirks=mine"};
  EXPECT_THROW(io::load_config(augment_config_schema(c), {}, overrides), Error);
}

TEST(AugmentConfig, ValidateNamesTheBadField) {
  AugmentConfig c;
  c.keys.min_count = 1;
  try {
    validate(c);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("keys.min_count"), std::string::npos) << e.what();
  }
  c = {};
  c.spatial.up = {0, 0, 0};
  EXPECT_THROW(validate(c), Error);
}

}  // namespace
}  // namespace dancepro::augment

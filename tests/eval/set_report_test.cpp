#include "dancepro/eval/set_report.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace dancepro::eval {
namespace {

// A two-dance result, as evaluate_set would return it.
struct Example {
  AmateurManifest manifest;
  SetMetrics metrics;
  EvalOptions options;
};

Example example() {
  Example e;
  e.manifest.file = "set/manifest.json";
  e.manifest.schema = "amateur_val";
  e.manifest.version = 1;
  e.metrics.dances = {{"a_1", 480, 20.0, 3.0}, {"b_1", 520, 30.0, 4.0}};
  e.metrics.time_error = 25.0;
  e.metrics.time_error_spread = {25.0, 20.0, 25.0, 30.0, 2};
  e.metrics.pose_error = 3.5;
  e.metrics.pose_error_spread = {3.5, 3.0, 3.5, 4.0, 2};
  e.metrics.fid_k = 14.5;
  e.metrics.fid_g = 9.25;
  e.metrics.smpl_metres_per_unit = 0.0592;
  e.metrics.reference_count = 2;
  e.metrics.joint_map = "aistpp";
  return e;
}

TEST(UntouchedInputReport, TableShowsEachMetricWithItsOptions) {
  const Example e = example();
  const std::string table = format_set_table(e.manifest, e.metrics, e.options, false);
  EXPECT_NE(table.find("2 amateur dances of set/manifest.json (schema amateur_val) vs 2 professional"), std::string::npos) << table;
  EXPECT_NE(table.find("TimeError (frames)"), std::string::npos) << table;
  EXPECT_NE(table.find("PoseError (root-centred, 20 joints)"), std::string::npos) << table;
  EXPECT_NE(table.find("FID_k (63-dim, fixed EE, reference norm)"), std::string::npos) << table;
  EXPECT_NE(table.find("14.5000"), std::string::npos) << table;
  EXPECT_NE(table.find("FID_g (32-dim, 0.0592 m/unit, reference norm)"), std::string::npos) << table;
  EXPECT_EQ(table.find("a_1"), std::string::npos) << table;
  EXPECT_NE(table.find("BeatAlign (bailando, sigma 3 frames)                   -  (no music beats"), std::string::npos)
      << table;
}

TEST(UntouchedInputReport, TableShowsTheBeatAlignScoreOfBothSides) {
  Example e = example();
  e.metrics.beat_align = 0.1642;
  e.metrics.professional_beat_align = 0.2246;
  const std::string table = format_set_table(e.manifest, e.metrics, e.options, false);
  EXPECT_NE(table.find("0.1642  (professional 0.2246)"), std::string::npos) << table;
}

TEST(UntouchedInputReport, TableListsDancesOnRequestAndNamesTheOptions) {
  Example e = example();
  e.options.pose_space = PoseSpace::Global;
  e.options.pose_include_root = true;
  e.options.pooling = Pooling::Frames;
  e.options.kinetic.legacy_energy_expenditure = true;
  e.options.fid_normalisation = FeatureNormalisation::Union;
  const std::string table = format_set_table(e.manifest, e.metrics, e.options, true);
  EXPECT_NE(table.find("a_1"), std::string::npos) << table;
  EXPECT_NE(table.find("PoseError (global, 21 joints, frame-pooled)"), std::string::npos) << table;
  EXPECT_NE(table.find("legacy EE, union norm"), std::string::npos) << table;
}

TEST(UntouchedInputReport, TableCallsAFidWithUnscalableDimensionsIllDefined) {
  Example e = example();
  e.metrics.fid_g = 3e16;
  e.metrics.fid_g_unscalable = {27, 28};
  const std::string table = format_set_table(e.manifest, e.metrics, e.options, false);
  EXPECT_NE(table.find("ill-defined (3e+16): dimension(s) 27,28 constant in the reference set"), std::string::npos)
      << table;
}

TEST(UntouchedInputReport, JsonRecordsEveryOptionAndEveryDance) {
  Example e = example();
  e.options.pooling = Pooling::Frames;
  const auto report = nlohmann::json::parse(format_set_json(e.manifest, e.metrics, e.options));
  EXPECT_EQ(report["alignment"], "identity");
  const auto& options = report["options"];
  EXPECT_EQ(options["joint_map"], "aistpp");
  EXPECT_EQ(options["pose_space"], "root-centred");
  EXPECT_EQ(options["pose_joints"], 20);
  EXPECT_EQ(options["pool"], "frames");
  EXPECT_EQ(options["kinetic"]["legacy_ee"], false);
  EXPECT_EQ(options["kinetic"]["window"], 2);
  EXPECT_EQ(options["fid_norm"], "reference");
  EXPECT_EQ(options["fid_g_joints"]["belly"], "spine");
  EXPECT_EQ(report["metrics"]["time_error"]["value"], 25.0);
  EXPECT_EQ(report["metrics"]["pose_error"]["max"], 4.0);
  EXPECT_EQ(report["metrics"]["fid_k"], 14.5);
  EXPECT_EQ(report["metrics"]["references"], 2);
  ASSERT_EQ(report["dances"].size(), 2u);
  EXPECT_EQ(report["dances"][1]["name"], "b_1");
  EXPECT_EQ(report["dances"][1]["frames"], 520);
}

TEST(UntouchedInputReport, JsonWritesAMetricNotComputedAsNull) {
  Example e = example();
  e.options.geometric = false;
  e.metrics.fid_g = std::numeric_limits<double>::quiet_NaN();
  const auto report = nlohmann::json::parse(format_set_json(e.manifest, e.metrics, e.options));
  EXPECT_TRUE(report["metrics"]["fid_g"].is_null());
  EXPECT_EQ(report["options"]["fid_g"], false);
}

}  // namespace
}  // namespace dancepro::eval

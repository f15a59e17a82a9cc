// The feedback file: the schema `view --feedback` reads, the keys added to it, nulls and rounding.
#include "dancepro/pipeline/feedback_json.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <set>

#include "support/test_paths.hpp"

namespace dancepro::pipeline {
namespace {

using nlohmann::json;

// A feedback made by hand: three beats (one without kinematic beats near), one passage, two
// limbs of two intervals.
DanceFeedback hand_made_feedback() {
  DanceFeedback f;
  f.duration_s = 2.0166666666666666;
  f.beats = {{31, 31 / 60.0, 100.0000000000001, 98.3333333, 0.0},
             {61, 61 / 60.0, 66.666666666, std::nullopt, -16.6666666},
             {91, 91 / 60.0, 33.3333333, 33.3333333, std::nullopt}};
  f.before = {66.666666666, 2.0 / 3, 3};
  f.before_kinematic = {65.8333333, 0.5, 2};
  f.after = {8.3333333, 1, 2};
  f.worst_passages = {{0, 2, 31 / 60.0, 61 / 60.0, 83.333333333}};
  LimbAmplitude arm{0, 1.2345678, {{31, 61, 2.0, 2.5, 1.25}, {61, 91, 0.01, 0.02, std::nullopt}}};
  LimbAmplitude spine{4, std::nullopt, {{31, 61, 0, 0, std::nullopt}, {61, 91, 0, 0, std::nullopt}}};
  f.limbs = {arm, spine};
  return f;
}

std::set<std::string> keys_of(const json& object) {
  std::set<std::string> keys;
  for (const auto& item : object.items()) keys.insert(item.key());
  return keys;
}

TEST(FeedbackJson, HoldsTheSchemaTheViewReadsAndTheKeysAddedToIt) {
  const json j = json::parse(feedback_json(hand_made_feedback()));
  EXPECT_EQ(keys_of(j), (std::set<std::string>{"schema", "version", "fps", "duration_s", "beats", "summary",
                                                "worst_passages", "limbs"}));
  EXPECT_EQ(j["schema"], "dancepro.feedback");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["fps"], 60.0);
  EXPECT_EQ(keys_of(j["beats"][0]),
            (std::set<std::string>{"time_s", "offset_ms_before", "offset_ms_after", "offset_ms_before_kinematic"}));
  EXPECT_EQ(keys_of(j["summary"]), (std::set<std::string>{"before", "after", "before_kinematic"}));
  EXPECT_EQ(keys_of(j["summary"]["before"]), (std::set<std::string>{"mean_abs_ms", "within_50ms"}));
  EXPECT_EQ(keys_of(j["worst_passages"][0]), (std::set<std::string>{"start_s", "end_s", "mean_abs_offset_ms"}));
  EXPECT_EQ(keys_of(j["limbs"][0]), (std::set<std::string>{"limb", "label", "ratio", "intervals"}));
  EXPECT_EQ(keys_of(j["limbs"][0]["intervals"][0]), (std::set<std::string>{"start_s", "end_s", "ratio"}));
  EXPECT_EQ(j["limbs"][0]["limb"], "left_arm");
  EXPECT_EQ(j["limbs"][0]["label"], "left arm");
  EXPECT_EQ(j["limbs"][1]["limb"], "spine_head");
}

TEST(FeedbackJson, WhatWasNotMeasuredIsNull) {
  const json j = json::parse(feedback_json(hand_made_feedback()));
  EXPECT_TRUE(j["beats"][1]["offset_ms_before_kinematic"].is_null());
  EXPECT_TRUE(j["beats"][2]["offset_ms_after"].is_null());
  EXPECT_TRUE(j["limbs"][0]["intervals"][1]["ratio"].is_null());
  EXPECT_TRUE(j["limbs"][1]["ratio"].is_null());
  DanceFeedback none = hand_made_feedback();
  none.before = {};
  const json k = json::parse(feedback_json(none));
  EXPECT_TRUE(k["summary"]["before"]["mean_abs_ms"].is_null());
  EXPECT_TRUE(k["summary"]["before"]["within_50ms"].is_null());
}

TEST(FeedbackJson, NumbersAreRoundedToWhatCanBeReadOff) {
  const std::string text = feedback_json(hand_made_feedback());
  const json j = json::parse(text);
  EXPECT_EQ(j["duration_s"], 2.0167);
  EXPECT_EQ(j["beats"][0]["time_s"], 0.5167);  // frame 31: 0.516666… s, to 0.1 ms
  EXPECT_EQ(j["beats"][0]["offset_ms_before"], 100.0);
  EXPECT_EQ(j["beats"][1]["offset_ms_after"], -16.67);
  EXPECT_EQ(j["summary"]["before"]["within_50ms"], 0.6667);
  EXPECT_EQ(j["worst_passages"][0]["end_s"], 1.0167);
  EXPECT_EQ(j["worst_passages"][0]["mean_abs_offset_ms"], 83.33);
  EXPECT_EQ(j["limbs"][0]["ratio"], 1.2346);
  EXPECT_EQ(j["limbs"][0]["intervals"][0]["start_s"], 0.5167);
  EXPECT_EQ(j["limbs"][0]["intervals"][0]["ratio"], 1.25);
  // Printed as the decimals they are, not as the nearest binary fraction's long expansion.
  EXPECT_NE(text.find("0.5167,"), std::string::npos) << text;
  EXPECT_EQ(text.find("00000000"), std::string::npos) << text;
}

TEST(FeedbackJson, IsWrittenWhole) {
  const auto dir = test::output_dir("feedback_json");
  write_feedback(dir / "f.json", hand_made_feedback());
  std::ifstream in(dir / "f.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, feedback_json(hand_made_feedback()));
}

}  // namespace
}  // namespace dancepro::pipeline

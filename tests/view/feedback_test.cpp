#include "dancepro/view/feedback.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>

#include "dancepro/io/error.hpp"
#include "view_fixtures.hpp"

namespace dancepro::view {
namespace {

using nlohmann::json;

json example_json() { return json::parse(test::read_text(test::example_feedback())); }

TEST(Feedback, ReadsTheExampleFile) {
  const Feedback f = read_feedback(test::example_feedback());
  EXPECT_EQ(f.fps, 60.0);
  EXPECT_EQ(f.duration_s, 8.0);
  ASSERT_EQ(f.beats.size(), 15u);
  EXPECT_EQ(f.beats[0].time_s, 0.52);
  EXPECT_EQ(f.beats[1].offset_ms_before, 21.6);
  EXPECT_FALSE(f.beats[3].offset_ms_before.has_value());
  EXPECT_FALSE(f.beats[11].offset_ms_after.has_value());
  EXPECT_EQ(f.before.mean_abs_ms, 25.2);
  EXPECT_EQ(f.after.within_50ms, 1.0);
  ASSERT_EQ(f.worst_passages.size(), 2u);
  EXPECT_EQ(f.worst_passages[0].end_s, 3.6);
  ASSERT_EQ(f.limbs.size(), 5u);
  EXPECT_EQ(f.limbs[0].limb, "left_arm");
  EXPECT_EQ(f.limbs[4].label, "spine and head");
  EXPECT_EQ(f.limbs[0].ratio, 1.21);
  ASSERT_EQ(f.limbs[2].intervals.size(), 16u);
  EXPECT_FALSE(f.limbs[2].intervals[0].ratio.has_value());
}

TEST(Feedback, FormatReadsBackToTheSameFile) {
  const Feedback f = read_feedback(test::example_feedback());
  const std::string text = format_feedback(f);
  EXPECT_EQ(json::parse(text), example_json());
  EXPECT_EQ(format_feedback(parse_feedback(text)), text);
}

TEST(Feedback, AcceptsNoBeatsNullSummariesAndNoLimbs) {
  json doc = example_json();
  doc["beats"] = json::array();
  doc["summary"]["before"] = {{"mean_abs_ms", nullptr}, {"within_50ms", nullptr}};
  doc["worst_passages"] = json::array();
  doc["limbs"] = json::array();
  const Feedback f = parse_feedback(doc.dump());
  EXPECT_TRUE(f.beats.empty());
  EXPECT_FALSE(f.before.mean_abs_ms.has_value());
}

TEST(Feedback, ReportsTheLineOfInvalidJson) {
  try {
    parse_feedback("{\n  \"schema\": \"dancepro.feedback\",\n  \"version\": 1,,\n}", "F.json");
    FAIL() << "invalid JSON was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "F.json");
    EXPECT_EQ(e.line(), 3);
    EXPECT_STREQ(e.what(), "F.json:3: not valid JSON");
  }
}

TEST(Feedback, NamesAFileItCannotOpen) {
  EXPECT_THROW(read_feedback("/nonexistent/F.json"), Error);
}

// A change to the example file, and what the error must say.
struct BadFeedback {
  std::string name;
  std::function<void(json&)> change;
  std::string message;
};

class FeedbackRejects : public ::testing::TestWithParam<BadFeedback> {};

TEST_P(FeedbackRejects, TheBrokenFileWithAMessageThatSaysWhere) {
  json doc = example_json();
  GetParam().change(doc);
  try {
    parse_feedback(doc.dump(), "F.json");
    FAIL() << "accepted: " << doc.dump().substr(0, 200);
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "F.json");
    EXPECT_EQ(e.message(), GetParam().message);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Feedback, FeedbackRejects,
    ::testing::Values(
        BadFeedback{"WrongSchema", [](json& d) { d["schema"] = "dancepro.eval"; },
                    "schema: \"dancepro.eval\" is not \"dancepro.feedback\""},
        BadFeedback{"FutureVersion", [](json& d) { d["version"] = 2; }, "version: 2 is not supported (expected 1)"},
        BadFeedback{"NotAnObject", [](json& d) { d = json::array(); }, "feedback: expected an object, got a list"},
        BadFeedback{"MissingKey", [](json& d) { d.erase("limbs"); }, "feedback: missing key 'limbs'"},
        BadFeedback{"UnknownKey", [](json& d) { d["beats"][2]["offset"] = 1; }, "beats[2]: unknown key 'offset'"},
        BadFeedback{"ZeroFps", [](json& d) { d["fps"] = 0; }, "fps: must be > 0"},
        BadFeedback{"TextOffset", [](json& d) { d["beats"][4]["offset_ms_after"] = "late"; },
                    "beats[4].offset_ms_after: expected a number or null, got a string"},
        BadFeedback{"NegativeTime", [](json& d) { d["beats"][0]["time_s"] = -0.5; }, "beats[0].time_s: -0.5 is below 0"},
        BadFeedback{"BeatsOutOfOrder", [](json& d) { d["beats"][5]["time_s"] = 0.1; },
                    "beats[5].time_s: beats must come in time order"},
        BadFeedback{"ShareAboveOne", [](json& d) { d["summary"]["after"]["within_50ms"] = 95; },
                    "summary.after.within_50ms: a share must lie in [0, 1]"},
        BadFeedback{"NegativeMean", [](json& d) { d["summary"]["before"]["mean_abs_ms"] = -1; },
                    "summary.before.mean_abs_ms: -1 is below 0"},
        BadFeedback{"PassageEndsBeforeItStarts", [](json& d) { d["worst_passages"][1]["end_s"] = 1.0; },
                    "worst_passages[1]: end_s comes before start_s"},
        BadFeedback{"UnknownLimb", [](json& d) { d["limbs"][1]["limb"] = "tail"; },
                    "limbs[1].limb: 'tail' is not one of left_arm, right_arm, left_leg, right_leg, spine_head"},
        BadFeedback{"LimbTwice", [](json& d) { d["limbs"][3]["limb"] = "left_arm"; }, "limbs[3].limb: 'left_arm' comes twice"},
        BadFeedback{"ZeroRatio", [](json& d) { d["limbs"][0]["intervals"][7]["ratio"] = 0; },
                    "limbs[0].intervals[7].ratio: 0 must be > 0"},
        BadFeedback{"EmptyLabel", [](json& d) { d["limbs"][2]["label"] = ""; },
                    "limbs[2].label: must not be empty"},
        BadFeedback{"BeatsNotAList", [](json& d) { d["beats"] = json::object(); }, "beats: expected a list, got an object"}),
    [](const ::testing::TestParamInfo<BadFeedback>& param) { return param.param.name; });

}  // namespace
}  // namespace dancepro::view

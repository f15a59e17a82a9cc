// The feedback picture, read back: what it drew, how many, and where the numbers say.
#include "dancepro/pipeline/feedback_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <regex>

#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"

namespace dancepro::pipeline {
namespace {

// The elements of an SVG whose tag is `tag` and whose class attribute is `cls`, each as its
// attributes.
std::vector<std::map<std::string, std::string>> svg_marks(const std::string& svg, const std::string& tag, const std::string& cls) {
  std::vector<std::map<std::string, std::string>> out;
  const std::regex element("<" + tag + " ([^>]*)/?>");
  const std::regex attribute("([a-z0-9-]+)=\"([^\"]*)\"");
  for (auto e = std::sregex_iterator(svg.begin(), svg.end(), element); e != std::sregex_iterator(); ++e) {
    const std::string body = (*e)[1];
    std::map<std::string, std::string> attributes;
    for (auto a = std::sregex_iterator(body.begin(), body.end(), attribute); a != std::sregex_iterator(); ++a)
      attributes[(*a)[1]] = (*a)[2];
    if (attributes["class"] == cls) out.push_back(attributes);
  }
  return out;
}

double attribute_of(const std::map<std::string, std::string>& attributes, const std::string& name) {
  return std::stod(attributes.at(name));
}

// Beats every half second with offsets that grow, some missing; one passage; two limbs.
DanceFeedback drawn_feedback() {
  DanceFeedback f;
  f.duration_s = 5;
  for (int k = 0; k < 9; ++k) {
    FeedbackBeat b;
    b.frame = 30 * (k + 1);
    b.time_s = b.frame / 60.0;
    b.before_ms = 20.0 * k - 60;  // −60 … +100
    if (k % 3 != 2) b.after_ms = -5.0 * k;
    f.beats.push_back(b);
  }
  f.worst_passages = {{7, 2, 4.0, 4.5, 110}};
  LimbAmplitude arm{0, 1.25, {}};
  const std::optional<double> ratios[] = {1.25, 0.8, std::nullopt, 2, 4, 1, 0.5, 1.1};
  for (int k = 0; k < 8; ++k) arm.intervals.push_back({30 * (k + 1), 30 * (k + 2), 1, 1, ratios[k]});
  LimbAmplitude leg{3, std::nullopt, {{30, 270, 0, 0, std::nullopt}}};
  f.limbs = {arm, leg};
  return f;
}

TEST(FeedbackPlot, DrawsALinePerBeatAndADotPerOffsetWhereTheNumbersSay) {
  const DanceFeedback f = drawn_feedback();
  const std::string svg = feedback_svg(f);
  const FeedbackPlotLayout layout = feedback_plot_layout(f);
  EXPECT_EQ(layout.seconds, 5);
  EXPECT_EQ(layout.range_ms, 100);
  const auto beats = svg_marks(svg, "line", "beat");
  const auto before = svg_marks(svg, "circle", "before");
  const auto after = svg_marks(svg, "circle", "after");
  ASSERT_EQ(beats.size(), 9u);
  ASSERT_EQ(before.size(), 9u);
  ASSERT_EQ(after.size(), 6u);  // three beats have no "after"
  // Coordinates are printed to 0.01 px.
  for (std::size_t k = 0; k < 9; ++k) {
    EXPECT_NEAR(attribute_of(beats[k], "x1"), layout.x_of(f.beats[k].time_s), 0.005);
    EXPECT_NEAR(attribute_of(before[k], "cx"), layout.x_of(f.beats[k].time_s), 0.005);
    EXPECT_NEAR(attribute_of(before[k], "cy"), layout.y_of(*f.beats[k].before_ms), 0.005);
    // Later beats are later (right) and, here, later offsets are more late (up).
    if (k > 0) {
      EXPECT_GT(attribute_of(before[k], "cx"), attribute_of(before[k - 1], "cx"));
      EXPECT_LT(attribute_of(before[k], "cy"), attribute_of(before[k - 1], "cy"));
    }
  }
  // On time is the middle of the panel; +100 ms its top, where the range ends.
  EXPECT_NEAR(attribute_of(before[3], "cy"), FeedbackPlotLayout::kTimingTop + FeedbackPlotLayout::kTimingHeight / 2, 0.005);
  EXPECT_NEAR(attribute_of(before[8], "cy"), FeedbackPlotLayout::kTimingTop, 0.005);
  EXPECT_NEAR(attribute_of(after[0], "cy"), layout.y_of(0), 0.005);
  // The ±50 ms band.
  const auto band = svg_marks(svg, "rect", "tolerance");
  ASSERT_EQ(band.size(), 1u);
  EXPECT_NEAR(attribute_of(band[0], "y"), layout.y_of(50), 0.005);
  EXPECT_NEAR(attribute_of(band[0], "y") + attribute_of(band[0], "height"), layout.y_of(-50), 0.01);
}

TEST(FeedbackPlot, ShadesTheWorstPassagesOverTheirTimes) {
  const DanceFeedback f = drawn_feedback();
  const FeedbackPlotLayout layout = feedback_plot_layout(f);
  const auto passages = svg_marks(feedback_svg(f), "rect", "passage");
  ASSERT_EQ(passages.size(), 1u);
  EXPECT_NEAR(attribute_of(passages[0], "x"), layout.x_of(4.0), 0.005);
  EXPECT_NEAR(attribute_of(passages[0], "x") + attribute_of(passages[0], "width"), layout.x_of(4.5), 0.01);
}

TEST(FeedbackPlot, DrawsAnAmplitudeBarPerIntervalUpWhenLargerDownWhenSmaller) {
  const DanceFeedback f = drawn_feedback();
  const FeedbackPlotLayout layout = feedback_plot_layout(f);
  const std::string svg = feedback_svg(f);
  const auto more = svg_marks(svg, "rect", "amplitude more");
  const auto less = svg_marks(svg, "rect", "amplitude less");
  // Ratios 1.25, 2, 4, 1, 1.1 up (1 as a bar of no height); 0.8, 0.5 down; none for the missing one.
  ASSERT_EQ(more.size(), 5u);
  ASSERT_EQ(less.size(), 2u);
  const double middle = layout.row_middle(0);
  const double full = FeedbackPlotLayout::kBarMaxHeight;
  const auto top = [](const auto& bar) { return attribute_of(bar, "y"); };
  const auto bottom = [](const auto& bar) { return attribute_of(bar, "y") + attribute_of(bar, "height"); };
  for (const auto& bar : more) {
    EXPECT_EQ(bar.at("data-limb"), "left_arm");
    EXPECT_NEAR(bottom(bar), middle, 0.01);
  }
  for (const auto& bar : less) EXPECT_NEAR(top(bar), middle, 0.005);
  // Log scale: ×1.25 and ×0.8 the same height; ×2 and ×4 (clamped) fill half the row.
  EXPECT_NEAR(attribute_of(more[0], "height"), std::log2(1.25) * full, 0.005);
  EXPECT_NEAR(attribute_of(less[0], "height"), attribute_of(more[0], "height"), 0.01);
  EXPECT_NEAR(attribute_of(more[1], "height"), full, 0.005);
  EXPECT_NEAR(attribute_of(more[2], "height"), full, 0.005);
  EXPECT_EQ(attribute_of(more[3], "height"), 0);
  // Each bar spans its interval.
  EXPECT_NEAR(attribute_of(more[0], "x"), layout.x_of(0.5), 0.005);
  EXPECT_NEAR(attribute_of(less[0], "x"), layout.x_of(1.0), 0.005);
  // The leg held still: its row, no bar.
  EXPECT_EQ(svg_marks(svg, "text", "limb").size(), 2u);
  EXPECT_NE(svg.find(">still</text>"), std::string::npos);
  EXPECT_NE(svg.find("\u00d71.25 (+25%)"), std::string::npos);
}

TEST(FeedbackPlot, TheRangeGrowsToHoldEveryOffset) {
  DanceFeedback f = drawn_feedback();
  f.beats[4].after_ms = -230;
  const FeedbackPlotLayout layout = feedback_plot_layout(f);
  EXPECT_EQ(layout.range_ms, 250);
  const auto after = svg_marks(feedback_svg(f), "circle", "after");
  double lowest = 0;
  for (const auto& dot : after) lowest = std::max(lowest, attribute_of(dot, "cy"));
  EXPECT_NEAR(lowest, layout.y_of(-230), 0.005);
  EXPECT_LT(lowest, FeedbackPlotLayout::kTimingTop + FeedbackPlotLayout::kTimingHeight);
}

TEST(FeedbackPlot, TheSameFeedbackGivesTheSameBytes) {
  EXPECT_EQ(feedback_svg(drawn_feedback()), feedback_svg(drawn_feedback()));
}

TEST(FeedbackPlot, IsAnSvgFile) {
  const auto dir = test::output_dir("feedback_plot");
  write_feedback_plot(dir / "f.svg", drawn_feedback());
  EXPECT_TRUE(std::filesystem::exists(dir / "f.svg"));
  EXPECT_THROW(write_feedback_plot(dir / "f.png", drawn_feedback()), Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "f.png"));
}

}  // namespace
}  // namespace dancepro::pipeline

#include "dancepro/pipeline/feedback_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dancepro/io/atomic_file.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/pipeline/affinity_plot.hpp"

namespace dancepro::pipeline {
namespace {

using Layout = FeedbackPlotLayout;

constexpr const char* kBeforeColour = "rgb(230,120,30)";
constexpr const char* kAfterColour = "rgb(40,90,200)";
constexpr const char* kMoreColour = "rgb(60,160,80)";
constexpr const char* kLessColour = "rgb(140,80,180)";
constexpr int kBeatsPerBar = 4;

// Coordinates with two decimals: enough for a screen, the same bytes on every machine.
std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  return std::string(text) == "-0.00" ? "0.00" : text;
}

std::string format(const char* pattern, auto... values) {
  char text[256];
  std::snprintf(text, sizeof text, pattern, values...);
  return text;
}

// A tick every 1, 2, 5, 10, … seconds, at most about ten.
double time_tick(double seconds) {
  for (const double step : {1.0, 2.0, 5.0, 10.0, 20.0, 30.0, 60.0, 120.0, 300.0})
    if (seconds / step <= 10) return step;
  return 600;
}

// Offsets ticks every 50, 100, 250 or 500 ms, at most four a side.
double offset_tick(double range_ms) {
  for (const double step : {50.0, 100.0, 250.0, 500.0})
    if (range_ms / step <= 4) return step;
  return std::ceil(range_ms / 4 / 500) * 500;
}

std::string summary_text(const char* name, const TimingSummary& s) {
  if (s.beats == 0) return std::string(name) + ": no beat measured";
  return format("%s: %.0f ms off on average, %.0f%% of beats within \u00b150 ms", name, s.mean_abs_ms, 100 * s.within_50ms);
}

std::string ratio_text(const std::optional<double>& ratio) {
  if (!ratio) return "still";
  return format("\u00d7%.2f (%+.0f%%)", *ratio, 100 * (*ratio - 1));
}

void line(std::string& svg, const char* cls, double x1, double y1, double x2, double y2, const char* style) {
  svg += "<line class=\"" + std::string(cls) + "\" x1=\"" + number(x1) + "\" y1=\"" + number(y1) + "\" x2=\"" + number(x2) +
         "\" y2=\"" + number(y2) + "\" " + style + "/>\n";
}

void rect(std::string& svg, const std::string& cls, double x, double y, double w, double h, const std::string& style,
          const std::string& extra = "") {
  svg += "<rect class=\"" + cls + "\" x=\"" + number(x) + "\" y=\"" + number(y) + "\" width=\"" + number(w) +
         "\" height=\"" + number(h) + "\" " + style + extra + "/>\n";
}

void text(std::string& svg, const char* cls, double x, double y, const char* anchor, const std::string& content,
          const char* style = "") {
  svg += "<text class=\"" + std::string(cls) + "\" x=\"" + number(x) + "\" y=\"" + number(y) + "\" text-anchor=\"" +
         anchor + "\"" + style + ">" + content + "</text>\n";
}

void timing_panel(std::string& svg, const DanceFeedback& f, const Layout& at) {
  const double top = Layout::kTimingTop, bottom = top + Layout::kTimingHeight;
  rect(svg, "panel", Layout::kLeft, top, Layout::kRight - Layout::kLeft, Layout::kTimingHeight,
       "fill=\"none\" stroke=\"rgb(180,180,180)\"");
  rect(svg, "tolerance", Layout::kLeft, at.y_of(kToleranceMs), Layout::kRight - Layout::kLeft,
       at.y_of(-kToleranceMs) - at.y_of(kToleranceMs), "fill=\"rgb(225,242,225)\"");
  for (std::size_t k = 0; k < f.worst_passages.size(); ++k) {
    const Passage& p = f.worst_passages[k];
    const double x = at.x_of(p.start_s), w = std::max(2.0, at.x_of(p.end_s) - x);
    rect(svg, "passage", x, top, w, Layout::kTimingHeight, "fill=\"rgb(230,60,60)\" fill-opacity=\"0.15\"");
    text(svg, "passage-label", x + w / 2, top + 14, "middle", std::to_string(k + 1), " fill=\"rgb(200,40,40)\"");
  }
  for (std::size_t i = 0; i < f.beats.size(); ++i) {
    const double x = at.x_of(f.beats[i].time_s);
    line(svg, "beat", x, top, x, bottom, "stroke=\"rgb(215,215,215)\" stroke-width=\"1\"");
  }
  // Bar numbers: at most about 32 labels, every 1, 2, 4, … bars.
  const std::size_t bars = (f.beats.size() + kBeatsPerBar - 1) / kBeatsPerBar;
  std::size_t every = 1;
  while (bars / every > 32) every *= 2;
  for (std::size_t bar = 0; bar < bars; bar += every)
    text(svg, "bar", at.x_of(f.beats[bar * kBeatsPerBar].time_s), top - 4, "start", std::to_string(bar + 1),
         " font-size=\"9\" fill=\"rgb(120,120,120)\"");
  line(svg, "zero", Layout::kLeft, at.y_of(0), Layout::kRight, at.y_of(0), "stroke=\"rgb(120,120,120)\"");
  const double tick = offset_tick(at.range_ms);
  for (double ms = -at.range_ms; ms <= at.range_ms + 1e-9; ms += tick)
    text(svg, "offset-tick", Layout::kLeft - 6, at.y_of(ms) + 4, "end", format("%+.0f", ms));
  text(svg, "axis", 22, top + Layout::kTimingHeight / 2, "middle", "ms: + late, \u2212 early",
       (" transform=\"rotate(-90 22 " + number(top + Layout::kTimingHeight / 2) + ")\"").c_str());
  const auto dots = [&](const char* cls, const char* colour, std::optional<double> FeedbackBeat::*column) {
    for (const FeedbackBeat& b : f.beats)
      if (const std::optional<double>& ms = b.*column)
        svg += "<circle class=\"" + std::string(cls) + "\" cx=\"" + number(at.x_of(b.time_s)) + "\" cy=\"" +
               number(at.y_of(*ms)) + "\" r=\"3\" fill=\"" + colour + "\"/>\n";
  };
  dots("before", kBeforeColour, &FeedbackBeat::before_ms);
  dots("after", kAfterColour, &FeedbackBeat::after_ms);
}

void amplitude_panel(std::string& svg, const DanceFeedback& f, const Layout& at) {
  for (const LimbAmplitude& limb : f.limbs) {
    const FeedbackLimb& about = kFeedbackLimbs[static_cast<std::size_t>(limb.limb)];
    const double middle = at.row_middle(limb.limb);
    text(svg, "limb", Layout::kLeft - 8, middle + 4, "end", std::string(about.label));
    line(svg, "baseline", Layout::kLeft, middle, Layout::kRight, middle, "stroke=\"rgb(160,160,160)\"");
    for (const AmplitudeInterval& interval : limb.intervals) {
      if (!interval.ratio) continue;
      const double x = at.x_of(interval.first / f.fps);
      const double w = std::max(1.0, at.x_of(interval.end / f.fps) - x - 1);
      const double h = at.bar_height(*interval.ratio);
      const bool more = h >= 0;
      rect(svg, more ? "amplitude more" : "amplitude less", x, more ? middle - h : middle, w, std::abs(h),
           std::string("fill=\"") + (more ? kMoreColour : kLessColour) + "\"",
           " data-limb=\"" + std::string(about.key) + "\"");
    }
    text(svg, "limb-ratio", Layout::kRight + 8, middle + 4, "start", ratio_text(limb.ratio));
  }
}

void time_axis(std::string& svg, const Layout& at) {
  const double y = Layout::kAmplitudeTop + 5 * Layout::kRowHeight + 18;
  const double step = time_tick(at.seconds);
  for (double t = 0; t <= at.seconds + 1e-9; t += step) text(svg, "time-tick", at.x_of(t), y, "middle", format("%g", t));
  text(svg, "axis", (Layout::kLeft + Layout::kRight) / 2, y + 18, "middle", "song time (s)");
}

}  // namespace

double FeedbackPlotLayout::bar_height(double ratio) const {
  return std::clamp(std::log2(ratio), -1.0, 1.0) * kBarMaxHeight;
}

FeedbackPlotLayout feedback_plot_layout(const DanceFeedback& feedback) {
  FeedbackPlotLayout layout;
  layout.seconds = feedback.duration_s;
  double largest = 0;
  for (const FeedbackBeat& b : feedback.beats) {
    layout.seconds = std::max(layout.seconds, b.time_s);
    for (const auto& ms : {b.before_ms, b.after_ms})
      if (ms) largest = std::max(largest, std::abs(*ms));
  }
  for (const LimbAmplitude& limb : feedback.limbs)
    for (const AmplitudeInterval& i : limb.intervals) layout.seconds = std::max(layout.seconds, i.end / feedback.fps);
  if (!(layout.seconds > 0)) layout.seconds = 1;
  layout.range_ms = std::max(100.0, std::ceil(largest / 50) * 50);
  return layout;
}

std::string feedback_svg(const DanceFeedback& feedback) {
  const Layout at = feedback_plot_layout(feedback);
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + number(Layout::kWidth) + "\" height=\"" +
                    number(Layout::kHeight) + "\" viewBox=\"0 0 " + number(Layout::kWidth) + " " +
                    number(Layout::kHeight) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<title>dancepro: feedback for the dancer</title>\n";
  rect(svg, "background", 0, 0, Layout::kWidth, Layout::kHeight, "fill=\"white\"");
  text(svg, "summary", Layout::kLeft, 20, "start",
       summary_text("Before (the dancer, from the alignment)", feedback.before), " fill=\"rgb(200,100,20)\"");
  text(svg, "summary", Layout::kLeft, 38, "start", summary_text("After (the enhanced dance)", feedback.after),
       " fill=\"rgb(40,90,200)\"");
  timing_panel(svg, feedback, at);
  text(svg, "axis", Layout::kLeft, Layout::kAmplitudeTop - 10, "start",
       "movement per beat, enhanced \u00f7 dancer's: up = move more, down = move less (log scale, \u00d72 fills half a row)");
  amplitude_panel(svg, feedback, at);
  time_axis(svg, at);
  svg += "</svg>\n";
  return svg;
}

void write_feedback_plot(const std::filesystem::path& file, const DanceFeedback& feedback) {
  if (plot_format_of(file) != "svg") throw Error(file.string(), "a feedback plot is .svg");
  io::write_file_atomically(file, feedback_svg(feedback));
}

}  // namespace dancepro::pipeline

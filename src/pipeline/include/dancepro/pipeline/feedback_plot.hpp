// The picture of a dance's feedback (`enhance --feedback-plot F.svg`; docs/feedback.md §The
// picture): one timeline of the song, left to right, with
//  * the timing panel: a grey line per music beat, bar numbers (4 beats a bar, counted from the
//    first beat) along its top, the ±50 ms band, and per beat the dancer's offset before
//    enhancement (orange dots, from the path) and the enhanced dance's after it (blue dots, its
//    kinematic beats); up is late, down is early; the worst passages shaded red and numbered;
//  * the amplitude panel: one row per limb, a bar per beat interval, up (green) where the enhanced
//    movement is larger than the dancer's, down (purple) where it is smaller, on a log scale that
//    fills half the row at ×2 or ×½ (so that ×1.25 and ×0.8 are the same height), and the limb's
//    overall ratio at the row's end.
// The SVG is a plain function of the numbers: the same feedback gives the same bytes. Every mark
// carries a class (beat, before, after, passage, amplitude more|less, …) and its position follows
// FeedbackPlotLayout, so that a test can read back what was drawn.
#pragma once

#include <filesystem>
#include <string>

#include "dancepro/pipeline/feedback.hpp"

namespace dancepro::pipeline {

struct FeedbackPlotLayout {
  static constexpr double kWidth = 960, kLeft = 120, kRight = 860;  // the plot spans [kLeft, kRight]
  static constexpr double kTimingTop = 70, kTimingHeight = 240;
  static constexpr double kAmplitudeTop = 360, kRowHeight = 48;
  static constexpr double kHeight = kAmplitudeTop + 5 * kRowHeight + 50;
  static constexpr double kBarMaxHeight = kRowHeight / 2 - 4;  // at ×2 or ×½

  double seconds = 1;      // the timeline's length: the dance, or its last beat or interval if later
  double range_ms = 100;   // the timing panel spans ±range_ms: ≥ 100, a multiple of 50 that holds every offset

  double x_of(double time_s) const { return kLeft + (kRight - kLeft) * time_s / seconds; }
  double y_of(double offset_ms) const {
    return kTimingTop + kTimingHeight / 2 - offset_ms / range_ms * (kTimingHeight / 2);
  }
  double row_middle(int limb) const { return kAmplitudeTop + (limb + 0.5) * kRowHeight; }
  // Signed bar height for a ratio: + up (larger), − down (smaller).
  double bar_height(double ratio) const;
};

FeedbackPlotLayout feedback_plot_layout(const DanceFeedback& feedback);

// The SVG document.
std::string feedback_svg(const DanceFeedback& feedback);

// Writes the SVG atomically. Throws dancepro::Error for a file that is not .svg.
void write_feedback_plot(const std::filesystem::path& file, const DanceFeedback& feedback);

}  // namespace dancepro::pipeline

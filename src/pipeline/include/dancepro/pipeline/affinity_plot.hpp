// The picture of an alignment (`enhance --plot`, the paper's Fig. 10): the normalised affinity of
// the dance's frames (down) against the music's frames (across), dark where they match, with the
// DTW path drawn over it and the music beats marked along the top.
//
// The affinity is averaged into blocks of ⌈L / 720⌉ frames, so the image is at most 720 pixels a
// side. A PNG has the path drawn into the pixels; an SVG embeds that image without it (as a PNG)
// and draws the path, the beats and the time axes as vectors.
#pragma once

#include <filesystem>
#include <span>
#include <string>

#include "dancepro/align/path.hpp"
#include "dancepro/io/png.hpp"
#include "dancepro/pipeline/enhance.hpp"

namespace dancepro::pipeline {

inline constexpr int kPlotMaxSide = 720;

// "svg" or "png" from the file's extension (any case), else "".
std::string plot_format_of(const std::filesystem::path& file);

// The image of an L × L affinity (row-major, rows = dance frames), with `path` drawn in red when
// `draw_path`. Throws dancepro::Error for sizes that do not match.
io::RgbImage affinity_image(std::span<const float> affinity, int frames, const align::Path& path, bool draw_path,
                            int max_side = kPlotMaxSide);

// The SVG document of a result's alignment (`fps`: the frames' rate, for the axes in seconds).
std::string affinity_svg(std::span<const float> affinity, int frames, const align::Path& path,
                         std::span<const int> beats, double fps);

// Writes the result's plot, as the file's extension says. Throws dancepro::Error when the result
// has no affinity (Spatial mode, or keep_affinity was off).
void write_affinity_plot(const std::filesystem::path& file, const EnhanceResult& result);

}  // namespace dancepro::pipeline

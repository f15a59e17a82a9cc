#include "dancepro/pipeline/affinity_plot.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "dancepro/io/atomic_file.hpp"
#include "dancepro/io/base64.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::pipeline {
namespace {

constexpr std::uint8_t kPathRgb[3] = {220, 30, 30};

int block_of(int frames, int max_side) { return std::max(1, (frames + max_side - 1) / max_side); }

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

// A tick every 1, 2, 5, 10, … seconds, so that there are at most about eight.
double tick_spacing(double seconds) {
  for (const double step : {1.0, 2.0, 5.0, 10.0, 20.0, 30.0, 60.0, 120.0, 300.0})
    if (seconds / step <= 8) return step;
  return 600;
}

}  // namespace

std::string plot_format_of(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  if (extension == ".svg") return "svg";
  if (extension == ".png") return "png";
  return "";
}

io::RgbImage affinity_image(std::span<const float> affinity, int frames, const align::Path& path, bool draw_path,
                            int max_side) {
  if (frames < 1 || affinity.size() != static_cast<std::size_t>(frames) * frames)
    throw Error("plot: " + std::to_string(affinity.size()) + " affinity values are not " + std::to_string(frames) + "²");
  const int block = block_of(frames, max_side);
  const int side = (frames + block - 1) / block;
  io::RgbImage image{side, side, std::vector<std::uint8_t>(static_cast<std::size_t>(side) * side * 3)};
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      double sum = 0;
      int count = 0;
      for (int i = y * block; i < std::min(frames, (y + 1) * block); ++i)
        for (int j = x * block; j < std::min(frames, (x + 1) * block); ++j, ++count)
          sum += affinity[static_cast<std::size_t>(i) * frames + j];
      // Normalised distance 0 (a match) is dark; a gamma spreads the low distances, where the path runs.
      const double d = std::clamp(sum / count, 0.0, 1.0);
      const auto v = static_cast<std::uint8_t>(std::lround(255 * std::pow(d, 0.6)));
      std::uint8_t* p = &image.pixels[(static_cast<std::size_t>(y) * side + x) * 3];
      p[0] = v;
      p[1] = v;
      p[2] = static_cast<std::uint8_t>(std::min(255, v + 20));
    }
  }
  if (draw_path) {
    for (const align::PathStep& step : path) {
      std::uint8_t* p = &image.pixels[(static_cast<std::size_t>(step.row / block) * side + step.col / block) * 3];
      std::copy(std::begin(kPathRgb), std::end(kPathRgb), p);
    }
  }
  return image;
}

std::string affinity_svg(std::span<const float> affinity, int frames, const align::Path& path,
                         std::span<const int> beats, double fps) {
  const io::RgbImage image = affinity_image(affinity, frames, path, false);
  const std::vector<std::uint8_t> png = io::encode_png(image);
  // The plot area is 600 × 600 whatever the image's size; frames map onto it linearly.
  constexpr double left = 70, top = 30, size = 600;
  const double scale = size / frames;
  std::string svg;
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"700\" height=\"700\" viewBox=\"0 0 700 700\" "
         "font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<title>dancepro: affinity and DTW path</title>\n<rect width=\"700\" height=\"700\" fill=\"white\"/>\n";
  svg += "<image x=\"" + number(left) + "\" y=\"" + number(top) + "\" width=\"" + number(size) + "\" height=\"" +
         number(size) + "\" preserveAspectRatio=\"none\" style=\"image-rendering:pixelated\" href=\"data:image/png;base64," +
         io::base64_encode(png) + "\"/>\n";
  // The path: one vertex per change of direction is enough, but every cell keeps it exact.
  svg += "<polyline class=\"path\" fill=\"none\" stroke=\"rgb(220,30,30)\" stroke-width=\"1.5\" points=\"";
  for (const align::PathStep& step : path)
    svg += number(left + (static_cast<double>(step.col) + 0.5) * scale) + "," +
           number(top + (static_cast<double>(step.row) + 0.5) * scale) + " ";
  svg += "\"/>\n";
  for (const int beat : beats)
    svg += "<line class=\"beat\" x1=\"" + number(left + (beat + 0.5) * scale) + "\" y1=\"" + number(top - 8) +
           "\" x2=\"" + number(left + (beat + 0.5) * scale) + "\" y2=\"" + number(top) +
           "\" stroke=\"rgb(30,90,200)\" stroke-width=\"1\"/>\n";
  const double seconds = frames / fps;
  const double spacing = tick_spacing(seconds);
  for (double t = 0; t <= seconds + 1e-9; t += spacing) {
    const double at = t * fps * scale;
    svg += "<text x=\"" + number(left + at) + "\" y=\"" + number(top + size + 16) + "\" text-anchor=\"middle\">" +
           number(t) + "</text>\n";
    svg += "<text x=\"" + number(left - 6) + "\" y=\"" + number(top + at + 4) + "\" text-anchor=\"end\">" + number(t) +
           "</text>\n";
  }
  svg += "<text x=\"" + number(left + size / 2) + "\" y=\"" + number(top + size + 34) +
         "\" text-anchor=\"middle\">music (s); blue ticks: beats</text>\n";
  svg += "<text x=\"18\" y=\"" + number(top + size / 2) + "\" text-anchor=\"middle\" transform=\"rotate(-90 18 " +
         number(top + size / 2) + ")\">dance (s)</text>\n";
  svg += "</svg>\n";
  return svg;
}

void write_affinity_plot(const std::filesystem::path& file, const EnhanceResult& result) {
  if (!result.affinity.defined())
    throw Error(file.string(), "a plot needs the alignment network's affinity (not --mode spatial)");
  const torch::Tensor affinity = result.affinity.to(torch::kFloat32).contiguous();
  const std::span<const float> values(affinity.data_ptr<float>(), static_cast<std::size_t>(affinity.numel()));
  const int frames = result.network_frames;
  const std::string format = plot_format_of(file);
  if (format == "png") {
    io::write_png(file, affinity_image(values, frames, result.path, true));
  } else if (format == "svg") {
    io::write_file_atomically(file, affinity_svg(values, frames, result.path, result.music_beats, kNetworkFps));
  } else {
    throw Error(file.string(), "a plot is .svg or .png");
  }
}

}  // namespace dancepro::pipeline

// The alignment plot, read back: what it drew where.
#include "dancepro/pipeline/affinity_plot.hpp"

#include <gtest/gtest.h>

#include <regex>

#include "dancepro/io/base64.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::pipeline {
namespace {

// A synthetic affinity: distance |i − j| / L (a match on the diagonal) and the diagonal path.
struct Diagonal {
  int frames;
  std::vector<float> affinity;
  align::Path path;
  explicit Diagonal(int n) : frames(n) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) affinity.push_back(static_cast<float>(std::abs(i - j)) / static_cast<float>(n));
    for (int i = 0; i < n; ++i) path.push_back({i, i});
  }
};

TEST(AffinityPlot, SmallAffinitiesArePixelForPixelWithThePathInRed) {
  const Diagonal d(50);
  const io::RgbImage image = affinity_image(d.affinity, d.frames, d.path, true);
  ASSERT_EQ(image.width, 50);
  ASSERT_EQ(image.height, 50);
  const auto pixel = [&](int x, int y) { return &image.pixels[(static_cast<std::size_t>(y) * 50 + x) * 3]; };
  EXPECT_EQ(pixel(10, 10)[0], 220);  // on the path
  EXPECT_EQ(pixel(10, 10)[1], 30);
  EXPECT_EQ(pixel(40, 10)[0], pixel(40, 10)[1]);  // off it: grey, brighter the farther from a match
  EXPECT_GT(pixel(49, 0)[0], pixel(20, 10)[0]);
}

TEST(AffinityPlot, LargeAffinitiesAreAveragedIntoBlocks) {
  const Diagonal d(1500);
  const io::RgbImage image = affinity_image(d.affinity, d.frames, d.path, false);
  EXPECT_EQ(image.width, 500);  // blocks of ⌈1500 / 720⌉ = 3 frames
  EXPECT_EQ(image.height, 500);
}

TEST(AffinityPlot, TheSvgDrawsEveryPathCellAndEveryBeatOverTheImage) {
  const Diagonal d(120);
  const std::vector<int> beats = {30, 60, 90};
  const std::string svg = affinity_svg(d.affinity, d.frames, d.path, beats, 60);
  const std::smatch points = [&] {
    std::smatch m;
    EXPECT_TRUE(std::regex_search(svg, m, std::regex("<polyline class=\"path\"[^>]* points=\"([^\"]*)\"")));
    return m;
  }();
  std::size_t vertices = 0;
  for (const char c : points[1].str()) vertices += c == ',';
  EXPECT_EQ(vertices, d.path.size());
  std::size_t lines = 0;
  for (std::size_t at = 0; (at = svg.find("class=\"beat\"", at)) != std::string::npos; ++at) ++lines;
  EXPECT_EQ(lines, beats.size());
  // The embedded image is a PNG of the affinity.
  std::smatch image;
  ASSERT_TRUE(std::regex_search(svg, image, std::regex("data:image/png;base64,([A-Za-z0-9+/=]+)")));
  const std::vector<std::uint8_t> png = io::base64_decode(image[1].str());
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png[1], 'P');
  EXPECT_EQ(png[2], 'N');
  EXPECT_EQ(png[3], 'G');
}

TEST(AffinityPlot, FormatsComeFromTheExtension) {
  EXPECT_EQ(plot_format_of("a.SVG"), "svg");
  EXPECT_EQ(plot_format_of("a.png"), "png");
  EXPECT_EQ(plot_format_of("a.pdf"), "");
  EXPECT_THROW(affinity_image(std::vector<float>(3), 2, {}, false), Error);
}

}  // namespace
}  // namespace dancepro::pipeline

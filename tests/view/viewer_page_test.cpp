#include "dancepro/view/viewer_page.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "dancepro/view/viewer_assets.hpp"
#include "view_fixtures.hpp"

namespace dancepro::view {
namespace {

EncodedDance val_encoded(const std::string& name = "val.bvh") {
  return encode_dance(name, dance_points(motion::read_bvh(test::val_dance())), {});
}

PageContent showing(std::vector<EncodedDance> dances) {
  PageContent content;
  content.dances = std::move(dances);
  return content;
}

TEST(ViewerPage, EmbedsEveryFileOfTheViewer) {
  const std::string html = viewer_page(showing({val_encoded()}));
  for (const EmbeddedFile& file : viewer_assets()) {
    if (file.name == "viewer.html") continue;
    EXPECT_NE(html.find(file.content), std::string::npos) << file.name << " is not in the page";
  }
}

TEST(ViewerPage, NeedsNothingFromOutside) {
  const std::string html = viewer_page(showing({val_encoded()}));
  // Nothing that would make the browser fetch: no script or style by reference, no URL.
  for (const char* reference : {"<script src", "<link", "@import", "url(", "http://", "https://", "src=\"", "href=\""})
    EXPECT_EQ(html.find(reference), std::string::npos) << reference;
}

TEST(ViewerPage, TheDataBlockCarriesTheDanceWithinHalfAStep) {
  const DancePoints points = dance_points(motion::read_bvh(test::val_dance()));
  const nlohmann::json data =
      test::page_data(viewer_page(showing({encode_dance("val.bvh", points, {})})));
  EXPECT_EQ(data["schema"], "dancepro.view");
  ASSERT_EQ(data["dances"].size(), 1u);
  const nlohmann::json& dance = data["dances"][0];
  EXPECT_EQ(dance["frames"], 480);
  EXPECT_EQ(dance["frame_time"].get<double>(), points.frame_time);
  EXPECT_EQ(dance["points"].size(), 32u);
  EXPECT_EQ(dance["tips"][29], 1);
  EXPECT_TRUE(dance["limbs"].is_null());
  const std::vector<Eigen::Vector3d> back = test::decoded_positions(dance);
  ASSERT_EQ(back.size(), points.positions.size());
  const double bound = dance["scale"].get<double>() / 2 +
                       4 * std::numeric_limits<double>::epsilon() * test::largest_coordinate(points.positions);
  for (std::size_t i = 0; i < back.size(); ++i)
    ASSERT_LE((back[i] - points.positions[i]).cwiseAbs().maxCoeff(), bound) << i;
  // The first frame in plain numbers is the unpacked frame 0 itself (the same float64 formula).
  ASSERT_EQ(dance["first_frame"].size(), 32u * 3u);
  for (int p = 0; p < 32; ++p)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(dance["first_frame"][3 * p + c].get<double>(), back[p][c]);
}

TEST(ViewerPage, ANameCannotEndTheScriptElement) {
  const std::string html = viewer_page(showing({val_encoded("</script><script>alert(1)</script>.bvh")}));
  EXPECT_EQ(html.find("<script>alert(1)"), std::string::npos);
  EXPECT_EQ(test::page_data(html)["dances"][0]["name"], "</script><script>alert(1)</script>.bvh");
}

TEST(ViewerPage, RunsToTheLongestDanceAndCarriesBeatsAndFeedback) {
  EncodedDance shorter = val_encoded("a.bvh");
  EncodedDance longer = val_encoded("b.bvh");
  longer.frames = 600;  // only the length matters here
  PageContent content = showing({shorter, longer});
  content.beats_s = {0.5, 1.0};
  content.tempo_bpm = 120.0;
  content.feedback = read_feedback(test::example_feedback());
  EXPECT_EQ(page_duration(content), 600 * longer.frame_time);
  const nlohmann::json data = nlohmann::json::parse(page_data_json(content));
  EXPECT_EQ(data["duration_s"].get<double>(), 600 * longer.frame_time);
  EXPECT_EQ(data["beats"], nlohmann::json::array({0.5, 1.0}));
  EXPECT_EQ(data["feedback"]["limbs"][0]["ratio"], 1.21);
  EXPECT_TRUE(data["song"].is_null());
  EXPECT_EQ(data["limb_names"][4], "spine_head");
}

TEST(ViewerPage, AnAistppDanceTakesUnderOneByteACoordinate) {
  const EncodedDance dance = val_encoded();
  const std::size_t coordinates = 480u * 32u * 3u;
  // Under one byte per coordinate after gzip (quantised_positions.hpp), 4/3 of that in base64.
  EXPECT_LT(dance.positions_base64.size(), coordinates * 4 / 3);
  // The page's fixed part (scripts, style) is small beside a dance.
  const std::size_t page = viewer_page(showing({dance})).size();
  EXPECT_LT(page - dance.positions_base64.size(), 64'000u);
}

}  // namespace
}  // namespace dancepro::view

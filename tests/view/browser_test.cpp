// The page in a real browser: Debian's chromium, headless, opens a page the `view` tool wrote
// with its test hook (page.html#test=seek:…, web/viewer/test_hook.js), which seeks, draws and
// writes what it drew into the DOM; --dump-dom hands that back. Skipped where no chromium is
// installed (scripts/setup.sh installs it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>

#include "dancepro/audio/decode.hpp"
#include "dancepro/view/dance_points.hpp"
#include "support/test_paths.hpp"
#include "view_fixtures.hpp"

namespace dancepro::view {
namespace {

namespace fs = std::filesystem;

std::optional<std::string> chromium_binary() {
  for (const char* name : {"chromium", "chromium-browser"}) {
    std::string path;
    if (dancepro::test::run_command(std::string("command -v ") + name, &path) == 0 && !path.empty()) {
      path.erase(path.find_last_not_of(" \n") + 1);
      return path;
    }
  }
  return std::nullopt;
}

#define VIEW_REQUIRE_BROWSER()                                                                       \
  do {                                                                                               \
    if (!chromium_binary())                                                                          \
      GTEST_SKIP() << "no chromium on PATH: the page was not checked in a browser (scripts/setup.sh " \
                      "installs Debian's chromium)";                                                  \
    if (!audio::have_decoder()) GTEST_SKIP() << "this build has no audio decoder";                   \
  } while (0)

std::string unescape_html(std::string text) {
  for (const auto& [entity, character] : {std::pair{"&quot;", "\""}, {"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}}) {
    for (std::size_t at = text.find(entity); at != std::string::npos; at = text.find(entity, at + 1))
      text.replace(at, std::string(entity).size(), character);
  }
  return text;
}

// Opens `page` at #test=seek:<times> and returns what the test hook wrote.
nlohmann::json open_in_browser(const fs::path& page, const std::vector<double>& times) {
  std::string hash = "#test=seek:";
  for (std::size_t i = 0; i < times.size(); ++i) {
    char number[32];
    std::snprintf(number, sizeof number, "%.17g", times[i]);
    hash += (i ? "," : "") + std::string(number);
  }
  const fs::path profile = page.parent_path() / "profile";
  fs::create_directories(profile);
  // A fresh profile, nothing from the network; virtual time runs the page's timers (the audio's
  // metadata wait) without waiting for them in real time. stderr (the browser's own chatter)
  // is dropped inside the group, so that only the DOM comes back.
  const std::string command = "( timeout 120 " + *chromium_binary() +
                              " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                              " --disable-background-networking --disable-component-update --disable-sync"
                              " --user-data-dir=" + profile.string() +
                              " --virtual-time-budget=20000 --dump-dom 'file://" + fs::absolute(page).string() + hash +
                              "' 2>/dev/null )";
  std::string dom;
  const int code = dancepro::test::run_command(command, &dom);
  EXPECT_EQ(code, 0) << dom.substr(0, 2000);
  const std::string open = "<pre id=\"test-result\" hidden=\"\">";
  const std::size_t begin = dom.find(open);
  if (begin == std::string::npos) {
    ADD_FAILURE() << "the page wrote no test result:\n" << dom.substr(0, 2000);
    return nlohmann::json::object();
  }
  const std::size_t start = begin + open.size();
  return nlohmann::json::parse(unescape_html(dom.substr(start, dom.find("</pre>", start) - start)));
}

// A dance as the tool reads it, and how close the page's pose may come to its FK.
struct ExpectedDance {
  DancePoints points;
  double tolerance = 0;  // per coordinate, file units

  // The exact FK at page time t, interpolated as motion_data.js's frameAtTime and poseAt do:
  // the same float64 operations, so the same frames and weight.
  std::vector<double> pose(double t) const {
    const double s = std::min(std::max(t / points.frame_time, 0.0), points.frames - 1.0);
    const int i0 = static_cast<int>(std::floor(s));
    const int i1 = std::min(i0 + 1, points.frames - 1);
    const double w = i1 == i0 ? 0 : s - i0;
    std::vector<double> out;
    const auto n = static_cast<std::size_t>(points.point_count());
    for (std::size_t p = 0; p < n; ++p) {
      const Eigen::Vector3d& a = points.positions[static_cast<std::size_t>(i0) * n + p];
      const Eigen::Vector3d& b = points.positions[static_cast<std::size_t>(i1) * n + p];
      for (int c = 0; c < 3; ++c) out.push_back(a[c] + w * (b[c] - a[c]));
    }
    return out;
  }
};

// The page stores dequantised positions as float32 (web/viewer/motion_data.js): half a step of
// the grid, plus float32's half-ulp 2^-24 of the coordinate, plus float64 roundings of the lerp.
ExpectedDance expected_dance(const fs::path& bvh, const nlohmann::json& page_dance) {
  ExpectedDance e{dance_points(motion::read_bvh(bvh), bvh.string())};
  const double largest = test::largest_coordinate(e.points.positions);
  const double scale = page_dance["scale"].get<double>();
  e.tolerance = scale / 2 + std::ldexp(largest + scale, -24) + 8 * std::numeric_limits<double>::epsilon() * largest;
  return e;
}

double max_difference(const std::vector<double>& a, const nlohmann::json& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) worst = std::max(worst, std::abs(a[i] - b[i].get<double>()));
  return worst;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

// Frame times of the 60 fps dance (k / 60: frame k, and frame 2k at 120 fps), times between
// frames, and one past the end of the dances (which hold their last frame).
constexpr double k60 = 1.0 / 60;
const std::vector<double> kSeekTimes = {0.0, 90 * k60, 1.2345, 2.0, 300 * k60, 6.789, 479 * k60, 30.0};

std::vector<double> numbers(const nlohmann::json& values) {
  std::vector<double> out;
  for (const auto& v : values) out.push_back(v.get<double>());
  return out;
}

// One page and one browser run (about ten seconds) serve the checks below, each a section that
// names what it checks: a val dance at exactly 60 fps and the same dance at 120 fps
// (motion::resample copies each 60 fps frame to an even 120 fps frame), side by side.
TEST(ViewerInBrowser, ShowsEachDanceAtItsOwnRateOnOneClock) {
  VIEW_REQUIRE_BROWSER();
  const fs::path dir = dancepro::test::output_dir("browser");
  test::write_resampled(test::val_dance(), 60, dir / "dance60.bvh");
  test::write_resampled(dir / "dance60.bvh", 120, dir / "dance120.bvh");
  const test::ToolRun run = test::run_view({"--dance", (dir / "dance60.bvh").string(), "--compare",
                                            (dir / "dance120.bvh").string(), "--out", (dir / "page.html").string()});
  ASSERT_EQ(run.code, 0) << run.output;
  const nlohmann::json data = test::page_data(test::read_text(dir / "page.html"));
  const nlohmann::json r = open_in_browser(dir / "page.html", kSeekTimes);
  const ExpectedDance dances[] = {expected_dance(dir / "dance60.bvh", data["dances"][0]),
                                  expected_dance(dir / "dance120.bvh", data["dances"][1])};

  {
    SCOPED_TRACE("no script error, and every bone of both figures drawn at every time");
    EXPECT_EQ(r["done"], true);
    EXPECT_EQ(r["errors"], nlohmann::json::array()) << r["errors"].dump();
    EXPECT_TRUE(r["first_frame_ms"].is_number());
    ASSERT_EQ(r["seeks"].size(), kSeekTimes.size());
    for (const auto& seek : r["seeks"])
      for (const auto& dance : seek["dances"]) EXPECT_EQ(dance["segments"], 31) << seek["time"];  // the root ends none
  }
  {
    SCOPED_TRACE("the pose shown at a seek time is the FK of the file at that time");
    for (std::size_t k = 0; k < kSeekTimes.size(); ++k) {
      const nlohmann::json& seek = r["seeks"][k];
      EXPECT_EQ(seek["clock"].get<double>(), std::min(kSeekTimes[k], data["duration_s"].get<double>()));
      for (int d = 0; d < 2; ++d) {
        const nlohmann::json& shown = seek["dances"][d];
        EXPECT_EQ(shown["s"].get<double>(), std::min(std::max(kSeekTimes[k] / dances[d].points.frame_time, 0.0),
                                                     dances[d].points.frames - 1.0));
        EXPECT_LE(max_difference(dances[d].pose(kSeekTimes[k]), shown["pose"]), dances[d].tolerance)
            << "dance " << d << " at " << kSeekTimes[k] << " s";
      }
    }
  }
  {
    SCOPED_TRACE("the 120 fps and the 60 fps figure stay in sync");
    EXPECT_EQ(dances[1].points.frames, 2 * dances[0].points.frames - 1);
    for (const double t : {90 * k60, 300 * k60, 479 * k60}) {
      const auto k = static_cast<std::size_t>(std::find(kSeekTimes.begin(), kSeekTimes.end(), t) - kSeekTimes.begin());
      const nlohmann::json& seek = r["seeks"][k];
      // The files hold the same motion at these times (up to the writer's 6 decimals of angle)…
      const double files_differ = max_difference(dances[0].pose(t), dances[1].pose(t));
      EXPECT_LT(files_differ, 1e-4) << t;
      // …so the figures show the same pose, each from its own frames: frame k at 60 fps, frame 2k
      // at 120 fps. A clock that counted frames instead of time would put one at twice the time.
      EXPECT_LE(max_difference(numbers(seek["dances"][0]["pose"]), numbers(seek["dances"][1]["pose"])),
                dances[0].tolerance + dances[1].tolerance + files_differ)
          << t;
    }
  }
  {
    SCOPED_TRACE("the figures move between two times");
    const nlohmann::json& a = r["seeks"][1]["dances"][0];  // 1.5 s
    const nlohmann::json& b = r["seeks"][3]["dances"][0];  // 2.0 s
    EXPECT_GT(max_difference(numbers(a["pose"]), numbers(b["pose"])), 1000 * dances[0].tolerance);
    EXPECT_GT(max_difference(numbers(a["screen"]), numbers(b["screen"])), 5.0);  // pixels
  }
}

TEST(ViewerInBrowser, HoldsTheOriginalSongInTheAudioElement) {
  VIEW_REQUIRE_BROWSER();
  const fs::path dir = dancepro::test::output_dir("browser-song");
  const test::ToolRun run =
      test::run_view({"--dance", test::val_dance().string(), "--music", test::val_song().string(), "--song-format",
                      "original", "--out", (dir / "page.html").string()});
  ASSERT_EQ(run.code, 0) << run.output;
  const nlohmann::json data = test::page_data(test::read_text(dir / "page.html"));
  const nlohmann::json r = open_in_browser(dir / "page.html", {1.0});
  EXPECT_EQ(r["errors"], nlohmann::json::array()) << r["errors"].dump();
  const nlohmann::json& audio = r["audio"];
  EXPECT_EQ(audio["present"], true);
  EXPECT_EQ(audio["src_prefix"], "data:audio/mpeg;base64,");
  EXPECT_EQ(audio["src_length"].get<std::size_t>(), data["song"]["src"].get<std::string>().size());
  EXPECT_EQ(audio["error"], nullptr);
  ASSERT_TRUE(audio["duration_s"].is_number()) << audio.dump();
  // Decoders differ on an MP3's encoder delay and padding: up to three 1152-sample frames.
  EXPECT_NEAR(audio["duration_s"].get<double>(), audio::decode_audio(test::val_song()).duration_seconds(),
              3 * 1152 / 44100.0);
}

TEST(ViewerInBrowser, PlaysAReencodedSongAndDrawsTheFeedbackTimeline) {
  VIEW_REQUIRE_BROWSER();
  const fs::path dir = dancepro::test::output_dir("browser-feedback");
  const test::ToolRun run = test::run_view({"--dance", test::val_dance().string(), "--music", test::val_song().string(),
                                            "--song-format", "opus", "--feedback", test::example_feedback().string(),
                                            "--out", (dir / "page.html").string()});
  ASSERT_EQ(run.code, 0) << run.output;
  const nlohmann::json data = test::page_data(test::read_text(dir / "page.html"));
  const nlohmann::json r = open_in_browser(dir / "page.html", {1.0});
  EXPECT_EQ(r["errors"], nlohmann::json::array()) << r["errors"].dump();
  EXPECT_EQ(r["timeline"]["rows"],
            nlohmann::json::array({"axis", "offsets", "limb", "limb", "limb", "limb", "limb"}));
  EXPECT_EQ(r["timeline"]["beats"], data["beats"].size());
  EXPECT_EQ(r["feedback_shown"], true);
  const nlohmann::json& audio = r["audio"];
  EXPECT_EQ(audio["src_prefix"], "data:audio/ogg;codecs=opus;base64,");
  ASSERT_TRUE(audio["duration_s"].is_number()) << audio.dump();
  // The song is cut to the page and one second; the browser reads the length from the last Ogg
  // page's granule position, which may run to the end of its 20 ms Opus frame.
  EXPECT_NEAR(audio["duration_s"].get<double>(), data["song"]["duration_s"].get<double>(), 0.020);
}

}  // namespace
}  // namespace dancepro::view

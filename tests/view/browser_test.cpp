// The page in a real browser: Debian's chromium, headless, opens a page the `view` tool wrote
// with its test hook (page.html#test=seek:…, web/viewer/test_hook.js), which seeks, draws and
// writes what it drew into the DOM; --dump-dom hands that back. Skipped where no chromium is
// installed (scripts/setup.sh installs it).
#include <gtest/gtest.h>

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

// The suite's shared page, made once (SetUpTestSuite).
#define VIEW_REQUIRE_PAGE()  \
  VIEW_REQUIRE_BROWSER();    \
  ASSERT_NE(result_, nullptr) << "the page was not made or not opened"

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

class ViewerInBrowser : public ::testing::Test {
 protected:
  // A val dance at exactly 60 fps and the same dance at 120 fps (motion::resample copies every
  // 60 fps frame to an even 120 fps frame), side by side with the song.
  static void SetUpTestSuite() {
    if (!chromium_binary() || !audio::have_decoder()) return;
    dir_ = new fs::path(dancepro::test::output_dir("browser"));
    test::write_resampled(test::val_dance(), 60, *dir_ / "dance60.bvh");
    test::write_resampled(*dir_ / "dance60.bvh", 120, *dir_ / "dance120.bvh");
    const test::ToolRun run =
        test::run_view({"--dance", (*dir_ / "dance60.bvh").string(), "--compare", (*dir_ / "dance120.bvh").string(),
                        "--music", test::val_song().string(), "--out", (*dir_ / "page.html").string()});
    ASSERT_EQ(run.code, 0) << run.output;
    data_ = new nlohmann::json(test::page_data(test::read_text(*dir_ / "page.html")));
    result_ = new nlohmann::json(open_in_browser(*dir_ / "page.html", kTimes));
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete data_;
    delete result_;
  }

  // Frame times of the 60 fps dance (k / 60: frame k, and frame 2k at 120 fps), times between
  // frames, and one past the end of the dances (which hold their last frame).
  static constexpr double k60 = 1.0 / 60;
  static inline const std::vector<double> kTimes = {0.0, 90 * k60, 1.2345, 2.0, 300 * k60, 6.789, 479 * k60, 30.0};

  static inline fs::path* dir_ = nullptr;
  static inline nlohmann::json* data_ = nullptr;
  static inline nlohmann::json* result_ = nullptr;
};

TEST_F(ViewerInBrowser, RunsWithoutAScriptError) {
  VIEW_REQUIRE_PAGE();
  const nlohmann::json& r = *result_;
  EXPECT_EQ(r["done"], true);
  EXPECT_EQ(r["errors"], nlohmann::json::array()) << r["errors"].dump();
  EXPECT_TRUE(r["first_frame_ms"].is_number());
  ASSERT_EQ(r["seeks"].size(), kTimes.size());
  // Every bone of both figures was drawn (point 0, the root, ends no bone).
  for (const auto& seek : r["seeks"])
    for (const auto& dance : seek["dances"]) EXPECT_EQ(dance["segments"], 31) << seek["time"];
}

TEST_F(ViewerInBrowser, ShowsTheFkOfEachDanceAtTheSeekTime) {
  VIEW_REQUIRE_PAGE();
  const ExpectedDance dances[] = {expected_dance(*dir_ / "dance60.bvh", (*data_)["dances"][0]),
                                  expected_dance(*dir_ / "dance120.bvh", (*data_)["dances"][1])};
  for (std::size_t k = 0; k < kTimes.size(); ++k) {
    const nlohmann::json& seek = (*result_)["seeks"][k];
    EXPECT_EQ(seek["clock"].get<double>(), std::min(kTimes[k], (*data_)["duration_s"].get<double>()));
    for (int d = 0; d < 2; ++d) {
      const nlohmann::json& shown = seek["dances"][d];
      EXPECT_EQ(shown["s"].get<double>(),
                std::min(std::max(kTimes[k] / dances[d].points.frame_time, 0.0), dances[d].points.frames - 1.0));
      EXPECT_LE(max_difference(dances[d].pose(kTimes[k]), shown["pose"]), dances[d].tolerance)
          << "dance " << d << " at " << kTimes[k] << " s";
    }
  }
}

TEST_F(ViewerInBrowser, Keeps120And60FpsInSync) {
  VIEW_REQUIRE_PAGE();
  const ExpectedDance at60 = expected_dance(*dir_ / "dance60.bvh", (*data_)["dances"][0]);
  const ExpectedDance at120 = expected_dance(*dir_ / "dance120.bvh", (*data_)["dances"][1]);
  EXPECT_EQ(at120.points.frames, 2 * at60.points.frames - 1);
  for (const double t : {90 * k60, 300 * k60, 479 * k60}) {
    const std::size_t k = static_cast<std::size_t>(std::find(kTimes.begin(), kTimes.end(), t) - kTimes.begin());
    const nlohmann::json& seek = (*result_)["seeks"][k];
    // The files hold the same motion at these times (up to the writer's 6 decimals of angle)…
    const double files_differ = max_difference(at60.pose(t), at120.pose(t));
    EXPECT_LT(files_differ, 1e-4) << t;
    // …so the two figures show the same pose, each from its own frames: frame k at 60 fps and
    // frame 2k at 120 fps. A clock that counted frames instead of time would put the 120 fps
    // figure at half the time.
    std::vector<double> shown60, shown120;
    for (const auto& v : seek["dances"][0]["pose"]) shown60.push_back(v.get<double>());
    for (const auto& v : seek["dances"][1]["pose"]) shown120.push_back(v.get<double>());
    EXPECT_LE(max_difference(shown60, shown120), at60.tolerance + at120.tolerance + files_differ) << t;
  }
}

TEST_F(ViewerInBrowser, TheFiguresMoveBetweenTwoTimes) {
  VIEW_REQUIRE_PAGE();
  const nlohmann::json& seeks = (*result_)["seeks"];
  const ExpectedDance at60 = expected_dance(*dir_ / "dance60.bvh", (*data_)["dances"][0]);
  std::vector<double> a, b;
  for (const auto& v : seeks[1]["dances"][0]["pose"]) a.push_back(v.get<double>());
  for (const auto& v : seeks[3]["dances"][0]["pose"]) b.push_back(v.get<double>());
  // 1.5 s and 2.0 s apart in a dance: far more than the page's rounding.
  EXPECT_GT(max_difference(a, b), 1000 * at60.tolerance);
  std::vector<double> screen_a, screen_b;
  for (const auto& v : seeks[1]["dances"][0]["screen"]) screen_a.push_back(v.get<double>());
  for (const auto& v : seeks[3]["dances"][0]["screen"]) screen_b.push_back(v.get<double>());
  EXPECT_GT(max_difference(screen_a, screen_b), 5.0);  // pixels
}

TEST_F(ViewerInBrowser, TheAudioElementHoldsTheSong) {
  VIEW_REQUIRE_PAGE();
  const nlohmann::json& audio = (*result_)["audio"];
  EXPECT_EQ(audio["present"], true);
  EXPECT_EQ(audio["src_prefix"], "data:audio/mpeg;base64,");
  EXPECT_EQ(audio["src_length"].get<std::size_t>(), (*data_)["song"]["src"].get<std::string>().size());
  EXPECT_EQ(audio["error"], nullptr);
  ASSERT_TRUE(audio["duration_s"].is_number()) << audio.dump();
  // Decoders differ on an MP3's encoder delay and padding: up to three 1152-sample frames.
  EXPECT_NEAR(audio["duration_s"].get<double>(), audio::decode_audio(test::val_song()).duration_seconds(),
              3 * 1152 / 44100.0);
}

TEST(ViewerInBrowserWithFeedback, PlaysAnOpusSongAndDrawsTheFeedbackTimeline) {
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

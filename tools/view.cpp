// view — see and hear a dance in a browser: one self-contained HTML page (docs/view.md) that plays
// the dances side by side in 3D, in time with the song, over a timeline of the song's beats and,
// with --feedback, the per-beat timing offsets and the per-limb amplitude bars.
//
//   view --dance a.bvh [--compare b.bvh ...] [--music a.mp3|a.wav] [--feedback F.json]
//        [--skeleton auto|PRESET|MAP.yaml] [--up auto|x|y|z|-x|-y|-z]
//        [--song-format auto|original|opus] [--song-kbps 64]
//        --out page.html
//
// The page needs no network when opened: its scripts, style, the dances and the song are inside
// it. Bad input prints one line `error: FILE: …`, exits 2 and writes nothing.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "dancepro/audio/decode.hpp"
#include "dancepro/audio/encode.hpp"
#include "dancepro/audio/music_features.hpp"
#include "dancepro/io/atomic_file.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/tool.hpp"
#include "dancepro/motion/bvh.hpp"
#include "dancepro/motion/joint_map.hpp"
#include "dancepro/view/dance_frame.hpp"
#include "dancepro/view/feedback.hpp"
#include "dancepro/view/page_song.hpp"
#include "dancepro/view/viewer_page.hpp"

namespace {

using namespace dancepro;

// What a page may weigh and still be mailed (issue 17): with --song-format auto the song goes in
// re-encoded when the original would push the page past it (page_song.hpp).
constexpr std::size_t kPageBudgetBytes = 5'000'000;

struct Request {
  std::string dance;
  std::vector<std::string> compare;
  std::string music;
  std::string feedback;
  std::string skeleton = "auto";
  std::string up = "auto";
  view::SongFormat song_format = view::SongFormat::Auto;
  int song_kbps = view::kDefaultSongBitrate / 1000;
  std::string out;
};

// A dance's points, turned y-up, with their limbs (view/dance_frame.hpp).
view::EncodedDance load_dance(const std::string& path, const Request& r) {
  const motion::BvhFile bvh = motion::read_bvh(path);
  view::DancePoints points = view::dance_points(bvh, path);
  view::DanceFrame frame = view::frame_dance(bvh, points, r.skeleton, r.up, path);
  view::turn_y_up(points, frame.to_y_up);
  return view::encode_dance(std::filesystem::path(path).filename().string(), points, std::move(frame.limbs));
}

// The song's beats (the `exact` audio preset, DESIGN §9) within the page's length, in seconds.
void add_beats(const audio::Audio& song, const std::string& path, view::PageContent& page) {
  const audio::FeaturePreset preset = audio::exact_preset();
  try {
    const audio::Spectrogram mel = audio::preset_mel(audio::to_preset_rate(song, preset), preset);
    const audio::BeatTrack beats =
        audio::preset_beats(audio::preset_onset(audio::preset_db(mel, preset), preset), preset);
    const double seconds_per_frame = audio::preset_hop(preset) / preset.sample_rate;
    const double end = view::page_duration(page);
    for (const std::int64_t frame : beats.beat_frames)
      if (const double t = frame * seconds_per_frame; t <= end) page.beats_s.push_back(t);
    if (beats.tempo_bpm > 0) page.tempo_bpm = beats.tempo_bpm;
  } catch (const Error& e) {
    if (!e.file().empty()) throw;
    throw Error(path, e.message());  // e.g. a song too short for one analysis window
  }
}

double megabytes(std::size_t bytes) { return static_cast<double>(bytes) / 1e6; }

int write_page(const Request& r) {
  view::PageContent page;
  page.dances.push_back(load_dance(r.dance, r));
  for (const std::string& path : r.compare) page.dances.push_back(load_dance(path, r));
  if (!r.feedback.empty()) page.feedback = view::read_feedback(r.feedback);
  if (!r.music.empty()) {
    const audio::Audio song = audio::decode_audio(r.music, {.quiet = true});
    add_beats(song, r.music, page);
    // What the page weighs without its song tells how much the song may take.
    const std::size_t without_song = view::viewer_page(page).size();
    const std::size_t room = without_song < kPageBudgetBytes ? kPageBudgetBytes - without_song : 0;
    page.song = view::embed_song(r.music, song, r.song_format, r.song_kbps * 1000, view::page_duration(page), room);
  }
  const std::string html = view::viewer_page(page);
  io::write_file_atomically(r.out, html);

  std::printf("%s: %zu dance%s, %.2f s", r.out.c_str(), page.dances.size(), page.dances.size() == 1 ? "" : "s",
              view::page_duration(page));
  if (page.song) std::printf(", song %s (%s)", page.song->name.c_str(), page.song->encoding.c_str());
  if (!page.beats_s.empty()) std::printf(", %zu beats", page.beats_s.size());
  if (page.feedback) std::printf(", feedback");
  std::printf(", %.2f MB\n", megabytes(html.size()));
  if (html.size() > kPageBudgetBytes)
    std::printf("note: the page is over the %.0f MB budget; --song-format opus, a lower --song-kbps or fewer "
                "--compare dances make it smaller\n",
                megabytes(kPageBudgetBytes));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Write one self-contained HTML page that plays dances side by side in 3D with their song, "
               "over a timeline of the song's beats and, with --feedback, the timing offsets and limb "
               "amplitudes. The page needs no network: open it in any browser (docs/view.md)."};
  Request r;
  app.add_option("--dance", r.dance, "the dance to show (BVH, any skeleton and frame rate)")->required();
  app.add_option("--compare", r.compare,
                 "more dances to show beside it (e.g. the enhanced result); each plays at its own frame "
                 "rate against the one clock, and the page runs to the longest");
  app.add_option("--music", r.music,
                 "the song (MP3, WAV, FLAC, Ogg): embedded, played in sync (the dances start at song "
                 "time 0) and its beats drawn on the timeline");
  app.add_option("--feedback", r.feedback,
                 "a feedback file (enhance --feedback F.json, schema dancepro.feedback v1): per-beat "
                 "offsets, summary, worst passages, per-limb amplitude bars");
  app.add_option("--skeleton", r.skeleton,
                 "the joint map that colours the limbs and finds the feet and spine for --up auto: a "
                 "preset (" + motion::joint_map_preset_list() + "), a MAP.yaml, or auto (the preset that finds the most roles; "
                 "a skeleton none fits is drawn in one colour)")
      ->capture_default_str();
  app.add_option("--up", r.up,
                 "the files' up axis: auto (detected from each dance under its joint map; y where no map "
                 "fits), x, y, z, -x, -y or -z; the page turns it to y")
      ->check(CLI::IsMember({"auto", "x", "y", "z", "-x", "-y", "-z"}))
      ->capture_default_str();
  std::string song_format = "auto";
  app.add_option("--song-format", song_format,
                 "how the song is embedded: original (the file as it is), opus (re-encoded as Ogg/Opus, "
                 "mono, cut to the page's length), or auto (the original when browsers play it, the "
                 "page stays within 5 MB and it is at most twice the size of its re-encoding, else opus)")
      ->check(CLI::IsMember({"auto", "original", "opus"}))
      ->capture_default_str();
  app.add_option("--song-kbps", r.song_kbps, "target bitrate of a re-encoded song, kb/s (Opus, mono)")
      ->check(CLI::Range(audio::kOpusMinBitrate / 1000, audio::kOpusMaxBitrate / 1000))
      ->capture_default_str();
  app.add_option("--out", r.out, "the page to write (HTML, written atomically)")->required();
  return io::run_tool(app, argc, argv, [&] {
    r.song_format = song_format == "opus"       ? view::SongFormat::Opus
                    : song_format == "original" ? view::SongFormat::Original
                                                : view::SongFormat::Auto;
    return write_page(r);
  });
}

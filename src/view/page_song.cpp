#include "dancepro/view/page_song.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "dancepro/audio/encode.hpp"
#include "dancepro/io/base64.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::view {
namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string(), "cannot open the song");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(path.string(), "cannot read the song");
  return bytes;
}

std::size_t base64_size(std::size_t bytes) { return (bytes + 2) / 3 * 4; }

// The tail past the page's end that a re-encoded song keeps, and how much larger than its
// re-encoding an original may be and still count as compact (see the header).
constexpr double kSongTailSeconds = 1.0;
constexpr double kCompactFactor = 2.0;

}  // namespace

std::size_t PageSong::data_url_size() const {
  return std::string("data:").size() + mime.size() + std::string(";base64,").size() + base64_size(bytes.size());
}

std::string PageSong::data_url() const { return "data:" + mime + ";base64," + io::base64_encode(bytes); }

std::string browser_mime_type(const std::filesystem::path& path) {
  const std::string extension = lower(path.extension().string());
  if (extension == ".mp3") return "audio/mpeg";
  if (extension == ".wav") return "audio/wav";
  if (extension == ".ogg" || extension == ".oga" || extension == ".opus") return "audio/ogg";
  if (extension == ".flac") return "audio/flac";
  return {};
}

PageSong embed_song(const std::filesystem::path& path, const audio::Audio& decoded, SongFormat format,
                    int opus_bitrate, double play_s, std::size_t room_bytes) {
  PageSong song;
  song.name = path.filename().string();
  const std::string mime = browser_mime_type(path);
  if (format == SongFormat::Original && mime.empty())
    throw Error(path.string(), "browsers do not play " + path.extension().string() +
                                   " files; embed it re-encoded (--song-format opus)");
  // The part of the song the page plays, and what it would weigh re-encoded.
  const double played_s = std::min(play_s + kSongTailSeconds, decoded.duration_seconds());
  const double reencoded_bytes = opus_bitrate / 8.0 * played_s;
  if (format != SongFormat::Opus && !mime.empty()) {
    song.mime = mime;
    song.bytes = read_bytes(path);
    song.duration_s = decoded.duration_seconds();
    song.encoding = "original " + lower(path.extension().string()).substr(1);
    const bool compact = static_cast<double>(song.bytes.size()) <= kCompactFactor * reencoded_bytes;
    if (format == SongFormat::Original || (song.data_url_size() <= room_bytes && compact)) return song;
  }

  // Re-encode the part the page plays.
  audio::Audio part;
  part.sample_rate = decoded.sample_rate;
  const auto keep = static_cast<std::size_t>(std::ceil(played_s * decoded.sample_rate));
  part.samples.assign(decoded.samples.begin(),
                      decoded.samples.begin() + static_cast<std::ptrdiff_t>(std::min(keep, decoded.samples.size())));
  try {
    song.bytes = audio::encode_ogg_opus(part, opus_bitrate);
  } catch (const Error& e) {
    throw Error(path.string(), e.message());
  }
  song.mime = "audio/ogg;codecs=opus";
  song.duration_s = part.duration_seconds();
  char description[96];
  std::snprintf(description, sizeof description, "Ogg/Opus, %d kb/s, mono, %s%.1f s", opus_bitrate / 1000,
                part.samples.size() < decoded.samples.size() ? "first " : "", song.duration_s);
  song.encoding = description;
  return song;
}

}  // namespace dancepro::view

// The song a `view` page embeds, as a data: URL the page's audio element plays.
//
// A page should stay small enough to mail (≤ 5 MB for an 80-second dance, issue 17) and open in
// under a second, and its size weighs on its opening time (bench/RESULTS.md: on a loaded VM an
// 80-second page of 4.9 MB was ready to play in 0.8–1.6 s where the same page of 1.5 MB took
// 0.7–1.1 s). The AIST++ songs are
// 320 kb/s MP3 (3.2 MB for 80 s, 4.3 MB once base64-encoded). So, unless told otherwise, the
// original file goes in only when the browser plays its format, the page stays within its budget
// with it, and it is compact already — at most twice what the re-encoded song would weigh, so
// that re-encoding would gain little. Else the song is re-encoded as Ogg/Opus (encode.hpp), mono,
// at a target of 64 kb/s — Opus's own recommendation for full-band mono music — which is 0.85 MB
// of base64 for 80 s. The re-encoded song is cut to the page's length plus one second (the page
// never plays past its longest dance; the second keeps the end clear of the encoder's padding).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dancepro/audio/decode.hpp"

namespace dancepro::view {

enum class SongFormat {
  Auto,      // the original if browsers play it, it fits the budget and it is compact, else Opus
  Original,  // the file as it is (an error for a format browsers do not play)
  Opus,      // always re-encoded
};

inline constexpr int kDefaultSongBitrate = 64'000;  // bits per second, Opus target (mono)

struct PageSong {
  std::string name;   // the file name (no folder)
  std::string mime;   // "audio/mpeg", "audio/ogg;codecs=opus", …
  std::vector<std::uint8_t> bytes;
  double duration_s = 0;  // of what is embedded
  std::string encoding;   // for people: "original MP3" or "Ogg/Opus, 64 kb/s, mono, first 13.0 s"

  // The length of its data: URL, "data:<mime>;base64,<base64>".
  std::size_t data_url_size() const;
  std::string data_url() const;
};

// The MIME type Chromium and Firefox play a file as, by its extension (.mp3, .wav, .ogg, .oga,
// .opus, .flac, case-insensitive); empty for any other.
std::string browser_mime_type(const std::filesystem::path& path);

// The song to embed. `decoded` is the file decoded (decode.hpp); `play_s` the page's length in
// seconds; `room_bytes` what the page's budget leaves for the song's data: URL. Throws
// dancepro::Error(path, …) for SongFormat::Original on a format browsers do not play or a file
// that cannot be read, and for a failed re-encoding.
PageSong embed_song(const std::filesystem::path& path, const audio::Audio& decoded, SongFormat format,
                    int opus_bitrate, double play_s, std::size_t room_bytes);

}  // namespace dancepro::view

// Encoding a signal into a compact file that browsers play: Ogg/Opus through libsndfile (1.2
// writes it with libopus), for the song a `view` page embeds.
//
// Opus codes only 8, 12, 16, 24 or 48 kHz, so the signal is resampled to 48 kHz first (libsoxr,
// resample.hpp). libsndfile sets Opus's bitrate from its compression level as
// (1 − level) · 250 kbps + 6 kbps per channel (ogg_opus.c, SFC_SET_COMPRESSION_LEVEL); that
// formula is inverted here, so the bitrate asked for is the encoder's target (it is a VBR target:
// the stream's real rate varies with the music by some ±10 %).
#pragma once

#include <cstdint>
#include <vector>

#include "dancepro/audio/decode.hpp"

namespace dancepro::audio {

// Whether this build can encode (it was built with libsndfile).
bool have_encoder();

// Opus's usable target range per channel, in bits per second.
inline constexpr int kOpusMinBitrate = 6'000;
inline constexpr int kOpusMaxBitrate = 256'000;

// The bytes of an Ogg/Opus file holding `audio` (mono) at a target of `bitrate` bits per second.
// Throws dancepro::Error for an empty signal, a bitrate outside [kOpusMinBitrate,
// kOpusMaxBitrate], a build without libsndfile, and a rate the build cannot resample.
std::vector<std::uint8_t> encode_ogg_opus(const Audio& audio, int bitrate);

}  // namespace dancepro::audio

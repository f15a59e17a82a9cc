// Decoding audio files into one mono float signal.
//
// Decoding goes through libsndfile (WAV, AIFF, FLAC, Ogg Vorbis/Opus and, from libsndfile 1.1, MP3
// — the AIST++ songs are MP3), which is also what the reference outputs were made with
// (python-soundfile 0.12 on libsndfile 1.2, ../shared/golden/README.md). A build without
// libsndfile (DANCEPRO_WITH_SNDFILE=OFF, as on the GPU machine) reads WAV files only (wav.hpp).
#pragma once

#include <filesystem>
#include <span>
#include <vector>

namespace dancepro::audio {

// A mono signal: samples in libsndfile's float scale (full-scale PCM is ±1; decoded MP3 may
// exceed it slightly), at sample_rate samples per second.
struct Audio {
  std::vector<float> samples;
  double sample_rate = 0;

  double duration_seconds() const { return sample_rate > 0 ? samples.size() / sample_rate : 0; }
};

// Whether this build decodes every format above (it was built with libsndfile); without, WAV only.
bool have_decoder();

struct DecodeOptions {
  // Silence what the decoders print themselves while they run (libmpg123 writes notes about
  // damaged MP3 frames to stderr; our Error says what went wrong). This points the process's
  // stderr at /dev/null for the duration of the call, so it is for single-threaded programs —
  // the tools, whose contract is one `error: …` line — not for libraries with worker threads.
  bool quiet = false;
};

// Reads the whole file as float and mixes it down to mono by the channel mean, in float32 as
// librosa.load(mono=True) does: (c0 + c1 + …) / C, summed in channel order.
// Throws dancepro::Error("PATH: …") for a missing, unreadable, corrupt or unsupported file, a file
// with no channels, no sample rate or no samples, a non-finite sample, and in a build without
// libsndfile a file that is not a WAV.
Audio decode_audio(const std::filesystem::path& path, const DecodeOptions& options = {});

// The channel mean of interleaved frames (frame-major: c0 c1 … c0 c1 …), in float32 and channel
// order as above. `interleaved.size()` must be a multiple of `channels` (≥ 1).
std::vector<float> mix_to_mono(std::span<const float> interleaved, int channels);

}  // namespace dancepro::audio

#include "dancepro/audio/decode.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include "dancepro/audio/wav.hpp"
#include "dancepro/io/error.hpp"

#ifdef DANCEPRO_WITH_SNDFILE
#include <fcntl.h>
#include <sndfile.h>
#include <unistd.h>

#include <cstdio>
#endif

namespace dancepro::audio {

bool have_decoder() {
#ifdef DANCEPRO_WITH_SNDFILE
  return true;
#else
  return false;
#endif
}

std::vector<float> mix_to_mono(std::span<const float> interleaved, int channels) {
  if (channels < 1 || interleaved.size() % static_cast<std::size_t>(channels) != 0)
    throw Error("mix_to_mono: " + std::to_string(interleaved.size()) +
                " samples are not whole frames of " + std::to_string(channels) + " channels");
  if (channels == 1) return {interleaved.begin(), interleaved.end()};
  const std::size_t frames = interleaved.size() / static_cast<std::size_t>(channels);
  const float count = static_cast<float>(channels);
  std::vector<float> mono(frames);
  for (std::size_t i = 0; i < frames; ++i) {
    // np.mean(y, axis=0) in float32: 0 + c0 + c1 + …, then / C.
    float sum = 0.0f;
    for (int c = 0; c < channels; ++c) sum += interleaved[i * channels + c];
    mono[i] = sum / count;
  }
  return mono;
}

#ifdef DANCEPRO_WITH_SNDFILE
namespace {

struct SndFileCloser {
  void operator()(SNDFILE* file) const { sf_close(file); }
};

// Points stderr at /dev/null until destroyed (DecodeOptions::quiet).
class SilencedStderr {
 public:
  explicit SilencedStderr(bool active) {
    if (!active) return;
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    if (null >= 0) ::close(null);
  }
  ~SilencedStderr() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
  }
  SilencedStderr(const SilencedStderr&) = delete;
  SilencedStderr& operator=(const SilencedStderr&) = delete;

 private:
  int saved_ = -1;
};

// libsndfile's reason for an sf_open that failed. Its MPEG decoder (1.2) reports a file it finds
// no frames in as "File does not exist or is not a regular file (possibly a pipe?)", which is
// false here: decode_audio has just seen the file exist. That reason is replaced by what it means.
std::string open_failure_reason(const std::filesystem::path& path) {
  std::string reason = sf_strerror(nullptr);
  if (!reason.empty() && reason.back() == '.') reason.pop_back();
  std::error_code ec;
  if (reason.find("does not exist") != std::string::npos && std::filesystem::is_regular_file(path, ec))
    reason = "no audio stream found in the file";
  return reason;
}

}  // namespace

Audio decode_audio(const std::filesystem::path& path, const DecodeOptions& options) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(name, "no such file");
  if (std::filesystem::is_directory(path, ec)) throw Error(name, "is a directory, not an audio file");

  const SilencedStderr silence(options.quiet);
  SF_INFO info{};
  std::unique_ptr<SNDFILE, SndFileCloser> file(sf_open(name.c_str(), SFM_READ, &info));
  if (!file)
    throw Error(name, "cannot decode: not an audio file libsndfile reads (WAV, AIFF, FLAC, Ogg, "
                      "MP3, …), or damaged (libsndfile: " + open_failure_reason(path) + ")");
  if (info.channels < 1) throw Error(name, "the file declares no channels");
  if (info.samplerate < 1) throw Error(name, "the file declares no sample rate");
  if (info.frames < 1) throw Error(name, "the file holds no samples");

  // libsndfile's frame count is exact for PCM and an estimate for some compressed formats, so
  // read in blocks until the decoder stops rather than trusting it.
  const int channels = info.channels;
  std::vector<float> interleaved;
  // The header's frame count is untrusted (a damaged file may claim 2^62): the reservation is
  // capped by the file's size, which bounds an uncompressed file's samples; a compressed file
  // grows the vector as it decodes.
  const std::uintmax_t file_bytes = std::filesystem::file_size(path, ec);
  const auto claimed = static_cast<std::uintmax_t>(info.frames) * static_cast<std::uintmax_t>(channels);
  interleaved.reserve(static_cast<std::size_t>(ec ? 0 : std::min(claimed, file_bytes)));
  std::vector<float> block(static_cast<std::size_t>(65536) * channels);
  for (;;) {
    const sf_count_t got = sf_readf_float(file.get(), block.data(), 65536);
    if (got <= 0) break;
    interleaved.insert(interleaved.end(), block.begin(), block.begin() + got * channels);
  }
  if (sf_error(file.get()) != SF_ERR_NO_ERROR)
    throw Error(name, std::string("decoding failed: ") + sf_strerror(file.get()));
  if (interleaved.empty()) throw Error(name, "the file holds no samples");
  for (std::size_t i = 0; i < interleaved.size(); ++i)
    if (!std::isfinite(interleaved[i]))
      throw Error(name, "non-finite sample at frame " + std::to_string(i / channels) +
                            ", channel " + std::to_string(i % channels));

  return Audio{mix_to_mono(interleaved, channels), static_cast<double>(info.samplerate)};
}

#else

// Without libsndfile (DANCEPRO_WITH_SNDFILE=OFF, the GPU machine) only WAV is read (wav.hpp).
Audio decode_audio(const std::filesystem::path& path, const DecodeOptions&) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(path.string(), "no such file");
  return read_wav(path);
}

#endif

}  // namespace dancepro::audio

#include "dancepro/audio/encode.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "dancepro/audio/resample.hpp"
#include "dancepro/io/error.hpp"

#ifdef DANCEPRO_WITH_SNDFILE
#include <sndfile.h>
#endif

namespace dancepro::audio {

bool have_encoder() {
#ifdef DANCEPRO_WITH_SNDFILE
  return true;
#else
  return false;
#endif
}

#ifdef DANCEPRO_WITH_SNDFILE
namespace {

constexpr int kOpusRate = 48'000;

// libsndfile writes through these callbacks into a growing buffer (SF_VIRTUAL_IO), so nothing
// touches the disk; the Ogg writer seeks back only within what it has written.
struct MemoryFile {
  std::vector<std::uint8_t> bytes;
  sf_count_t position = 0;
};

sf_count_t memory_length(void* user) { return static_cast<sf_count_t>(static_cast<MemoryFile*>(user)->bytes.size()); }

sf_count_t memory_seek(sf_count_t offset, int whence, void* user) {
  auto* file = static_cast<MemoryFile*>(user);
  const sf_count_t base = whence == SEEK_CUR ? file->position
                          : whence == SEEK_END ? static_cast<sf_count_t>(file->bytes.size())
                                               : 0;
  if (base + offset < 0) return -1;
  file->position = base + offset;
  return file->position;
}

sf_count_t memory_read(void* destination, sf_count_t count, void* user) {
  auto* file = static_cast<MemoryFile*>(user);
  const sf_count_t size = static_cast<sf_count_t>(file->bytes.size());
  const sf_count_t n = std::max<sf_count_t>(0, std::min(count, size - file->position));
  if (n > 0) std::memcpy(destination, file->bytes.data() + file->position, static_cast<std::size_t>(n));
  file->position += n;
  return n;
}

sf_count_t memory_write(const void* source, sf_count_t count, void* user) {
  auto* file = static_cast<MemoryFile*>(user);
  const std::size_t end = static_cast<std::size_t>(file->position + count);
  if (end > file->bytes.size()) file->bytes.resize(end);
  std::memcpy(file->bytes.data() + file->position, source, static_cast<std::size_t>(count));
  file->position += count;
  return count;
}

sf_count_t memory_tell(void* user) { return static_cast<MemoryFile*>(user)->position; }

struct SndFileCloser {
  void operator()(SNDFILE* file) const { sf_close(file); }
};

}  // namespace

std::vector<std::uint8_t> encode_ogg_opus(const Audio& audio, int bitrate) {
  if (audio.samples.empty() || audio.sample_rate <= 0) throw Error("encode_ogg_opus: the signal is empty");
  if (bitrate < kOpusMinBitrate || bitrate > kOpusMaxBitrate)
    throw Error("encode_ogg_opus: bitrate " + std::to_string(bitrate) + " b/s is outside Opus's " +
                std::to_string(kOpusMinBitrate) + "-" + std::to_string(kOpusMaxBitrate));
  const Audio at_48k = resample(audio, kOpusRate);

  MemoryFile file;
  SF_VIRTUAL_IO io{memory_length, memory_seek, memory_read, memory_write, memory_tell};
  SF_INFO info{};
  info.samplerate = kOpusRate;
  info.channels = 1;
  info.format = SF_FORMAT_OGG | SF_FORMAT_OPUS;
  {
    std::unique_ptr<SNDFILE, SndFileCloser> out(sf_open_virtual(&io, SFM_WRITE, &info, &file));
    if (!out) throw Error(std::string("encode_ogg_opus: ") + sf_strerror(nullptr));
    // Inverts libsndfile's bitrate = ((1 − level) · 250000 + 6000) · channels (see the header).
    double level = 1.0 - (bitrate - 6000.0) / 250000.0;
    if (sf_command(out.get(), SFC_SET_COMPRESSION_LEVEL, &level, sizeof level) != SF_TRUE)
      throw Error("encode_ogg_opus: libsndfile refused the bitrate " + std::to_string(bitrate));
    const auto frames = static_cast<sf_count_t>(at_48k.samples.size());
    if (sf_writef_float(out.get(), at_48k.samples.data(), frames) != frames)
      throw Error(std::string("encode_ogg_opus: ") + sf_strerror(out.get()));
  }  // sf_close flushes the last pages
  return std::move(file.bytes);
}

#else

std::vector<std::uint8_t> encode_ogg_opus(const Audio&, int) {
  throw Error("encode_ogg_opus: this build has no audio encoder (built without libsndfile)");
}

#endif

}  // namespace dancepro::audio

#include "dancepro/audio/wav.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "dancepro/io/error.hpp"

namespace dancepro::audio {
namespace {

constexpr std::uint16_t kPcm = 1, kFloat = 3, kExtensible = 0xFFFE;

std::uint32_t u32(const unsigned char* p) { return p[0] | (p[1] << 8) | (p[2] << 16) | (std::uint32_t{p[3]} << 24); }
std::uint16_t u16(const unsigned char* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }

// One sample of `bits` at `p` (little-endian) as libsndfile's float.
float sample(const unsigned char* p, std::uint16_t format, int bits) {
  if (format == kFloat) {
    if (bits == 32) {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    double v;
    std::memcpy(&v, p, 8);
    return static_cast<float>(v);
  }
  switch (bits) {
    case 8: return static_cast<float>(static_cast<int>(p[0]) - 128) / 128.0f;
    case 16: return static_cast<float>(static_cast<std::int16_t>(u16(p))) / 32768.0f;
    case 24: {
      const std::int32_t v = static_cast<std::int32_t>((p[0] << 8) | (p[1] << 16) | (std::uint32_t{p[2]} << 24)) >> 8;
      return static_cast<float>(static_cast<double>(v) / 8388608.0);
    }
    default: return static_cast<float>(static_cast<double>(static_cast<std::int32_t>(u32(p))) / 2147483648.0);
  }
}

}  // namespace

Audio read_wav(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(name, "cannot open the file");
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 12 || std::memcmp(bytes.data(), "RIFF", 4) != 0 || std::memcmp(bytes.data() + 8, "WAVE", 4) != 0)
    throw Error(name, "not a WAV file (no RIFF/WAVE header); this build reads WAV only (no libsndfile)");
  std::uint16_t format = 0, channels = 0, bits = 0;
  std::uint32_t rate = 0;
  const unsigned char* data = nullptr;
  std::size_t data_size = 0;
  for (std::size_t at = 12; at + 8 <= bytes.size();) {
    const std::uint32_t size = u32(&bytes[at + 4]);
    const std::size_t body = at + 8;
    if (size > bytes.size() - body) {
      // A data chunk cut short by a writer that died: keep what is there, as libsndfile does.
      if (std::memcmp(&bytes[at], "data", 4) != 0) throw Error(name, "truncated WAV chunk");
    }
    const std::size_t length = std::min<std::size_t>(size, bytes.size() - body);
    if (std::memcmp(&bytes[at], "fmt ", 4) == 0) {
      if (length < 16) throw Error(name, "WAV fmt chunk too short");
      format = u16(&bytes[body]);
      channels = u16(&bytes[body + 2]);
      rate = u32(&bytes[body + 4]);
      bits = u16(&bytes[body + 14]);
      if (format == kExtensible) {
        if (length < 26) throw Error(name, "WAV extensible fmt chunk too short");
        format = u16(&bytes[body + 24]);  // the sub-format GUID's first two bytes
      }
    } else if (std::memcmp(&bytes[at], "data", 4) == 0) {
      data = &bytes[body];
      data_size = length;
    }
    at = body + length + (length & 1);
  }
  if (format == 0) throw Error(name, "WAV file without a fmt chunk");
  const bool pcm = format == kPcm && (bits == 8 || bits == 16 || bits == 24 || bits == 32);
  const bool real = format == kFloat && (bits == 32 || bits == 64);
  if (!pcm && !real)
    throw Error(name, "unsupported WAV encoding (format " + std::to_string(format) + ", " + std::to_string(bits) +
                          " bits); this build reads PCM 8/16/24/32 and float 32/64");
  if (channels < 1) throw Error(name, "the file declares no channels");
  if (rate < 1) throw Error(name, "the file declares no sample rate");
  const std::size_t frame_bytes = static_cast<std::size_t>(channels) * (bits / 8);
  const std::size_t frames = data == nullptr ? 0 : data_size / frame_bytes;
  if (frames == 0) throw Error(name, "the file holds no samples");
  std::vector<float> interleaved(frames * channels);
  for (std::size_t i = 0; i < interleaved.size(); ++i) {
    interleaved[i] = sample(data + i * (bits / 8), format, bits);
    if (!std::isfinite(interleaved[i]))
      throw Error(name, "non-finite sample at frame " + std::to_string(i / channels) + ", channel " +
                            std::to_string(i % channels));
  }
  return Audio{mix_to_mono(interleaved, channels), static_cast<double>(rate)};
}

}  // namespace dancepro::audio

#include "wav_files.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace dancepro::audio::test {
namespace {

void put(std::vector<char>& out, std::uint32_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
}

}  // namespace

void write_wav(const std::filesystem::path& path, const WavHeader& h,
               std::span<const float> samples) {
  const int bytes_per_sample = h.float32 ? 4 : 2;
  const auto data_bytes = static_cast<std::uint32_t>(samples.size() * bytes_per_sample);
  std::vector<char> out;
  out.insert(out.end(), {'R', 'I', 'F', 'F'});
  put(out, 36 + data_bytes, 4);
  out.insert(out.end(), {'W', 'A', 'V', 'E', 'f', 'm', 't', ' '});
  put(out, 16, 4);
  put(out, h.float32 ? 3 : 1, 2);
  put(out, static_cast<std::uint32_t>(h.channels), 2);
  put(out, static_cast<std::uint32_t>(h.sample_rate), 4);
  put(out, static_cast<std::uint32_t>(h.sample_rate * h.channels * bytes_per_sample), 4);
  put(out, static_cast<std::uint32_t>(h.channels * bytes_per_sample), 2);
  put(out, static_cast<std::uint32_t>(8 * bytes_per_sample), 2);
  out.insert(out.end(), {'d', 'a', 't', 'a'});
  put(out, data_bytes, 4);
  for (const float s : samples) {
    if (h.float32) {
      std::uint32_t bits;
      std::memcpy(&bits, &s, 4);
      put(out, bits, 4);
    } else {
      const auto v = static_cast<std::int16_t>(std::lround(s * 32767.0f));
      put(out, static_cast<std::uint16_t>(v), 2);
    }
  }
  std::ofstream(path, std::ios::binary).write(out.data(), static_cast<std::streamsize>(out.size()));
}

}  // namespace dancepro::audio::test

// Sample-rate conversion through libsoxr, librosa's own default resampler (res_type "soxr_hq").
//
// A build without libsoxr (DANCEPRO_WITH_SOXR=OFF) can only "resample" to the same rate; any
// other conversion throws a dancepro::Error that says so.
#pragma once

#include <span>
#include <vector>

#include "dancepro/audio/decode.hpp"

namespace dancepro::audio {

// Whether this build can convert between sample rates.
bool have_resampler();

// Converts `samples` from `from_rate` to `to_rate` (Hz, both > 0) with soxr's high-quality
// (SOXR_HQ) linear-phase filter. The result has ceil(n · to_rate / from_rate) samples, as
// librosa.resample's `fix_length` gives. Equal rates return a copy.
std::vector<float> resample(std::span<const float> samples, double from_rate, double to_rate);

// `audio` at `to_rate` (a copy when it already is).
Audio resample(const Audio& audio, double to_rate);

}  // namespace dancepro::audio

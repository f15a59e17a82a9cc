// Decibel scales (librosa.power_to_db, librosa.amplitude_to_db), in librosa's float32 arithmetic.
//
// power_to_db(S) = max(10·log10(max(S, amin)) − 10·log10(max(ref, amin)), max(·) − top_db):
// float32 values (10·log10 within an ulp of numpy's float32 log10), and the floor
// float32(double(max) − top_db), as numpy 1.24 computes it. amplitude_to_db(S) =
// power_to_db(S², ref², amin², top_db) with S² in float32.
#pragma once

#include <optional>

#include "dancepro/audio/spectrogram.hpp"

namespace dancepro::audio {

// `power` ≥ 0 (a power spectrogram); ref > 0, amin > 0, top_db ≥ 0 or none (no floor).
// Throws dancepro::Error for amin ≤ 0 or top_db < 0.
Spectrogram power_to_db(const Spectrogram& power, double ref = 1.0, double amin = 1e-10,
                        std::optional<double> top_db = 80.0);

// `amplitude` ≥ 0 (a magnitude spectrogram). The authors apply it to a *power* mel spectrogram,
// which doubles the dB scale (DESIGN §5.2 step 5); the `official` preset reproduces that.
Spectrogram amplitude_to_db(const Spectrogram& amplitude, double ref = 1.0, double amin = 1e-5,
                            std::optional<double> top_db = 80.0);

}  // namespace dancepro::audio

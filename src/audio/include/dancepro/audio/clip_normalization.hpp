// The authors' per-clip normalisation of a dB spectrogram (DESIGN §5.2 step 6).
#pragma once

#include "dancepro/audio/spectrogram.hpp"

namespace dancepro::audio {

// (x − mean)/(max − min) with scalars over the whole matrix (no per-band statistics), or zeros
// when max == min — numpy float32 arithmetic, the mean numpy's float32 sum (numpy_sum.hpp) over
// the matrix in librosa's band-major order. An empty matrix is returned as is.
Spectrogram normalize_clip(const Spectrogram& db);

}  // namespace dancepro::audio

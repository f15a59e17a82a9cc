// The array type of the audio front end: one column per frame, one row per channel (a frequency
// bin of an STFT or a band of a mel spectrogram).
//
// Eigen's default column-major layout keeps each frame's channels contiguous, which is the order
// the per-frame work (FFT → power → mel) produces them in, and exactly the C-order bytes of a
// frames × channels `.npy` (what `features` writes). librosa's arrays are channels × frames, so
// librosa's `S[f, t]` is `spectrogram(f, t)` here.
#pragma once

#include <Eigen/Core>

namespace dancepro::audio {

using Spectrogram = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor>;

}  // namespace dancepro::audio

# Sources of the audio module (headers in include/dancepro/audio/): decode → resample → STFT →
# mel → dB → onsets → tempo → beats, the presets, the features of a dance, and encoding (Ogg/Opus).
target_sources(dancepro PRIVATE
  decode.cpp
  wav.cpp
  resample.cpp
  real_fft.cpp
  stft.cpp
  mel_filterbank.cpp
  mel_spectrogram.cpp
  decibels.cpp
  numpy_sum.cpp
  clip_normalization.cpp
  onset.cpp
  tempo.cpp
  beat_track.cpp
  feature_preset.cpp
  music_features.cpp
  encode.cpp
)

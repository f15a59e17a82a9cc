# Sources of the audio module (headers in include/dancepro/audio/): decode → resample → STFT →
# mel → dB → onsets → tempo → beats, the presets, the features of a dance, and encoding (Ogg/Opus).
dancepro_layer(audio DEPENDS io)
target_sources(dancepro_audio PRIVATE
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
target_link_libraries(dancepro_audio PUBLIC Eigen3::Eigen PRIVATE PkgConfig::FFTW3)
if(DANCEPRO_WITH_SNDFILE)
  target_link_libraries(dancepro_audio PRIVATE PkgConfig::SNDFILE)
endif()
if(DANCEPRO_WITH_SOXR)
  target_link_libraries(dancepro_audio PRIVATE PkgConfig::SOXR)
endif()

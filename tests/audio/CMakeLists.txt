# Tests of the audio module, one file per source file of src/audio/, plus the `features` tool.
# golden_cases.* read ../shared/golden/audio; wav_files.* write small WAVs for the error cases.
dancepro_test_suite(audio SOURCES
  golden_cases.cpp
  wav_files.cpp
  decode_test.cpp
  wav_test.cpp
  resample_test.cpp
  real_fft_test.cpp
  stft_test.cpp
  mel_filterbank_test.cpp
  mel_spectrogram_test.cpp
  decibels_test.cpp
  numpy_sum_test.cpp
  clip_normalization_test.cpp
  onset_test.cpp
  tempo_test.cpp
  beat_track_test.cpp
  feature_preset_test.cpp
  music_features_test.cpp
  features_tool_test.cpp
  encode_test.cpp
)
if(TARGET test_audio)
  # The tool test runs build/bin/features.
  add_dependencies(test_audio features)

  # The 60 songs of the full set (~5 s of CPU) need build/data/aistpp-full: label `long`, which
  # the ci and release test presets exclude. Run it with `ctest --preset long`.
  add_executable(test_audio_long music_features_full_set_test.cpp golden_cases.cpp)
  target_link_libraries(test_audio_long PRIVATE dancepro_warnings dancepro_audio dancepro_test_support
                        GTest::gtest_main nlohmann_json::nlohmann_json)
  gtest_discover_tests(test_audio_long DISCOVERY_TIMEOUT 60 PROPERTIES LABELS long TIMEOUT 600
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()

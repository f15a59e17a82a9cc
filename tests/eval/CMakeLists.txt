# Tests of the eval module, one file per source file of src/eval/.
dancepro_test_suite(eval SOURCES
  summary_test.cpp
  time_error_test.cpp
  pose_error_test.cpp
  kinetic_features_test.cpp
  frechet_distance_test.cpp
  geometric_features_test.cpp
  beat_align_test.cpp
)

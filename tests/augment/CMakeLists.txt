# Tests of the augment module, one file per source file of src/augment/, and the tool end to end.
dancepro_test_suite(augment USES eval SOURCES
  config_test.cpp
  random_stream_test.cpp
  motion_beats_test.cpp
  key_frames_test.cpp
  spatial_disturbance_test.cpp
  temporal_disturbance_test.cpp
  ground_truth_test.cpp
  augment_dance_test.cpp
  dance_inputs_test.cpp
  manifest_test.cpp
  manifest_reader_test.cpp
  augment_job_test.cpp
  augment_tool_test.cpp
)
# The tool tests run the binary, so it is built with them.
add_dependencies(test_augment augment)

# The issue's faithfulness check on the 20 val dances × 4 copies, twice (~30 s on 2 cores):
# label `long`, which the ci and release test presets exclude. Run it with
# `ctest --test-dir build/release -L long -R Faithfulness --verbose`.
add_executable(test_augment_long faithfulness_test.cpp)
target_link_libraries(test_augment_long PRIVATE dancepro_warnings dancepro_augment dancepro_eval dancepro_test_support GTest::gtest_main)
gtest_discover_tests(test_augment_long DISCOVERY_TIMEOUT 60 PROPERTIES LABELS long TIMEOUT 600
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

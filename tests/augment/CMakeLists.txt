# Tests of the augment module, one file per source file of src/augment/, and the tool end to end.
dancepro_test_suite(augment SOURCES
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
  augment_job_test.cpp
  augment_tool_test.cpp
)
# The shipped config (configs/augment.yaml) is checked against the defaults; the tool tests run
# the binary, so it is built with them.
target_compile_definitions(test_augment PRIVATE DANCEPRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_augment augment)

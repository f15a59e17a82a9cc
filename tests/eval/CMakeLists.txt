# Tests of the eval module, one file per source file of src/eval/ (and the `eval` tool).
dancepro_test_suite(eval SOURCES
  summary_test.cpp
  time_error_test.cpp
  pose_error_test.cpp
  kinetic_features_test.cpp
  frechet_distance_test.cpp
  smpl_joint_map_test.cpp
  geometric_features_test.cpp
  beat_align_test.cpp
  amateur_manifest_test.cpp
  position_set_test.cpp
  set_metrics_test.cpp
  set_report_test.cpp
  eval_tool_test.cpp
)
# The shipped configs (configs/eval/).
target_compile_definitions(test_eval PRIVATE DANCEPRO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
add_dependencies(test_eval eval)  # eval_tool_test.cpp runs the tool

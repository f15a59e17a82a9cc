# Tests of the motion module, one file per source file of src/motion/.
dancepro_test_suite(motion USES eval SOURCES
  bvh_file_test.cpp
  bvh_reader_test.cpp
  bvh_reader_errors_test.cpp
  bvh_writer_test.cpp
  inspect_tool_test.cpp
  skeleton_test.cpp
  motion_test.cpp
  rotations_test.cpp
  forward_kinematics_test.cpp
  canonical_test.cpp
  canonical_rig_test.cpp
  joint_map_test.cpp
  bone_directions_test.cpp
  motion_features_test.cpp
  rotations_from_directions_test.cpp
  jacobian_ik_test.cpp
  resample_test.cpp
  foot_lock_test.cpp
  features_dance_tool_test.cpp
)
add_dependencies(test_motion inspect features)  # the *_tool_test.cpp files run them

# The full-set round trip (1,020 dances, ~5 s on 2 cores) needs build/data/aistpp-full: label
# `long`, which the ci and release test presets exclude. Run it with
# `ctest --preset long`.
add_executable(test_motion_long bvh_full_set_round_trip_test.cpp)
target_link_libraries(test_motion_long PRIVATE dancepro_warnings dancepro_motion dancepro_test_support GTest::gtest_main)
gtest_discover_tests(test_motion_long DISCOVERY_TIMEOUT 60 PROPERTIES LABELS long TIMEOUT 600
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The kinematics on the same 1,020 dances (about 12 s of CPU), label `long` as well.
add_executable(test_kinematics_long kinematics_full_set_test.cpp)
target_link_libraries(test_kinematics_long PRIVATE dancepro_warnings dancepro_motion dancepro_test_support
                      GTest::gtest_main)
gtest_discover_tests(test_kinematics_long DISCOVERY_TIMEOUT 60 PROPERTIES LABELS long TIMEOUT 600
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# Tests of the align module, one file per source file of src/align/ (the kernels are tested
# through dtw_test.cpp, which runs each of them); golden_dtw.cpp reads ../shared/golden/dtw.
set(_align_tests
  band_test.cpp
  best_match_test.cpp
  dtw_test.cpp
  dtw_tool_test.cpp
  golden_dtw.cpp
  golden_dtw_test.cpp
  path_test.cpp
  strip_backpointers_test.cpp
)
if(DANCEPRO_WITH_CUDA)
  list(APPEND _align_tests dtw_cuda_test.cpp)
endif()
dancepro_test_suite(align SOURCES ${_align_tests})
# strip_backpointers_test.cpp checks the internal predecessor layout.
target_include_directories(test_align PRIVATE ${PROJECT_SOURCE_DIR}/src/align)
# dtw_tool_test.cpp runs build/bin/dtw: build it with the tests.
add_dependencies(test_align dtw)

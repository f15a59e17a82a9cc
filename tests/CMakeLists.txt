# One GoogleTest executable per module (tests/<module>/ mirrors src/<module>/), registered with
# ctest. Tests read real data from ../shared (DANCEPRO_SHARED_DIR) and write under the build tree.
set(DANCEPRO_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared data folder")
# One export serves every preset: the README exports it to build/data/aistpp-full.
set(DANCEPRO_FULL_DATA_DIR "${PROJECT_SOURCE_DIR}/build/data/aistpp-full" CACHE PATH
    "The exported full AIST++ set (tests that need it skip when absent)")

# dancepro_test_suite(MODULE [TORCH] [USES LAYER ...] SOURCES ...): the suite of a layer sees that
# layer and the layers below it (cmake/Layers.cmake); USES names others its fixtures need.
function(dancepro_test_suite module)
  cmake_parse_arguments(ARG "TORCH" "" "USES;SOURCES" ${ARGN})
  if(NOT ARG_SOURCES)
    return()  # a module whose tests are not written yet
  endif()
  set(target test_${module})
  add_executable(${target} ${ARG_SOURCES})
  # The sources of a suite compile in batches of eight (a unity build): GoogleTest's, Eigen's and
  # LibTorch's templates are instantiated once per batch instead of once per file, which more
  # than halves the suites' compile time. Names at file scope must differ across a suite.
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  target_link_libraries(${target} PRIVATE dancepro_warnings dancepro_test_support GTest::gtest_main
                        nlohmann_json::nlohmann_json)
  if(TARGET dancepro_${module})
    target_link_libraries(${target} PRIVATE dancepro_${module})
  endif()
  list(TRANSFORM ARG_USES PREPEND dancepro_)
  target_link_libraries(${target} PRIVATE ${ARG_USES})
  if(ARG_TORCH)
    dancepro_torch_header(${target})
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module}
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

add_library(dancepro_test_support STATIC support/test_paths.cpp support/dancer_files.cpp support/amateur_val.cpp)
target_include_directories(dancepro_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dancepro_test_support PUBLIC dancepro_motion GTest::gtest nlohmann_json::nlohmann_json)
target_compile_definitions(dancepro_test_support PRIVATE
  DANCEPRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DANCEPRO_SHARED_DIR="${DANCEPRO_SHARED_DIR}"
  DANCEPRO_FULL_DATA_DIR="${DANCEPRO_FULL_DATA_DIR}"
  DANCEPRO_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output"
  DANCEPRO_BIN_DIR="${CMAKE_BINARY_DIR}/bin")

add_subdirectory(io)
add_subdirectory(motion)
add_subdirectory(audio)
add_subdirectory(augment)
add_subdirectory(align)
add_subdirectory(eval)
add_subdirectory(docs)
add_subdirectory(layers)
add_subdirectory(view)
if(DANCEPRO_WITH_TORCH)
  add_subdirectory(nn)
  add_subdirectory(data)
  add_subdirectory(train)
  add_subdirectory(pipeline)
endif()

# dancepro — amateur dance motion made professional (Zhou et al., CVM 2023) on LibTorch.
# cmake 3.25 is Debian 12's; the GPU machine has 4.x, so nothing here may rely on older policies.
cmake_minimum_required(VERSION 3.25)
project(dancepro VERSION 0.1.0 LANGUAGES CXX)

option(DANCEPRO_WITH_TORCH "Build the learned stages (nn, data, train) on LibTorch" ON)
option(DANCEPRO_WITH_CUDA "Build the CUDA kernels (needs a CUDA LibTorch)" OFF)
option(DANCEPRO_WITH_SNDFILE "Decode audio files with libsndfile (absent on the GPU machine)" ON)
option(DANCEPRO_WITH_SOXR "Resample audio with libsoxr" ON)
option(DANCEPRO_WERROR "Treat warnings as errors (CI)" OFF)
option(DANCEPRO_BUILD_TESTS "Build the GoogleTest suites" ON)
option(DANCEPRO_FUZZ "Build the libFuzzer targets (clang)" OFF)
option(DANCEPRO_WITH_C10D_BACKENDS
       "Compile c10d's Gloo and NCCL process groups in where their headers are (data-parallel training)" ON)
set(DANCEPRO_VENDOR_DIR "" CACHE PATH
    "Folder of pinned header-only libraries (Eigen, nlohmann/json, CLI11) that shadows /usr/include")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CUDA_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)
include(cmake/TorchHeader.cmake)
include(cmake/Layers.cmake)

add_subdirectory(src)
add_subdirectory(tools)
if(DANCEPRO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
if(DANCEPRO_FUZZ)
  add_subdirectory(fuzz)
endif()

# Every dependency is a Debian 12 package (scripts/setup.sh installs them). On the GPU machine the
# header-only ones come from DANCEPRO_VENDOR_DIR and LibTorch from the PyTorch wheel (DESIGN §8).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)

if(DANCEPRO_VENDOR_DIR)
  add_library(dancepro_vendor INTERFACE)
  target_include_directories(dancepro_vendor SYSTEM BEFORE INTERFACE ${DANCEPRO_VENDOR_DIR})
  add_library(Eigen3::Eigen ALIAS dancepro_vendor)
  add_library(nlohmann_json::nlohmann_json ALIAS dancepro_vendor)
  add_library(CLI11::CLI11 ALIAS dancepro_vendor)
else()
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(nlohmann_json 3.10 REQUIRED)
  find_package(CLI11 2.1 REQUIRED)
endif()
find_package(yaml-cpp REQUIRED)
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)
endif()
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3 fftw3f)
# zlib: the gzip streams that `view` pages carry (io/gzip.hpp) and the PNG plots (io/png.hpp);
# also on the GPU machine (DESIGN §8).
find_package(ZLIB REQUIRED)

if(DANCEPRO_WITH_SNDFILE)
  pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile>=1.1)
endif()
if(DANCEPRO_WITH_SOXR)
  pkg_check_modules(SOXR REQUIRED IMPORTED_TARGET soxr)
endif()

# The CUDA kernels (plain CUDA, e.g. the batched DTW) build with or without LibTorch. With it,
# Torch sets the architectures from TORCH_CUDA_ARCH_LIST and ignores CMAKE_CUDA_ARCHITECTURES
# (DESIGN §8); without it, CMAKE_CUDA_ARCHITECTURES rules, and when it is not given it is taken
# from TORCH_CUDA_ARCH_LIST ("9.0" -> 90-real, "9.0a" -> 90a-real, "8.6+PTX" -> 86), so that one
# environment variable sets both builds.
if(DANCEPRO_WITH_CUDA)
  if(NOT DANCEPRO_WITH_TORCH AND NOT DEFINED CMAKE_CUDA_ARCHITECTURES
     AND DEFINED ENV{TORCH_CUDA_ARCH_LIST})
    string(REPLACE " " ";" _torch_archs "$ENV{TORCH_CUDA_ARCH_LIST}")
    set(_cuda_archs)
    foreach(_arch IN LISTS _torch_archs)
      if(_arch MATCHES "^([0-9]+)\\.([0-9]+)([a-z]?)(\\+PTX)?$")
        if(CMAKE_MATCH_4)
          list(APPEND _cuda_archs "${CMAKE_MATCH_1}${CMAKE_MATCH_2}${CMAKE_MATCH_3}")
        else()
          list(APPEND _cuda_archs "${CMAKE_MATCH_1}${CMAKE_MATCH_2}${CMAKE_MATCH_3}-real")
        endif()
      elseif(_arch)
        message(FATAL_ERROR "TORCH_CUDA_ARCH_LIST entry '${_arch}' is not like 9.0, 9.0a or 8.6+PTX")
      endif()
    endforeach()
    set(CMAKE_CUDA_ARCHITECTURES "${_cuda_archs}" CACHE STRING "from TORCH_CUDA_ARCH_LIST")
  endif()
  enable_language(CUDA)
  set(CMAKE_CUDA_STANDARD 17)
  set(CMAKE_CUDA_STANDARD_REQUIRED ON)
  find_package(CUDAToolkit REQUIRED)
endif()

if(DANCEPRO_WITH_TORCH)
  find_package(Torch REQUIRED)
  if(DANCEPRO_WITH_CUDA AND NOT TORCH_CUDA_LIBRARIES)
    message(FATAL_ERROR "DANCEPRO_WITH_CUDA needs a CUDA build of LibTorch")
  endif()
  # Torch's config target carries its include dirs and flags; keep them SYSTEM so that our
  # warnings do not fire inside LibTorch's headers.
  add_library(dancepro_torch_deps INTERFACE)
  target_link_libraries(dancepro_torch_deps INTERFACE ${TORCH_LIBRARIES})
  target_include_directories(dancepro_torch_deps SYSTEM INTERFACE ${TORCH_INCLUDE_DIRS})
  separate_arguments(_torch_flags UNIX_COMMAND "${TORCH_CXX_FLAGS}")
  target_compile_options(dancepro_torch_deps INTERFACE ${_torch_flags})
  # Data-parallel training (src/train/distributed.cpp) includes c10d's ProcessGroupNCCL.hpp, which
  # includes nccl.h: the PyTorch wheel's NCCL ships it in site-packages/nvidia/…/include, beside
  # torch, not in TORCH_INCLUDE_DIRS. Without it the CUDA build trains data-parallel on no GPU.
  if(DANCEPRO_WITH_CUDA)
    execute_process(
      COMMAND python3 -c "import pathlib, torch; r = pathlib.Path(torch.__file__).parents[1] / 'nvidia'; print(next((str(p.parent) for p in sorted(r.rglob('nccl.h'))), ''))"
      OUTPUT_VARIABLE _nccl_include OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    find_path(DANCEPRO_NCCL_INCLUDE_DIR nccl.h HINTS ${_nccl_include} ${CUDAToolkit_INCLUDE_DIRS})
    if(DANCEPRO_NCCL_INCLUDE_DIR)
      target_include_directories(dancepro_torch_deps SYSTEM INTERFACE ${DANCEPRO_NCCL_INCLUDE_DIR})
    else()
      message(WARNING "nccl.h not found: data-parallel training on CUDA is not built (set DANCEPRO_NCCL_INCLUDE_DIR)")
    endif()
  endif()
endif()

if(DANCEPRO_BUILD_TESTS)
  set(DANCEPRO_GTEST_SOURCE_DIR "" CACHE PATH
      "GoogleTest sources to build with the project (the GPU machine has no gtest library)")
  if(DANCEPRO_GTEST_SOURCE_DIR)
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    add_subdirectory(${DANCEPRO_GTEST_SOURCE_DIR} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
    if(NOT TARGET GTest::gtest)  # GoogleTest >= 1.11 defines these aliases itself
      add_library(GTest::gtest ALIAS gtest)
      add_library(GTest::gtest_main ALIAS gtest_main)
    endif()
  else()
    find_package(GTest REQUIRED)
  endif()
  include(GoogleTest)
endif()

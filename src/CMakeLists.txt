# libdancepro: the plain C++ core (motion, audio, augmentation, CPU DTW, metrics, viewer pages,
# I/O) on Eigen, FFTW, zlib and libsndfile — usable without LibTorch.
add_library(dancepro STATIC)
target_include_directories(dancepro PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(dancepro
  PUBLIC Eigen3::Eigen
  PRIVATE dancepro_warnings nlohmann_json::nlohmann_json yaml-cpp::yaml-cpp CLI11::CLI11
          PkgConfig::FFTW3 ZLIB::ZLIB Threads::Threads)
target_compile_definitions(dancepro PUBLIC
  DANCEPRO_VERSION="${PROJECT_VERSION}"
  $<$<BOOL:${DANCEPRO_WITH_SNDFILE}>:DANCEPRO_WITH_SNDFILE=1>
  $<$<BOOL:${DANCEPRO_WITH_SOXR}>:DANCEPRO_WITH_SOXR=1>
  $<$<BOOL:${DANCEPRO_WITH_CUDA}>:DANCEPRO_WITH_CUDA=1>)
# The CUDA kernels (.cu files of the modules) are part of libdancepro when the build has CUDA;
# callers pass device pointers through plain C++ headers.
if(DANCEPRO_WITH_CUDA)
  target_link_libraries(dancepro PUBLIC CUDA::cudart)
endif()
if(DANCEPRO_WITH_SNDFILE)
  target_link_libraries(dancepro PRIVATE PkgConfig::SNDFILE)
endif()
if(DANCEPRO_WITH_SOXR)
  target_link_libraries(dancepro PRIVATE PkgConfig::SOXR)
endif()

add_subdirectory(io)
add_subdirectory(motion)
add_subdirectory(audio)
add_subdirectory(augment)
add_subdirectory(align)
add_subdirectory(eval)
add_subdirectory(view)

# libdancepro_torch: the learned stages (networks, datasets, training) on LibTorch. Only these
# translation units see torch, through one precompiled header (cmake/TorchHeader.cmake).
if(DANCEPRO_WITH_TORCH)
  add_library(dancepro_torch STATIC)
  target_link_libraries(dancepro_torch
    PUBLIC dancepro dancepro_torch_deps
    PRIVATE dancepro_warnings nlohmann_json::nlohmann_json yaml-cpp::yaml-cpp)
  target_compile_definitions(dancepro_torch PUBLIC
    $<$<BOOL:${DANCEPRO_WITH_CUDA}>:DANCEPRO_WITH_CUDA=1>)
  add_subdirectory(nn)
  add_subdirectory(data)
  add_subdirectory(train)
  add_subdirectory(pipeline)
  dancepro_torch_header(dancepro_torch)
endif()

# Sources of the align module (headers in include/dancepro/align/): CPU DTW (a portable and an
# AVX2 kernel over one predecessor layout), bands, paths, the W/O-DTW baseline, and the batched
# CUDA DTW when the build has CUDA.
dancepro_layer(align DEPENDS io)
target_sources(dancepro_align PRIVATE
  band.cpp
  best_match.cpp
  dtw.cpp
  dtw_kernel_avx2.cpp
  dtw_kernel_portable.cpp
  path.cpp
  strip_backpointers.cpp
)
target_link_libraries(dancepro_align PUBLIC Eigen3::Eigen)
# Callers pass device pointers through plain C++ headers (dtw_cuda.hpp).
if(DANCEPRO_WITH_CUDA)
  target_sources(dancepro_align PRIVATE dtw_cuda.cu)
  target_link_libraries(dancepro_align PUBLIC CUDA::cudart)
endif()

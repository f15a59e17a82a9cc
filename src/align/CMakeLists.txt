# Sources of the align module (headers in include/dancepro/align/): CPU DTW (a portable and an
# AVX2 kernel over one predecessor layout), bands, paths, the W/O-DTW baseline, and the batched
# CUDA DTW when the build has CUDA.
target_sources(dancepro PRIVATE
  band.cpp
  best_match.cpp
  dtw.cpp
  dtw_kernel_avx2.cpp
  dtw_kernel_portable.cpp
  path.cpp
  strip_backpointers.cpp
)
if(DANCEPRO_WITH_CUDA)
  target_sources(dancepro PRIVATE dtw_cuda.cu)
endif()

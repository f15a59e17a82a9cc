# The library, one layer per folder (cmake/Layers.cmake), each declaring the layers below it that
# it uses. The plain C++ core — usable without LibTorch — on Eigen, FFTW, zlib and libsndfile:
#   io        errors, atomic files, .npy, configs, progress, tool scaffolding, encodings
#   motion    BVH, skeletons, kinematics, canonical directions, IK          (io)
#   audio     decoding, STFT, mel, onsets, tempo, beats, music features     (io)
#   align     DTW (CPU, CUDA), bands, paths                                 (io)
#   augment   key-pose augmentation, the amateur manifest                   (io, motion)
#   eval      the metrics of DESIGN §6                                      (io, motion, audio, align, augment)
#   view      the `view` page                                               (io, motion, audio)
# and the learned stages on LibTorch, whose translation units alone see torch (through one
# precompiled header, cmake/TorchHeader.cmake):
#   nn        the networks, model files                                     (io, motion)
#   data      caches, datasets, batches, network inputs                     (+ audio, align, augment, nn)
#   train     the trainers, checkpoints, data-parallel training             (+ eval, data)
#   pipeline  `enhance` end to end, feedback                                (+ train)
add_subdirectory(io)
add_subdirectory(motion)
add_subdirectory(audio)
add_subdirectory(align)
add_subdirectory(augment)
add_subdirectory(eval)
add_subdirectory(view)
if(DANCEPRO_WITH_TORCH)
  add_subdirectory(nn)
  add_subdirectory(data)
  add_subdirectory(train)
  add_subdirectory(pipeline)
endif()
dancepro_check_layers()

# What the tools and benchmarks link: the whole plain core, and the whole stack on LibTorch.
add_library(dancepro INTERFACE)
target_link_libraries(dancepro INTERFACE dancepro_io dancepro_motion dancepro_audio dancepro_align dancepro_augment
                      dancepro_eval dancepro_view)
if(DANCEPRO_WITH_TORCH)
  add_library(dancepro_torch INTERFACE)
  target_link_libraries(dancepro_torch INTERFACE dancepro dancepro_nn dancepro_data dancepro_train dancepro_pipeline)
endif()

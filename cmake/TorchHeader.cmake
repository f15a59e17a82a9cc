# The precompiled <torch/torch.h> and who gets it.
#
# Parsing LibTorch's headers costs ~15 s per translation unit, so the torch layers (nn, data,
# train, pipeline) and the targets on them share one precompiled header, dancepro_nn's. But a forced precompiled header is not free either: a source that
# never includes torch still pays for loading it (tools/export-model.cpp: 24 s with it, 6 s
# without, GCC 12 -O3). dancepro_torch_header(TARGET) therefore gives the header only to the
# sources that reach a torch, ATen or c10 header through their #include chain (scanned at
# configure time through the layers' include folders and the source's own); the others compile
# without it.
# A stale scan (a source gains a torch include after configuring) still builds correctly: that
# source includes torch itself, without the speed-up, until the next configure.

# Sets ${out} to TRUE when `file` includes a torch header, directly or through project headers.
function(_dancepro_reaches_torch file out)
  get_property(known GLOBAL PROPERTY _dancepro_torch_scan_${file} SET)
  if(known)
    get_property(result GLOBAL PROPERTY _dancepro_torch_scan_${file})
    set(${out} ${result} PARENT_SCOPE)
    return()
  endif()
  set_property(GLOBAL PROPERTY _dancepro_torch_scan_${file} FALSE)  # cuts include cycles
  set(result FALSE)
  file(STRINGS "${file}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
  get_filename_component(folder "${file}" DIRECTORY)
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"].*" "\\1" name "${line}")
    if(name MATCHES "^(torch|ATen|c10)/")
      set(result TRUE)
      break()
    endif()
    # dancepro/LAYER/x.hpp lives in src/LAYER/include (cmake/Layers.cmake).
    set(layer_include "")
    if(name MATCHES "^dancepro/([a-z_]+)/")
      set(layer_include "${PROJECT_SOURCE_DIR}/src/${CMAKE_MATCH_1}/include")
    endif()
    foreach(base ${layer_include} "${folder}" "${PROJECT_SOURCE_DIR}/tests")
      if(EXISTS "${base}/${name}" AND NOT IS_DIRECTORY "${base}/${name}")
        _dancepro_reaches_torch("${base}/${name}" child)
        if(child)
          set(result TRUE)
        endif()
        break()
      endif()
    endforeach()
    if(result)
      break()
    endif()
  endforeach()
  set_property(GLOBAL PROPERTY _dancepro_torch_scan_${file} ${result})
  set(${out} ${result} PARENT_SCOPE)
endfunction()

# Gives TARGET's torch-reaching sources the shared precompiled header; call it after the
# target's last source is added.
function(dancepro_torch_header target)
  if(target STREQUAL "dancepro_nn")
    target_precompile_headers(${target} PRIVATE <torch/torch.h>)
  else()
    target_precompile_headers(${target} REUSE_FROM dancepro_nn)
  endif()
  get_target_property(sources ${target} SOURCES)
  get_target_property(source_dir ${target} SOURCE_DIR)
  foreach(source IN LISTS sources)
    get_filename_component(path "${source}" ABSOLUTE BASE_DIR "${source_dir}")
    if(NOT path MATCHES "\\.(cpp|cc|cxx)$")
      continue()
    endif()
    _dancepro_reaches_torch("${path}" reaches)
    if(NOT reaches)
      set_source_files_properties("${path}" TARGET_DIRECTORY ${target}
                                  PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
    endif()
  endforeach()
endfunction()
